int results_step() { return 1; }

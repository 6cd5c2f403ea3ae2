int core_step() { return 1; }

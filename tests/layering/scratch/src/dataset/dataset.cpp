int dataset_step() { return 1; }

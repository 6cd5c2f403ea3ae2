int mapping_step() { return 1; }

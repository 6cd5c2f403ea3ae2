int agent_step() { return 1; }

#include "stegnav/core/core.hpp"
int sim_step() { return 1; }

#pragma once
// The nav-grid options shared by `stegnav geodesic` and `stegnav navgrid`.
#include "args.hpp"
#include "stegnav/sim/nav_grid.hpp"

namespace stegnav::cli {

constexpr const char* kNavOptionsHelp =
    "  --agent-radius M    agent cylinder radius in metres (default 0.18)\n"
    "  --agent-height M    agent cylinder height in metres (default 1.41)\n"
    "  --cell-size M       nav-grid cell size in metres (default 0.05)\n";

// Reads the options above into a validated config.
inline sim::NavGridConfig read_nav_options(Args* args) {
  sim::NavGridConfig config;
  config.agent_radius_m = args->number("--agent-radius", config.agent_radius_m);
  config.agent_height_m = args->number("--agent-height", config.agent_height_m);
  config.cell_size_m = args->number("--cell-size", config.cell_size_m);
  config.validate();
  return config;
}

}  // namespace stegnav::cli

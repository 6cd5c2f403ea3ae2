#pragma once
// The subcommands of the stegnav binary. Each takes the arguments after its
// name, prints its own --help, and returns the process exit code; bad input
// is a stegnav::Error, which main() prints as one line and exits with 1.
#include <string>
#include <vector>

namespace stegnav::cli {

using Arguments = std::vector<std::string>;

int run_render(const Arguments& args);
int run_geodesic(const Arguments& args);
int run_navgrid(const Arguments& args);
int run_navmesh(const Arguments& args);
int run_bench(const Arguments& args);
int run_perception(const Arguments& args);
int run_gen_scenes(const Arguments& args);
int run_scene_sheet(const Arguments& args);
int run_dataset(const Arguments& args);
int run_gen_episodes(const Arguments& args);
int run_tables(const Arguments& args);
int run_report(const Arguments& args);
int run_merge(const Arguments& args);
int run_eval(const Arguments& args);
int run_sweep(const Arguments& args);

}  // namespace stegnav::cli

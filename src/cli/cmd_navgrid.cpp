// stegnav navgrid: a top-down picture of the navmesh, its islands and storeys.
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "nav_options.hpp"
#include "stegnav/core/image_io.hpp"
#include "stegnav/sim/navmesh_raster.hpp"

namespace stegnav::cli {
namespace {

constexpr const char* kNavgridHelp = R"(usage: stegnav navgrid --scene FILE --out map.png [options]

Draws the scene's navmesh from above as a PNG: the navmesh sampled at the
centre of each --cell x --cell square, one pixel (or --scale x --scale
pixels) a square, x to the right and z downwards, the image's corner at the
navmesh's (min x, min z). Navigable squares are coloured by island (island
0, the largest, is green; the others get distinct hues); black is not
navigable. One storey is shown: the surfaces within 1 m of --y, the nearest
one where a square holds several (a landing over a flight of stairs, a
table's top). Without --y it is the storey with the largest navigable area;
with --all-floors every storey is drawn, as OUT_floor<k>.png (k from the
lowest). A storey is a height with at least 2 m2 of navmesh within 0.25 m.
The navmesh is the scene's .navmesh when one beside it was baked with the
settings asked, else baked (see stegnav navmesh).
Prints a JSON summary (image size, storeys, islands with their areas, the
navmesh's source and time) on stdout.

options:
  --scene FILE        render mesh (.glb .gltf .obj .ply)
  --out FILE          PNG to write
  --cell M            square side in metres (default 0.05)
  --scale N           pixels per square side (default 1)
  --y M               storey height to show, in metres (default: the largest storey)
  --all-floors        one PNG per storey instead
)";

constexpr double kLevelWindow_m = 1.0;  // --y shows surfaces this close to it

// Island 0 green, the others spread around the hue circle (golden ratio).
std::array<std::uint8_t, 3> island_color(int island) {
  if (island == 0) return {60, 200, 80};
  const double hue = std::fmod(0.15 + island * 0.618033988749895, 1.0) * 6.0;
  const double s = 0.7, v = 0.95;
  const int sector = static_cast<int>(hue);
  const double f = hue - sector, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (sector) {
    case 1: r = q, g = v, b = p; break;
    case 2: r = p, g = v, b = t; break;
    case 3: r = p, g = q, b = v; break;
    case 4: r = t, g = p, b = v; break;
    case 5: r = v, g = p, b = q; break;
    default: break;
  }
  auto byte = [](double c) { return static_cast<std::uint8_t>(std::lround(255.0 * c)); };
  return {byte(r), byte(g), byte(b)};
}

// The storey at y_m: each square coloured by the island of its surface
// nearest y_m within the window. Returns the squares drawn.
size_t draw_floor(const sim::NavMeshRaster& raster, double y_m, int scale, const std::string& path) {
  const sim::NavLattice& lattice = raster.lattice();
  RgbImage image(lattice.size_x * scale, lattice.size_z * scale);
  size_t drawn = 0;
  for (int j = 0; j < lattice.size_z; ++j) {
    for (int i = 0; i < lattice.size_x; ++i) {
      const auto [first, last] = raster.samples(i, j);
      const sim::NavSample* shown = nullptr;
      double best_dy = kLevelWindow_m;
      for (const sim::NavSample* s = first; s != last; ++s) {
        const double dy = std::abs(s->y_m - y_m);
        if (dy <= best_dy) shown = s, best_dy = dy;
      }
      if (shown == nullptr) continue;
      ++drawn;
      const auto color = island_color(shown->island);
      for (int py = j * scale; py < (j + 1) * scale; ++py) {
        for (int px = i * scale; px < (i + 1) * scale; ++px) {
          for (int c = 0; c < 3; ++c) image.at(px, py, c) = color[c];
        }
      }
    }
  }
  write_rgb_png(path, image);
  return drawn;
}

std::string floor_path(const std::string& out, size_t k) {
  const std::filesystem::path p(out);
  return (p.parent_path() / cat(p.stem().string(), "_floor", k, p.extension().string())).string();
}

}  // namespace

int run_navgrid(const Arguments& arguments) {
  Args args("stegnav navgrid", arguments);
  if (args.flag("--help")) {
    std::printf("%s%s%s", kNavgridHelp, kUpOptionHelp, kNavMeshOptionsHelp);
    return 0;
  }
  const std::string scene_path = args.required("--scene");
  const std::string out_path = args.required("--out");
  const int scale = args.integer("--scale", 1);
  if (scale < 1 || scale > 64) throw Error(cat("stegnav navgrid: --scale = ", scale, ": must be in [1, 64]"));
  const double cell_m = args.number("--cell", 0.05);
  if (!(cell_m >= 0.01 && cell_m <= 1.0)) throw Error(cat("stegnav navgrid: --cell = ", cell_m, ": must be in [0.01, 1]"));
  const std::optional<std::string> y_text = args.value("--y");
  const bool all_floors = args.flag("--all-floors");
  if (y_text && all_floors) throw Error("stegnav navgrid: --y and --all-floors: give one of them");
  const double y_arg_m = y_text ? parse_number(*y_text, "stegnav navgrid: --y") : 0.0;
  const NavMeshOptions options = read_navmesh_options(&args);
  args.finish();

  const auto start = std::chrono::steady_clock::now();
  const NavScene scene = load_nav_scene(scene_path, options);
  const sim::NavMesh& navmesh = *scene.navmesh.navmesh;
  const sim::NavMeshRaster raster(navmesh, sim::NavLattice::covering(navmesh.bounds_m(), cell_m));
  const std::vector<sim::NavFloor> floors = raster.floors();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  nlohmann::json floor_list = nlohmann::json::array();
  for (const sim::NavFloor& f : floors) floor_list.push_back({{"y_m", f.y_m}, {"area_m2", f.area_m2}});
  nlohmann::json drawn = nlohmann::json::array();
  if (all_floors) {
    for (size_t k = 0; k < floors.size(); ++k) {
      const std::string path = floor_path(out_path, k);
      drawn.push_back({{"out", path}, {"y_m", floors[k].y_m}, {"squares", draw_floor(raster, floors[k].y_m, scale, path)}});
    }
  } else {
    const sim::NavFloor* largest = largest_floor(floors);
    // no storey of 2 m2 (a tiny scene): the lowest surface
    double y_m = y_arg_m;
    if (!y_text) y_m = largest != nullptr ? largest->y_m : navmesh.bounds_m().min_m.y();
    drawn.push_back({{"out", out_path}, {"y_m", y_m}, {"squares", draw_floor(raster, y_m, scale, out_path)}});
  }
  nlohmann::json islands = nlohmann::json::array();
  for (const sim::NavIsland& island : navmesh.islands()) islands.push_back(island.area_m2);
  const sim::NavLattice& lattice = raster.lattice();
  const nlohmann::json summary = {{"images", drawn},
                                  {"squares_x", lattice.size_x},
                                  {"squares_z", lattice.size_z},
                                  {"cell_m", cell_m},
                                  {"origin_xz_m", {lattice.origin_xz_m.x(), lattice.origin_xz_m.y()}},
                                  {"floors", floor_list},
                                  {"navigable_area_m2", navmesh.navigable_area_m2()},
                                  {"island_areas_m2", islands},
                                  {"navmesh_file", scene.navmesh.file.empty() ? nlohmann::json() : nlohmann::json(scene.navmesh.file)},
                                  {"seconds", seconds}};
  std::printf("%s\n", summary.dump().c_str());
  return 0;
}

}  // namespace stegnav::cli

// `stegnav geodesic`, `stegnav navmesh` and `stegnav navgrid` run as a user would run them.
#include <catch2/catch.hpp>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "stegnav/core/image_io.hpp"
#include "sim/nav_test_scenes.hpp"
#include "stegnav/scene/glb_writer.hpp"
#include "support/eval_runs.hpp"
#include "support/scene_files.hpp"
#include "support/mesh_builders.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

// Writes the mesh as <dir>/<name>.glb and returns its path.
std::string write_scene(const TempDir& dir, const std::string& name, const TriangleMesh& mesh) {
  const std::string path = dir.path(name + ".glb");
  scene::write_glb(path, mesh);
  return path;
}

// Runs `stegnav geodesic` and parses its one JSON line.
nlohmann::json geodesic(const std::string& scene, const std::string& from, const std::string& to) {
  const CommandResult result =
      run_stegnav("geodesic --scene " + shell_quote(scene) + " --from " + from + " --to " + to);
  INFO(result.stderr_text);
  REQUIRE(result.exit_code == 0);
  REQUIRE(result.stdout_text.find('\n') == result.stdout_text.size() - 1);  // exactly one line
  return nlohmann::json::parse(result.stdout_text);
}

}  // namespace

TEST_CASE("geodesic cli: one JSON object with the walkable distance", "[cli]") {
  const TempDir dir;
  const LCorridorSpec spec;
  const std::string scene = write_scene(dir, "corridor", make_l_corridor(spec));
  const Vec3f s = l_corridor_start_m(spec, 0.5f), g = l_corridor_goal_m(spec, 0.5f);
  const nlohmann::json out = geodesic(scene, "0.5,0,0.5", "3.5,0,2.5");
  REQUIRE(out.is_object());
  CHECK(out.size() == 4);
  CHECK(out.at("from_navigable") == true);
  CHECK(out.at("to_navigable") == true);
  CHECK(out.at("navmesh") == "baked");
  REQUIRE(out.at("metres").is_number());
  // the navmesh's agent: habitat-sim's default radius, 0.1 m
  CHECK(out.at("metres").get<double>() == Approx(l_corridor_geodesic_m(spec, s, g, 0.1)).epsilon(0.02));
}

TEST_CASE("geodesic cli: null for unreachable or non-navigable ends", "[cli]") {
  const TempDir dir;
  TriangleMesh mesh = make_room(3.0f, 3.0f, 2.5f, 0.1f, Ceiling::none);
  TriangleMesh other = make_room(3.0f, 3.0f, 2.5f, 0.1f, Ceiling::none);
  for (Vec3f& p : other.positions_m) p.x() += 5.0f;
  mesh.append(other);
  const std::string scene = write_scene(dir, "two_rooms", mesh);

  const nlohmann::json apart = geodesic(scene, "0,0,0", "5,0,0");
  CHECK(apart.at("from_navigable") == true);
  CHECK(apart.at("to_navigable") == true);
  CHECK(apart.at("metres").is_null());

  const nlohmann::json in_wall = geodesic(scene, "0,0,0", "1.55,0,0");
  CHECK(in_wall.at("from_navigable") == true);
  CHECK(in_wall.at("to_navigable") == false);
  // as habitat-sim does, an end off the navmesh is snapped to it (within
  // (2, 4, 2) m) and measured from there
  CHECK(in_wall.at("metres").get<double>() == Approx(1.4).margin(0.05));
  const nlohmann::json far = geodesic(scene, "0,0,0", "0,0,30");
  CHECK(far.at("to_navigable") == false);
  CHECK(far.at("metres").is_null());  // nothing to snap to

  const nlohmann::json near = geodesic(scene, "-1,0,0", "1,0,0.5");
  CHECK(near.at("metres").get<double>() == Approx(std::hypot(2.0, 0.5)).epsilon(0.005));
}

TEST_CASE("geodesic cli: bad input is one line on stderr and exit code 1", "[cli]") {
  const TempDir dir;
  const CommandResult missing = run_stegnav("geodesic --scene " + shell_quote(dir.path("nope.glb")) + " --from 0,0,0 --to 1,0,0");
  CHECK(missing.exit_code == 1);
  CHECK(missing.stdout_text.empty());
  CHECK(missing.stderr_text.find("nope.glb") != std::string::npos);
  CHECK(std::count(missing.stderr_text.begin(), missing.stderr_text.end(), '\n') == 1);

  const std::string scene = write_scene(dir, "room", make_room(3.0f, 3.0f, 2.5f, 0.1f, Ceiling::none));
  const CommandResult bad_point = run_stegnav("geodesic --scene " + shell_quote(scene) + " --from 0,0 --to 1,0,0");
  CHECK(bad_point.exit_code == 1);
  CHECK(bad_point.stderr_text.find("--from") != std::string::npos);
  const CommandResult bad_radius =
      run_stegnav("geodesic --scene " + shell_quote(scene) + " --from 0,0,0 --to 1,0,0 --agent-radius -1");
  CHECK(bad_radius.exit_code == 1);
  CHECK(bad_radius.stderr_text.find("navmesh.agent_radius_m = -1") != std::string::npos);
  CHECK(run_stegnav("geodesic --from 0,0,0 --to 1,0,0").exit_code == 1);  // no --scene

  const CommandResult help = run_stegnav("geodesic --help");
  CHECK(help.exit_code == 0);
  CHECK(help.stdout_text.find("usage: stegnav geodesic") == 0);
  CHECK(help.stdout_text.find("--agent-radius") != std::string::npos);
}

TEST_CASE("navmesh cli: a written .navmesh beside the scene is used as it is, unless --bake", "[cli]") {
  const TempDir dir;
  const LCorridorSpec spec;
  const std::string scene = write_scene(dir, "corridor", make_l_corridor(spec));
  // baked with GOAT-Bench's agent and written beside the mesh
  const CommandResult made = run_stegnav("navmesh --scene " + shell_quote(scene) + " --agent-radius 0.17 --agent-height 1.41 --out " +
                                         shell_quote(dir.path("corridor.navmesh")));
  INFO(made.stderr_text);
  REQUIRE(made.exit_code == 0);
  const nlohmann::json summary = nlohmann::json::parse(made.stdout_text);
  CHECK(summary.at("navmesh") == "baked");
  CHECK(summary.at("islands").size() == 1);
  CHECK(summary.at("settings").at("agent_radius_m").get<double>() == Approx(0.17));
  CHECK(summary.at("navigable_area_m2").get<double>() > 3.0);
  // geodesic with the same agent reads it; with --bake, or another agent
  // (the default 0.1 m), it bakes (the latter with a warning naming the setting)
  const std::string ends = " --from 0.5,0,0.5 --to 3.5,0,2.5";
  const CommandResult same = run_stegnav("geodesic --scene " + shell_quote(scene) + ends +
                                         " --agent-radius 0.17 --agent-height 1.41");
  INFO(same.stderr_text);
  REQUIRE(same.exit_code == 0);
  CHECK(same.stderr_text.empty());
  const nlohmann::json read = nlohmann::json::parse(same.stdout_text);
  CHECK(read.at("navmesh") == dir.path("corridor.navmesh"));
  const CommandResult baked = run_stegnav("geodesic --scene " + shell_quote(scene) + ends +
                                          " --agent-radius 0.17 --agent-height 1.41 --bake");
  REQUIRE(baked.exit_code == 0);
  CHECK(nlohmann::json::parse(baked.stdout_text).at("navmesh") == "baked");
  CHECK(nlohmann::json::parse(baked.stdout_text).at("metres") == read.at("metres"));  // the same bake
  const CommandResult other = run_stegnav("geodesic --scene " + shell_quote(scene) + ends);
  REQUIRE(other.exit_code == 0);
  CHECK(other.stderr_text.find("corridor.navmesh: baked with other settings (navmesh.agent_") != std::string::npos);
  const nlohmann::json rebaked = nlohmann::json::parse(other.stdout_text);
  CHECK(rebaked.at("navmesh") == "baked");
  CHECK(read.at("metres").get<double>() > rebaked.at("metres").get<double>());  // a wider agent keeps further from the corner
  // what navmesh reads back is what it wrote
  const CommandResult again = run_stegnav("navmesh --scene " + shell_quote(scene) + " --agent-radius 0.17 --agent-height 1.41");
  REQUIRE(again.exit_code == 0);
  CHECK(nlohmann::json::parse(again.stdout_text).at("navmesh") == dir.path("corridor.navmesh"));
  CHECK(nlohmann::json::parse(again.stdout_text).at("polygons") == summary.at("polygons"));
}

TEST_CASE("navmesh cli: a corrupt or misplaced .navmesh beside the scene is one line naming it", "[cli]") {
  const TempDir dir;
  const std::string scene = write_scene(dir, "room", make_room(3.0f, 3.0f, 2.5f, 0.1f, Ceiling::none));
  write_text(dir.path("room.navmesh"), "a text file named .navmesh, long enough for the header to be read");
  const CommandResult corrupt = run_stegnav("geodesic --scene " + shell_quote(scene) + " --from 0,0,0 --to 1,0,0");
  CHECK(corrupt.exit_code == 1);
  CHECK(corrupt.stderr_text.find("room.navmesh: not a habitat-sim navmesh") != std::string::npos);
  CHECK(std::count(corrupt.stderr_text.begin(), corrupt.stderr_text.end(), '\n') == 1);
  CHECK(run_stegnav("geodesic --scene " + shell_quote(scene) + " --from 0,0,0 --to 1,0,0 --bake").exit_code == 0);
  // another scene's navmesh, far away
  TriangleMesh far = make_room(3.0f, 3.0f, 2.5f, 0.1f, Ceiling::none);
  for (Vec3f& p : far.positions_m) p.x() += 50.0f;
  const std::string other = write_scene(dir, "far", far);
  REQUIRE(run_stegnav("navmesh --scene " + shell_quote(other) + " --out " + shell_quote(dir.path("room.navmesh"))).exit_code == 0);
  const CommandResult misplaced = run_stegnav("geodesic --scene " + shell_quote(scene) + " --from 0,0,0 --to 1,0,0");
  CHECK(misplaced.exit_code == 1);
  CHECK(misplaced.stderr_text.find("room.navmesh: the navmesh (x ") != std::string::npos);
  CHECK(misplaced.stderr_text.find("does not overlap the scene's mesh") != std::string::npos);
  CHECK(run_stegnav("navmesh --help").stdout_text.find("usage: stegnav navmesh") == 0);
}

TEST_CASE("navmesh cli: --up z turns a z-up mesh y-up; a floor facing down is named in a warning", "[cli]") {
  const TempDir dir;
  // a 4 m x 3 m floor in the x-y plane facing +z, as a z-up file has it
  TriangleMesh z_up;
  const std::uint32_t m = add_material(&z_up, "floor", Vec3f(0.5f, 0.5f, 0.5f));
  add_quad(&z_up, Vec3f(0, 0, 0), Vec3f(4, 0, 0), Vec3f(4, 3, 0), Vec3f(0, 3, 0), m);
  const std::string scene = write_scene(dir, "z_up", z_up);
  const CommandResult as_y = run_stegnav("navmesh --scene " + shell_quote(scene));
  CHECK(as_y.exit_code == 1);
  CHECK(as_y.stderr_text.find("z_up: no navigable floor") != std::string::npos);
  const CommandResult as_z = run_stegnav("navmesh --scene " + shell_quote(scene) + " --up z");
  INFO(as_z.stderr_text);
  REQUIRE(as_z.exit_code == 0);
  const nlohmann::json summary = nlohmann::json::parse(as_z.stdout_text);
  CHECK(summary.at("navigable_area_m2").get<double>() == Approx(3.8 * 2.8).epsilon(0.1));  // eroded by 0.1 m
  // world z = -file y: the floor spans z in [-3, 0]
  CHECK(summary.at("islands").at(0).at("max").at(2).get<double>() < 0.0);
  CHECK(run_stegnav("navmesh --scene " + shell_quote(scene) + " --up x").stderr_text.find("--up = x: must be y or z") !=
        std::string::npos);

  // habitat-sim's stage config beside the mesh says z-up, as simple_room's does; --up y overrides it
  write_text(dir.path("z_up.stage_config.json"), R"({"render_asset": "z_up.glb", "up": [0, 0, 1], "front": [0, 1, 0]})");
  const CommandResult staged = run_stegnav("navmesh --scene " + shell_quote(scene));
  INFO(staged.stderr_text);
  REQUIRE(staged.exit_code == 0);
  CHECK(nlohmann::json::parse(staged.stdout_text).at("navigable_area_m2") == summary.at("navigable_area_m2"));
  CHECK(run_stegnav("navmesh --scene " + shell_quote(scene) + " --up y").exit_code == 1);
  write_text(dir.path("z_up.stage_config.json"), R"({"up": [1, 0, 0]})");
  CHECK(run_stegnav("navmesh --scene " + shell_quote(scene)).stderr_text.find(
            "z_up.stage_config.json: up (1, 0, 0), front absent: only y-up") != std::string::npos);
  std::filesystem::remove(dir.path("z_up.stage_config.json"));

  // the same floor y-up but wound facing down
  TriangleMesh down;
  const std::uint32_t d = add_material(&down, "floor", Vec3f(0.5f, 0.5f, 0.5f));
  add_quad(&down, Vec3f(0, 0, 0), Vec3f(4, 0, 0), Vec3f(4, 0, 3), Vec3f(0, 0, 3), d);
  const CommandResult flipped = run_stegnav("navmesh --scene " + shell_quote(write_scene(dir, "down", down)));
  CHECK(flipped.exit_code == 1);
  CHECK(flipped.stderr_text.find("down: 12 m² of level triangles at the bottom of the scene face down") !=
        std::string::npos);
}

TEST_CASE("navgrid cli: a top-down picture of the navmesh with islands in distinct colours", "[cli]") {
  const TempDir dir;
  TriangleMesh mesh = make_room(4.0f, 3.0f, 2.5f, 0.1f, Ceiling::none);
  TriangleMesh other = make_room(2.0f, 2.0f, 2.5f, 0.1f, Ceiling::none);
  for (Vec3f& p : other.positions_m) p.x() += 4.0f;
  mesh.append(other);
  const std::string scene = write_scene(dir, "rooms", mesh);
  const std::string png = dir.path("map.png");
  const CommandResult result =
      run_stegnav("navgrid --scene " + shell_quote(scene) + " --out " + shell_quote(png) + " --cell 0.1");
  INFO(result.stderr_text);
  REQUIRE(result.exit_code == 0);
  const nlohmann::json summary = nlohmann::json::parse(result.stdout_text);
  CHECK(summary.at("island_areas_m2").size() == 2);
  REQUIRE(summary.at("floors").size() == 1);
  const RgbImage map = read_rgb_image(png);
  REQUIRE(map.width() == summary.at("squares_x").get<int>());
  REQUIRE(map.height() == summary.at("squares_z").get<int>());
  // the navmesh's bounds (x -1.9 .. 4.9, z -1.4 .. 1.4: the rooms less the
  // 0.1 m radius, to within a 5 cm cell) on multiples of 0.1 m
  CHECK(map.width() >= 68);
  CHECK(map.width() <= 70);
  CHECK(map.height() >= 28);
  CHECK(map.height() <= 30);
  const double x0 = summary.at("origin_xz_m")[0].get<double>(), z0 = summary.at("origin_xz_m")[1].get<double>();
  CHECK(x0 == Approx(-1.9).margin(0.051));
  auto pixel = [&](double x, double z) {
    const int px = static_cast<int>((x - x0) / 0.1), pz = static_cast<int>((z - z0) / 0.1);
    return std::array<int, 3>{map.at(px, pz, 0), map.at(px, pz, 1), map.at(px, pz, 2)};
  };
  const auto big = pixel(0.0, 0.0), small = pixel(4.0, 0.0), wall = pixel(2.05, 0.0);
  CHECK(big == std::array<int, 3>{60, 200, 80});  // island 0 is green
  CHECK(big != small);
  CHECK(small != std::array<int, 3>{0, 0, 0});
  CHECK(wall == std::array<int, 3>{0, 0, 0});

  CHECK(run_stegnav("navgrid --scene " + shell_quote(scene)).exit_code == 1);  // no --out
  CHECK(run_stegnav("navgrid --help").stdout_text.find("usage: stegnav navgrid") == 0);
}

TEST_CASE("navgrid cli: the largest storey by default, every storey with --all-floors", "[cli]") {
  const TempDir dir;
  // the stairs' two storeys: 48 m2 of ground floor, 12 m2 upstairs
  const std::string scene = write_scene(dir, "storeys", sim::nav_test::two_storeys());
  const std::string png = dir.path("storeys.png");
  const CommandResult one = run_stegnav("navgrid --scene " + shell_quote(scene) + " --out " + shell_quote(png));
  INFO(one.stderr_text);
  REQUIRE(one.exit_code == 0);
  const nlohmann::json summary = nlohmann::json::parse(one.stdout_text);
  REQUIRE(summary.at("floors").size() == 2);
  CHECK(summary.at("floors")[0].at("y_m").get<double>() == Approx(0.0).margin(0.21));
  CHECK(summary.at("floors")[1].at("y_m").get<double>() == Approx(2.7).margin(0.21));
  CHECK(summary.at("floors")[0].at("area_m2").get<double>() > summary.at("floors")[1].at("area_m2").get<double>());
  CHECK(summary.at("images")[0].at("y_m") == summary.at("floors")[0].at("y_m"));  // the larger one
  // --y picks the upper storey: fewer squares drawn
  const CommandResult upper =
      run_stegnav("navgrid --scene " + shell_quote(scene) + " --out " + shell_quote(png) + " --y 2.7");
  REQUIRE(upper.exit_code == 0);
  const nlohmann::json upstairs = nlohmann::json::parse(upper.stdout_text);
  CHECK(upstairs.at("images")[0].at("squares").get<int>() < summary.at("images")[0].at("squares").get<int>());
  // every storey, one PNG each
  const CommandResult all = run_stegnav("navgrid --scene " + shell_quote(scene) + " --out " + shell_quote(png) +
                                        " --all-floors");
  REQUIRE(all.exit_code == 0);
  const nlohmann::json both = nlohmann::json::parse(all.stdout_text);
  REQUIRE(both.at("images").size() == 2);
  CHECK(both.at("images")[1].at("out") == dir.path("storeys_floor1.png"));
  CHECK(read_rgb_image(dir.path("storeys_floor0.png")).width() == read_rgb_image(png).width());
  CHECK(run_stegnav("navgrid --scene " + shell_quote(scene) + " --out " + shell_quote(png) + " --y 1 --all-floors")
            .stderr_text.find("--y and --all-floors") != std::string::npos);
}

}  // namespace stegnav::test

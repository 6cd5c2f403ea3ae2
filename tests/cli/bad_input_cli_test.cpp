// The bad-input matrix of README.md ("Bad input"), one TEST_CASE a row: what
// the user sees (exit code, one stderr line naming the file, field or
// folder) and what is kept. Whole-command errors exit 1 before any work with
// one line; per-episode failures are recorded against their episode (or
// subtask) with crashed: true and the error, named in one "warning:" line,
// and the run goes on with exit 0. One generated house with two GOAT
// episodes is shared by every row; the variants are plain .json episode
// files written beside it, and the agent is the frontier baseline (no VLM)
// wherever the agent does not matter.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/eval_runs.hpp"
#include "support/mesh_builders.hpp"
#include "support/scene_files.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// stderr without eval's "progress:" lines (documented in `stegnav eval --help`)
std::vector<std::string> message_lines(const CommandResult& result) {
  std::vector<std::string> lines;
  for (const std::string& line : non_empty_lines(result.stderr_text)) {
    if (line.rfind("progress: ", 0) != 0) lines.push_back(line);
  }
  return lines;
}

// `stegnav render` of one frame of `scene` into the folder `out`.
std::string render_command(const std::string& scene, const std::string& out) {
  return "render --scene " + shell_quote(scene) + " --position 1,1.5,1 --yaw 0 --out " + shell_quote(out);
}

// `stegnav gen-episodes`: one GOAT episode per scene of `scenes` (a val/ folder), into `out`.
std::string gen_episodes_command(const std::string& scenes, const std::string& out) {
  return "gen-episodes --scenes " + shell_quote(scenes) + " --out " + shell_quote(out) +
         " --kind goat --episodes-per-scene 1 --seed 1";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A whole-command error: exit 1 and exactly one stderr line holding every part.
void check_one_error_line(const CommandResult& result, const std::vector<std::string>& parts) {
  INFO(result.stderr_text);
  CHECK(result.exit_code == 1);
  const std::vector<std::string> lines = non_empty_lines(result.stderr_text);
  REQUIRE(lines.size() == 1);
  CHECK(contains(lines[0], ": error: "));
  for (const std::string& part : parts) CHECK(contains(lines[0], part));
}

// The shared house: one generated scene, two GOAT episodes, and the parsed
// episode file; made once for the whole file.
struct House {
  std::string root;         // holds scenes/ and episodes/
  std::string scenes;       // --scenes for eval (root/scenes)
  std::string scene_dir;    // root/scenes/val/<NNNNN-name>
  std::string name;         // the scene's name, e.g. fgAFvEUT
  std::string mesh;         // scene_dir/<name>.glb
  std::string episodes;     // the generated split
  std::string images;       // episodes/content/<name> (images/*.png below it)
  json file;                // the episode file, parsed
};

const House& house() {
  static TempDir dir("stegnav-bad-input");
  static House h;
  if (h.root.empty()) {
    const std::string root = dir.root();
    make_tiny_split(root);
    House made;
    made.root = root;
    made.scenes = root + "/scenes";
    for (const auto& entry : fs::directory_iterator(root + "/scenes/val")) {
      if (entry.is_directory()) made.scene_dir = entry.path().string();
    }
    REQUIRE(!made.scene_dir.empty());
    const std::string folder = fs::path(made.scene_dir).filename().string();
    made.name = folder.substr(folder.find('-') + 1);
    made.mesh = made.scene_dir + "/" + made.name + ".glb";
    made.episodes = root + "/episodes";
    made.images = made.episodes + "/content/" + made.name;
    const CommandResult unzipped =
        run_command("gzip -dc " + shell_quote(made.episodes + "/content/" + made.name + ".json.gz"));
    REQUIRE(unzipped.exit_code == 0);
    made.file = json::parse(unzipped.stdout_text);
    REQUIRE(made.file.at("episodes").size() == 2);
    h = made;
  }
  return h;
}

// The generated episode `index`, cut to its first `tasks` subtasks.
json episode(size_t index, size_t tasks) {
  json e = house().file.at("episodes").at(index);
  json& list = e.at("tasks");
  if (list.size() > tasks) list.erase(list.begin() + static_cast<std::ptrdiff_t>(tasks), list.end());
  return e;
}

// The episode that always runs fine beside a broken one: the second
// generated episode's first subtask (an object goal).
json good_episode() { return episode(1, 1); }

std::string good_category() { return good_episode().at("tasks").at(0).at(0).get<std::string>(); }

// An object subtask of the house's categories other than `other`.
json object_task(const std::string& other) {
  for (const json& e : house().file.at("episodes")) {
    for (const json& t : e.at("tasks")) {
      if (t.at(1) == "object" && t.at(0) != other) return t;
    }
  }
  FAIL("no object subtask in the generated episodes");
  return json();
}

// The first image subtask of the generated episodes.
json image_task() {
  for (const json& e : house().file.at("episodes")) {
    for (const json& t : e.at("tasks")) {
      if (t.at(1) == "image") return t;
    }
  }
  FAIL("no image subtask in the generated episodes");
  return json();
}

std::string goal_key(const std::string& category) { return house().name + ".glb_" + category; }

// A split folder of plain .json episode files: content/<scene>.json each,
// and the house's image goals (content/<name> links to the generated
// folder unless `link_images` is false).
struct SplitFile {
  std::string scene;  // the file's name (without .json)
  json episodes;
  json goals;
};

std::string write_split(const std::string& dir, const std::vector<SplitFile>& files, bool link_images = true) {
  fs::create_directories(dir + "/content");
  for (const SplitFile& f : files) {
    write_text(dir + "/content/" + f.scene + ".json", json({{"episodes", f.episodes}, {"goals", f.goals}}).dump());
  }
  if (link_images) fs::create_directory_symlink(house().images, dir + "/content/" + house().name);
  return dir;
}

// A split of the house holding `bad` and then the good episode.
std::string house_split(const std::string& dir, json bad, json goals = house().file.at("goals")) {
  bad["episode_id"] = 0;
  json good = good_episode();
  good["episode_id"] = 1;
  return write_split(dir, {{house().name, json::array({bad, good}), goals}});
}

// `e` and the house's goals moved to another scene id ("val/<folder>/<name>.glb"),
// for a scene of its own written beside the house.
SplitFile moved_to(const std::string& folder, const std::string& name, json e) {
  e["scene_id"] = "val/" + folder + "/" + name + ".glb";
  e["episode_id"] = 0;
  json goals = json::object();
  for (const auto& [key, value] : house().file.at("goals").items()) {
    goals[name + ".glb_" + key.substr(house().name.size() + 5)] = value;
  }
  return {name, json::array({e}), goals};
}

// The good episode, alone in the house's file (beside a moved one).
SplitFile good_house_file() {
  json good = good_episode();
  good["episode_id"] = 1;
  return {house().name, json::array({good}), house().file.at("goals")};
}

// A scenes folder: links to the house's scene folder plus scenes of its own.
std::string scenes_with_house(const std::string& dir) {
  fs::create_directories(dir + "/val");
  fs::create_directory_symlink(house().scene_dir, dir + "/val/" + fs::path(house().scene_dir).filename().string());
  return dir;
}

std::string eval_command(const std::string& scenes, const std::string& episodes, const std::string& out,
                         const std::string& extra = "", const std::string& config = "configs/default.json") {
  return "eval --config " + shell_quote(config) + " --scenes " + shell_quote(scenes) + " --episodes " +
         shell_quote(episodes) + " --out " + shell_quote(out) + " --threads 1 --agent frontier " + extra;
}

const json* line_of(const std::vector<json>& lines, const std::string& episode, int index = -1) {
  for (const json& line : lines) {
    if (line.at("episode") == episode && (index < 0 || line.at("index") == index)) return &line;
  }
  return nullptr;
}

// A finished run with the failure recorded against episode "0" (as a whole
// when `episode_crashed`, else against its subtask `subtask`) and episode
// "1" run normally: exit 0, one warning line naming the failure, the lines
// and the summary's counts.
void check_recorded_failure(const CommandResult& run, const std::string& out, bool episode_crashed, int subtask,
                            const std::string& error_part) {
  INFO(run.stderr_text);
  CHECK(run.exit_code == 0);
  const std::vector<std::string> messages = message_lines(run);
  REQUIRE(messages.size() == 1);
  CHECK(contains(messages[0], "warning: episode 0 of "));
  CHECK(contains(messages[0], error_part));
  CHECK(contains(run.stdout_text, "crashed"));
  const std::vector<json> episodes = read_jsonl(out + "/episodes.jsonl");
  const std::vector<json> subtasks = read_jsonl(out + "/subtasks.jsonl");
  REQUIRE(episodes.size() == 2);
  const json* bad = line_of(episodes, "0");
  const json* good = line_of(episodes, "1");
  REQUIRE(bad != nullptr);
  REQUIRE(good != nullptr);
  CHECK(bad->at("crashed") == episode_crashed);
  if (episode_crashed) {
    CHECK(contains(bad->at("error").get<std::string>(), error_part));
  } else {
    CHECK(bad->at("error") == "");
  }
  CHECK(good->at("crashed") == false);
  const json* failed = line_of(subtasks, "0", subtask);
  REQUIRE(failed != nullptr);
  CHECK(failed->at("crashed") == true);
  CHECK(failed->at("success") == false);
  CHECK(contains(failed->at("failure_reason").get<std::string>(), error_part));
  // the other subtasks of the episode ran (or, for a crashed episode, are failed with the same error)
  for (const json& line : subtasks) {
    if (line.at("episode") != "0" || line.at("index") == subtask) continue;
    CHECK(line.at("crashed") == episode_crashed);
  }
  CHECK(line_of(subtasks, "1", 0) != nullptr);
  CHECK(line_of(subtasks, "1", 0)->at("crashed") == false);
  const json summary = json::parse(read_text(out + "/summary.json"));
  CHECK(summary.at("episodes") == 2);
  CHECK(summary.at("crashed_episodes") == (episode_crashed ? 1 : 0));
  CHECK(summary.at("crashed_subtasks").get<int>() >= 1);
}

// A tmpfs mounted on `dir` for one test, unmounted at the end; mounting
// needs root (as in the project's container), so callers fall back.
class Tmpfs {
 public:
  Tmpfs(std::string dir, const std::string& options) : dir_(std::move(dir)) {
    fs::create_directories(dir_);
    mounted_ = run_command("mount -t tmpfs -o " + options + " tmpfs " + shell_quote(dir_) + " 2>/dev/null")
                   .exit_code == 0;
  }
  ~Tmpfs() {
    if (mounted_) run_command("umount " + shell_quote(dir_) + " 2>/dev/null");
  }
  Tmpfs(const Tmpfs&) = delete;
  Tmpfs& operator=(const Tmpfs&) = delete;
  bool mounted() const { return mounted_; }

 private:
  std::string dir_;
  bool mounted_ = false;
};

// A scene whose mesh has no floor anywhere: four walls (vertical quads), no
// upward-facing surface to stand on.
void write_floorless_scene(const std::string& dir, const std::string& name) {
  TriangleMesh mesh;
  const std::uint32_t wall = add_material(&mesh, "wall", Vec3f(0.8f, 0.8f, 0.8f));
  const float h = 2.5f;
  const Vec3f a(0, 0, 0), b(4, 0, 0), c(4, 0, 4), d(0, 0, 4), up(0, h, 0);
  add_quad(&mesh, a, b, b + up, a + up, wall);
  add_quad(&mesh, b, c, c + up, b + up, wall);
  add_quad(&mesh, c, d, d + up, c + up, wall);
  add_quad(&mesh, d, a, a + up, d + up, wall);
  write_hm3d_scene(dir, name, mesh, instances_by_material(mesh, {1}), make_annotations({"wall"}));
}

std::set<std::string> tmp_files(const std::string& dir) {
  std::set<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.path().extension() == ".tmp") found.insert(entry.path().string());
  }
  return found;
}

}  // namespace

TEST_CASE("bad input: a missing mesh is one line naming it, before any work", "[cli]") {
  const House& h = house();
  TempDir dir("stegnav-bad-mesh");
  // render: the file
  const std::string missing = dir.path("nothing/house.glb");
  check_one_error_line(stegnav_in_source(render_command(missing, dir.path("frame"))),
                       {missing, "cannot open file"});
  CHECK(!fs::exists(dir.path("frame/rgb.png")));
  // eval: a split whose scene has no mesh under --scenes
  const std::string scenes = dir.path("scenes");
  const std::string folder = scenes + "/val/" + fs::path(h.scene_dir).filename().string();
  fs::create_directories(folder);
  for (const char* tail : {".semantic.glb", ".semantic.txt", ".scene_info.json"}) {
    fs::copy_file(h.scene_dir + "/" + h.name + tail, folder + "/" + h.name + tail);
  }
  const std::string out = dir.path("run");
  check_one_error_line(stegnav_in_source(eval_command(scenes, h.episodes, out)),
                       {"no mesh found under " + scenes, h.name + ".glb"});
  CHECK(!fs::exists(out));
  // gen-episodes: a scene folder without its mesh is named (not left out of the split)
  check_one_error_line(stegnav_in_source(gen_episodes_command(scenes + "/val", dir.path("split"))),
                       {folder + "/" + h.name + ".glb: missing"});
  CHECK(!fs::exists(dir.path("split")));
}

TEST_CASE("bad input: a truncated or garbage glb is one line for render and gen-episodes, and a failed episode in eval",
          "[cli]") {
  const House& h = house();
  TempDir dir("stegnav-bad-glb");
  const std::string bytes = read_text(h.mesh);
  REQUIRE(bytes.size() > 20000);
  // a copy of the house whose mesh is cut after 20,000 bytes, and one of garbage
  const std::string cut_folder = dir.path("scenes/val/00012-cut");
  const std::string junk_folder = dir.path("junk/val/00013-junk");
  struct Broken {
    std::string folder, name, bytes;
  };
  for (const Broken& b : {Broken{cut_folder, "cut", bytes.substr(0, 20000)}, Broken{junk_folder, "junk", std::string(5000, 'x')}}) {
    fs::create_directories(b.folder);
    for (const char* tail : {".semantic.glb", ".semantic.txt", ".scene_info.json"}) {
      fs::copy_file(h.scene_dir + "/" + h.name + tail, b.folder + "/" + b.name + tail);
    }
    write_text(b.folder + "/" + b.name + ".glb", b.bytes);
  }
  const std::string cut = cut_folder + "/cut.glb";
  const std::string junk = junk_folder + "/junk.glb";
  check_one_error_line(stegnav_in_source(render_command(cut, dir.path("frame"))),
                       {cut, "truncated GLB file (its header declares " + std::to_string(bytes.size()) + " bytes"});
  CHECK(!fs::exists(dir.path("frame/rgb.png")));
  check_one_error_line(stegnav_in_source(render_command(junk, dir.path("frame"))),
                       {junk, "not a GLB file"});
  check_one_error_line(stegnav_in_source(gen_episodes_command(dir.path("junk/val"), dir.path("split"))),
                       {junk, "not a GLB file"});
  CHECK(!fs::exists(dir.path("split/content/junk.json.gz")));

  // eval: the episode of the truncated scene fails, the house's episode runs
  const std::string scenes = scenes_with_house(dir.path("scenes"));
  json bad = episode(0, 2);
  bad["tasks"] = json::array({object_task(good_category())});
  const std::string split = write_split(dir.path("episodes"), {good_house_file(), moved_to("00012-cut", "cut", bad)});
  const std::string out = dir.path("run");
  const CommandResult run = stegnav_in_source(eval_command(scenes, split, out));
  check_recorded_failure(run, out, /*episode_crashed=*/true, 0, cut + ": cannot load mesh: truncated GLB file");
}

TEST_CASE("bad input: a scene with no navigable floor is one line for geodesic and a failed episode in eval", "[cli]") {
  TempDir dir("stegnav-bad-floor");
  const std::string scenes = scenes_with_house(dir.path("scenes"));
  const std::string folder = scenes + "/val/00014-bare";
  write_floorless_scene(folder, "bare");
  check_one_error_line(stegnav_in_source("geodesic --scene " + shell_quote(folder + "/bare.glb") +
                                         " --from 1,0,1 --to 3,0,3"),
                       {"bare", "no navigable floor"});
  json bad = episode(0, 2);
  bad["tasks"] = json::array({object_task(good_category())});
  const std::string split = write_split(dir.path("episodes"), {good_house_file(), moved_to("00014-bare", "bare", bad)});
  const std::string out = dir.path("run");
  check_recorded_failure(stegnav_in_source(eval_command(scenes, split, out)), out, /*episode_crashed=*/true, 0,
                         "bare: no navigable floor");
}

TEST_CASE("bad input: an episode starting off the navmesh is recorded as failed and the run goes on",
          "[cli]") {
  TempDir dir("stegnav-bad-start");
  json bad = episode(0, 2);
  bad["start_position"] = json::array({100.0, 0.0, 100.0});
  const std::string split = house_split(dir.path("episodes"), bad);
  const std::string out = dir.path("run");
  check_recorded_failure(stegnav_in_source(eval_command(house().scenes, split, out)), out, /*episode_crashed=*/true,
                         0, "agent start (100, 0, 100) is not on the navmesh");
  // every subtask of the episode is recorded, failed, with the error
  int lines = 0;
  for (const json& line : read_jsonl(out + "/subtasks.jsonl")) lines += line.at("episode") == "0";
  CHECK(lines == 2);
}

TEST_CASE("bad input: an unreachable goal fails its subtask and the episode goes on", "[cli]") {
  TempDir dir("stegnav-bad-goal");
  const json unreachable = object_task(good_category());
  const std::string category = unreachable.at(0).get<std::string>();
  json goals = house().file.at("goals");
  // every view point of the category off the floor: no path from anywhere
  for (json& instance : goals.at(goal_key(category))) {
    for (json& view : instance.at("view_points")) view.at("agent_state")["position"] = {100.0, 0.0, 100.0};
  }
  json bad = episode(0, 2);
  bad["tasks"] = json::array({unreachable, object_task(category)});
  const std::string split = house_split(dir.path("episodes"), bad, goals);
  const std::string out = dir.path("run");
  check_recorded_failure(stegnav_in_source(eval_command(house().scenes, split, out)), out, /*episode_crashed=*/false,
                         0, "episode 0: subtask 0: no view point of the goal is reachable from the start");
}

TEST_CASE("bad input: an unknown category is one line naming file, episode and field, before any work", "[cli]") {
  TempDir dir("stegnav-bad-category");
  json bad = episode(0, 2);
  bad["tasks"][1] = json::array({"no-such-category", "object", nullptr});
  const std::string split = house_split(dir.path("episodes"), bad);
  const std::string file = split + "/content/" + house().name + ".json";
  const std::vector<std::string> parts = {file, "episode 0: tasks[1][0] = \"no-such-category\"",
                                          "no goals[\"" + goal_key("no-such-category") + "\"]"};
  const std::string out = dir.path("run");
  check_one_error_line(stegnav_in_source(eval_command(house().scenes, split, out)), parts);
  CHECK(!fs::exists(out));
  check_one_error_line(stegnav_in_source("dataset stats " + shell_quote(split)), parts);
}

TEST_CASE("bad input: a missing image-goal file is rendered from its camera, a broken image-goal reference is one line",
          "[cli]") {
  const House& h = house();
  TempDir dir("stegnav-bad-image");
  const json image = image_task();
  const std::string object_id = image.at(2).get<std::string>();
  const int index = image.at(3).get<int>();
  // the PNG the subtask names, left out of a copy of the images folder
  std::string png;
  for (const json& instance : h.file.at("goals").at(goal_key(image.at(0).get<std::string>()))) {
    if (instance.at("object_id") == object_id) {
      png = instance.at("image_goals").at(static_cast<size_t>(index)).at("image_path").get<std::string>();
    }
  }
  REQUIRE(!png.empty());
  json bad = episode(0, 2);
  bad["tasks"] = json::array({image, object_task(good_category())});
  bad["episode_id"] = 0;
  json good = good_episode();
  good["episode_id"] = 1;
  const std::string split = write_split(dir.path("episodes"), {{h.name, json::array({bad, good}), h.file.at("goals")}},
                                        /*link_images=*/false);
  fs::copy(h.images, split + "/content/" + h.name, fs::copy_options::recursive);
  const std::string missing = split + "/content/" + png;
  REQUIRE(fs::remove(missing));
  const std::string out = dir.path("run");
  // the PNG is a cache of the render: the goal is rendered from its camera, with one warning naming the file
  const CommandResult run = stegnav_in_source(eval_command(h.scenes, split, out));
  INFO(run.stderr_text);
  CHECK(run.exit_code == 0);
  const std::vector<std::string> messages = message_lines(run);
  REQUIRE(messages.size() == 1);
  CHECK(contains(messages[0], "warning: " + missing + ": missing; the image goal is rendered from its camera instead"));
  const std::vector<json> subtasks = read_jsonl(out + "/subtasks.jsonl");
  const json* first = line_of(subtasks, "0", 0);
  REQUIRE(first != nullptr);
  CHECK(first->at("crashed") == false);
  CHECK(first->at("modality") == "image");

  // an image goal index beyond the instance's image_goals: the file is rejected as read
  json broken = bad;
  broken["tasks"][0][3] = 99;
  const std::string broken_split = house_split(dir.path("broken"), broken);
  const std::string out2 = dir.path("run2");
  check_one_error_line(stegnav_in_source(eval_command(h.scenes, broken_split, out2)),
                       {broken_split + "/content/" + h.name + ".json", "episode 0: tasks[0][3] = 99: out of range",
                        "image_goals"});
  CHECK(!fs::exists(out2));
}

TEST_CASE("bad input: a config typo is one line naming the file and the field, before any work", "[cli]") {
  TempDir dir("stegnav-bad-config");
  const std::string nested = dir.path("nested.json");
  write_text(nested, R"({"profile": "default", "camera": {"width_px": 256, "heigth_px": 256}})");
  const std::string top = dir.path("top.json");
  write_text(top, R"({"profile": "default", "thread": 2})");
  const std::string out = dir.path("run");
  check_one_error_line(stegnav_in_source(eval_command(house().scenes, house().episodes, out, "", nested)),
                       {nested + ": camera.heigth_px: unknown field"});
  check_one_error_line(stegnav_in_source(eval_command(house().scenes, house().episodes, out, "", top)),
                       {top + ": thread: unknown field"});
  CHECK(!fs::exists(out));
}

TEST_CASE("bad input: an unwritable output folder is one line naming it, nothing written", "[cli]") {
  const House& h = house();
  TempDir dir("stegnav-bad-out");
  // a folder that cannot be created (its parent is a file)
  write_text(dir.path("file"), "x");
  const std::string below_file = dir.path("file/out");
  check_one_error_line(stegnav_in_source(eval_command(h.scenes, h.episodes, below_file)),
                       {below_file + ": cannot create the run folder: Not a directory"});
  check_one_error_line(stegnav_in_source(render_command(h.mesh, below_file)),
                       {below_file + ": cannot create output folder: Not a directory"});
  check_one_error_line(stegnav_in_source(gen_episodes_command(h.scenes + "/val", below_file)),
                       {below_file + "/content: cannot create folder: Not a directory"});
  // an existing folder that cannot be written: a read-only tmpfs as root, else no write permission
  const std::string locked = dir.path("locked");
  Tmpfs read_only(locked, "ro,size=64k");
  if (!read_only.mounted()) {
    if (::geteuid() == 0) {
      WARN("cannot mount a read-only tmpfs and root ignores permissions: the read-only folder case is not run");
      return;
    }
    ::chmod(locked.c_str(), 0555);
  }
  const CommandResult eval = stegnav_in_source(eval_command(h.scenes, h.episodes, locked));
  check_one_error_line(eval, {locked + "/subtasks.jsonl: cannot open for appending: "});
  CHECK(fs::is_empty(locked));
  check_one_error_line(stegnav_in_source(render_command(h.mesh, locked)),
                       {locked + "/rgb.png: cannot write image: "});
  check_one_error_line(stegnav_in_source(gen_episodes_command(h.scenes + "/val", locked)),
                       {locked + "/content: cannot create folder: "});
  CHECK(fs::is_empty(locked));
  if (!read_only.mounted()) ::chmod(locked.c_str(), 0755);
}

TEST_CASE("bad input: a full disk stops eval with one line, keeps the written lines, and --resume completes the run",
          "[cli]") {
  const House& h = house();
  TempDir dir("stegnav-bad-disk");
  const std::string disk = dir.path("disk");
  // a 1 MiB tmpfs with 36 KiB (nine 4 KiB pages) left (the filler is the
  // space freed later): the manifest, which names every setting (the
  // detector's vocabulary and tables among them) and data file, takes six
  // pages (20.6 KB), the first episode's lines three more (its subtask lines
  // are just over 4 KiB), and the second's do not fit; without mount rights,
  // a 24 KiB file-size limit instead (the manifest fits under it)
  Tmpfs tmpfs(disk, "size=1m");
  const std::string filler = disk + "/filler";
  std::string limit;  // the shell prefix that makes writes fail
  if (tmpfs.mounted()) {
    write_text(filler, std::string(988 * 1024, '\0'));
  } else {
    limit = "trap '' XFSZ; ulimit -f 24; ";
  }
  auto limited = [&](const std::string& arguments) {
    return run_command("bash -c " + shell_quote(limit + stegnav_in_source_command(arguments)));
  };
  auto check_disk_error = [&](const CommandResult& result, const std::string& file_part) {
    INFO(result.stderr_text);
    CHECK(result.exit_code == 1);
    const std::vector<std::string> messages = message_lines(result);
    REQUIRE(messages.size() == 1);
    CHECK(contains(messages[0], file_part));
    CHECK((contains(messages[0], "No space left on device") || contains(messages[0], "File too large")));
  };

  SECTION("result lines") {
    if (!tmpfs.mounted()) {
      // a file-size limit the manifest fits under is more than this split's result lines need
      WARN("cannot mount a tmpfs: the full disk under result lines is not run (traces and render are)");
      return;
    }
    const std::string out = disk + "/run";
    const CommandResult full = limited(eval_command(h.scenes, h.episodes, out, "--no-traces"));
    check_disk_error(full, out + "/");
    CHECK(tmp_files(disk).empty());
    // what was written is whole lines, every episode line with all its subtask lines
    const std::string subtasks_before = read_text(out + "/subtasks.jsonl");
    const std::string episodes_before = read_text(out + "/episodes.jsonl");
    CHECK((subtasks_before.empty() || subtasks_before.back() == '\n'));
    CHECK((episodes_before.empty() || episodes_before.back() == '\n'));
    const std::vector<json> done = read_jsonl(out + "/episodes.jsonl");
    CHECK(!done.empty());
    CHECK(read_jsonl(out + "/subtasks.jsonl").size() >= done.size());
    // space freed: --resume keeps those lines and finishes the run
    if (tmpfs.mounted()) fs::remove(filler);
    const CommandResult resumed = stegnav_in_source(eval_command(h.scenes, h.episodes, out, "--no-traces --resume"));
    INFO(resumed.stderr_text);
    REQUIRE(resumed.exit_code == 0);
    const std::vector<std::string> after = non_empty_lines(read_text(out + "/subtasks.jsonl"));
    const std::set<std::string> after_set(after.begin(), after.end());
    for (const std::string& line : non_empty_lines(episodes_before)) CHECK(contains(read_text(out + "/episodes.jsonl"), line));
    for (const std::string& line : non_empty_lines(subtasks_before)) {
      const json s = json::parse(line);
      bool episode_done = false;
      for (const json& e : done) episode_done = episode_done || e.at("episode") == s.at("episode");
      if (episode_done) CHECK(after_set.count(line) == 1);  // byte for byte
    }
    size_t subtasks = 0;
    for (const json& e : h.file.at("episodes")) subtasks += e.at("tasks").size();
    CHECK(read_jsonl(out + "/episodes.jsonl").size() == 2);
    CHECK(after.size() == subtasks);
    CHECK(json::parse(read_text(out + "/summary.json")).at("subtasks") == subtasks);
  }

  SECTION("traces and render") {
    // a trace lost to the full disk leaves its episode unrecorded, so --resume re-runs it
    const std::string split = house_split(dir.path("episodes"), episode(0, 2));
    const std::string out = disk + "/run";
    const CommandResult full = limited(eval_command(h.scenes, split, out));
    check_disk_error(full, out + "/traces/");
    CHECK(tmp_files(disk).empty());
    CHECK(read_jsonl(out + "/episodes.jsonl").empty());
    // render: one line, no partial image (and not libpng's own message)
    const CommandResult render = limited("render --scene " + shell_quote(h.mesh) +
                                         " --position 2,1.5,5 --yaw 0 --width 640 --height 480 --out " +
                                         shell_quote(disk + "/frame"));
    check_disk_error(render, disk + "/frame/");
    CHECK(tmp_files(disk).empty());
    CHECK(!fs::exists(disk + "/frame/rgb.png"));
    if (tmpfs.mounted()) fs::remove(filler);
    const CommandResult resumed = stegnav_in_source(eval_command(h.scenes, split, out, "--resume"));
    INFO(resumed.stderr_text);
    REQUIRE(resumed.exit_code == 0);
    REQUIRE(read_jsonl(out + "/episodes.jsonl").size() == 2);
    for (const char* id : {"0", "1"}) {
      CHECK(fs::is_regular_file(out + "/traces/" + h.name + "__" + id + ".json"));
    }
  }
}

}  // namespace stegnav::test

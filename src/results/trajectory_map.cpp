#include "stegnav/results/trajectory_map.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>

#include <opencv2/imgproc.hpp>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/image_io.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/dataset/goat_episode.hpp"
#include "stegnav/dataset/split_layout.hpp"
#include "stegnav/results/manifest.hpp"
#include "stegnav/results/result_reader.hpp"

namespace stegnav::results {
namespace {

namespace fs = std::filesystem;

// colours (BGR)
const cv::Scalar kWhite(255, 255, 255), kFloor(225, 225, 225), kInk(20, 20, 20);
const cv::Scalar kPath(220, 60, 20), kStart(40, 170, 40), kFrontier(0, 140, 255), kObject(160, 40, 150);
const cv::Scalar kTarget(0, 0, 230), kStop(0, 0, 0);
constexpr int kMapFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr int kTitleHeight_px = 46, kLegendHeight_px = 24, kMinWidth_px = 560;
constexpr double kLevelWindow_m = 0.5;  // floors this close to the walked level are drawn

// one subtask's trace entry, as the map reads it
struct TraceSubtask {
  std::vector<Vec3f> path_m;            // every decision's path, in order
  std::optional<Vec3f> start_m;         // the first point, or the previous subtask's last
  struct Goal {
    std::string kind;                   // object, frontier, image
    Vec3f position_m;
    bool target = false;                // an object goal on a target instance
    int number = 0;                     // 1-based decision order
  };
  std::vector<Goal> goals;
  std::set<std::uint32_t> targets;
  std::string stop_reason;
};

Vec3f point_of(const nlohmann::json& j) {
  return Vec3f(j.at(0).get<float>(), j.at(1).get<float>(), j.at(2).get<float>());
}

std::vector<Vec3f> walked_points(const nlohmann::json& subtask) {
  std::vector<Vec3f> points;
  for (const nlohmann::json& d : subtask.at("decisions")) {
    for (const nlohmann::json& p : d.at("path")) points.push_back(point_of(p));
  }
  return points;
}

const nlohmann::json* find_subtask(const nlohmann::json& trace_subtasks, int index) {
  for (const nlohmann::json& s : trace_subtasks) {
    if (s.value("index", -1) == index) return &s;
  }
  return nullptr;
}

TraceSubtask read_trace_subtask(const nlohmann::json& trace_subtasks, int index) {
  const nlohmann::json* entry = find_subtask(trace_subtasks, index);
  if (entry == nullptr) throw Error(cat("trace: no subtask ", index));
  TraceSubtask s;
  try {
    s.path_m = walked_points(*entry);
    // where the subtask began: its first step, unless an earlier subtask ended somewhere
    for (int before = index - 1; before >= 0 && !s.start_m; --before) {
      if (const nlohmann::json* previous = find_subtask(trace_subtasks, before)) {
        const std::vector<Vec3f> walked = walked_points(*previous);
        if (!walked.empty()) s.start_m = walked.back();
      }
    }
    if (!s.start_m && !s.path_m.empty()) s.start_m = s.path_m.front();
    for (const nlohmann::json& id : entry->at("targets")) s.targets.insert(id.get<std::uint32_t>());
    const nlohmann::json& decisions = entry->at("decisions");
    for (size_t i = 0; i < decisions.size(); ++i) {
      const nlohmann::json& d = decisions[i];
      if (!d.contains("goal_position")) continue;
      TraceSubtask::Goal goal{d.at("goal_kind").get<std::string>(), point_of(d.at("goal_position")), false,
                              static_cast<int>(i) + 1};
      const auto instance = d.find("ground_truth_instance");
      goal.target = instance != d.end() && instance->is_number() && s.targets.count(instance->get<std::uint32_t>());
      s.goals.push_back(goal);
    }
    s.stop_reason = entry->value("stop_reason", "");
  } catch (const nlohmann::json::exception& e) {
    throw Error(cat("trace: subtask ", index, ": ", e.what()));
  }
  return s;
}

// world (x, z) -> picture pixels: x to the right, z downwards
struct MapFrame {
  double min_x_m = 0.0, min_z_m = 0.0;
  int width_px = 0, height_px = 0;
  cv::Point pixel(const Vec3f& p_m) const {
    return {static_cast<int>(std::lround((p_m.x() - min_x_m) * kTrajectoryMapPxPerMetre)),
            kTitleHeight_px + static_cast<int>(std::lround((p_m.z() - min_z_m) * kTrajectoryMapPxPerMetre))};
  }
};

// the cells of the floor at the walked level
bool shown_cell(const MapScene::Cell& cell, double level_m) {
  return std::abs(cell.floor_m - level_m) <= kLevelWindow_m;
}

double walked_level_m(const MapScene& scene, const TraceSubtask& s) {
  if (s.start_m) return s.start_m->y();
  double lowest_m = scene.cells.empty() ? 0.0 : scene.cells.front().floor_m;
  for (const MapScene::Cell& cell : scene.cells) lowest_m = std::min<double>(lowest_m, cell.floor_m);
  return lowest_m;
}

// the (x, z) corner of a cell, at height 0
Vec3f cell_corner(const MapScene& scene, const MapScene::Cell& cell) {
  return Vec3f(static_cast<float>(scene.origin_x_m + cell.x * scene.cell_m), 0.0f,
               static_cast<float>(scene.origin_z_m + cell.z * scene.cell_m));
}

// the floor's bounding box with everything drawn on it, plus the margin
MapFrame frame_of(const MapScene& scene, double level_m, const TraceSubtask& s, const std::vector<Box3f>& targets) {
  Box3f box;
  const float cell_m = static_cast<float>(scene.cell_m);
  for (const MapScene::Cell& cell : scene.cells) {
    if (!shown_cell(cell, level_m)) continue;
    const Vec3f corner = cell_corner(scene, cell);
    box.extend(corner);
    box.extend(Vec3f(corner + Vec3f(cell_m, 0.0f, cell_m)));
  }
  for (const Vec3f& p : s.path_m) box.extend(p);
  for (const TraceSubtask::Goal& g : s.goals) box.extend(g.position_m);
  for (const Box3f& t : targets) box.extend(t);
  if (box.empty()) box.extend(Vec3f::Zero());
  MapFrame frame;
  frame.min_x_m = box.min_m.x() - kTrajectoryMapMargin_m;
  frame.min_z_m = box.min_m.z() - kTrajectoryMapMargin_m;
  const double width_m = box.max_m.x() - box.min_m.x() + 2 * kTrajectoryMapMargin_m;
  const double depth_m = box.max_m.z() - box.min_m.z() + 2 * kTrajectoryMapMargin_m;
  frame.width_px = std::max(kMinWidth_px, static_cast<int>(std::ceil(width_m * kTrajectoryMapPxPerMetre)));
  frame.height_px = kTitleHeight_px + static_cast<int>(std::ceil(depth_m * kTrajectoryMapPxPerMetre)) + kLegendHeight_px;
  return frame;
}

void draw_floor(cv::Mat& image, const MapFrame& frame, const MapScene& scene, double level_m) {
  const float cell_m = static_cast<float>(scene.cell_m);
  for (const MapScene::Cell& cell : scene.cells) {
    if (!shown_cell(cell, level_m)) continue;
    const Vec3f corner = cell_corner(scene, cell);
    const cv::Point a = frame.pixel(corner);
    const cv::Point b = frame.pixel(Vec3f(corner + Vec3f(cell_m, 0.0f, cell_m)));
    cv::rectangle(image, a, b - cv::Point(1, 1), kFloor, cv::FILLED);
  }
}

void draw_cross(cv::Mat& image, cv::Point c, int half_px, const cv::Scalar& colour) {
  cv::line(image, c + cv::Point(-half_px, -half_px), c + cv::Point(half_px, half_px), colour, 3, cv::LINE_AA);
  cv::line(image, c + cv::Point(-half_px, half_px), c + cv::Point(half_px, -half_px), colour, 3, cv::LINE_AA);
}

void draw_goal(cv::Mat& image, const TraceSubtask::Goal& goal, cv::Point c) {
  if (goal.kind == "frontier") {
    cv::circle(image, c, 5, kFrontier, cv::FILLED, cv::LINE_AA);
  } else if (goal.kind == "object") {
    cv::rectangle(image, c - cv::Point(5, 5), c + cv::Point(5, 5), kObject, goal.target ? cv::FILLED : 2);
  } else {
    const std::vector<cv::Point> diamond = {c + cv::Point(0, -6), c + cv::Point(6, 0), c + cv::Point(0, 6),
                                            c + cv::Point(-6, 0)};
    cv::polylines(image, diamond, true, kObject, 2, cv::LINE_AA);
  }
  cv::putText(image, std::to_string(goal.number), c + cv::Point(7, -6), kMapFont, 0.4, kInk, 1, cv::LINE_AA);
}

void draw_legend(cv::Mat& image) {
  int x = 8;
  const int y = image.rows - kLegendHeight_px / 2;
  const auto label = [&](const std::string& text) {
    cv::putText(image, text, {x + 10, y + 4}, kMapFont, 0.38, kInk, 1, cv::LINE_AA);
    int baseline = 0;
    x += 10 + cv::getTextSize(text, kMapFont, 0.38, 1, &baseline).width + 14;
  };
  cv::line(image, {x - 4, y}, {x + 6, y}, kPath, 2, cv::LINE_AA);
  label("path");
  cv::circle(image, {x + 2, y}, 5, kStart, cv::FILLED, cv::LINE_AA);
  label("start");
  cv::circle(image, {x + 2, y}, 5, kFrontier, cv::FILLED, cv::LINE_AA);
  label("frontier");
  cv::rectangle(image, {x - 3, y - 5}, {x + 7, y + 5}, kObject, 2);
  label("object (filled: target)");
  draw_cross(image, {x + 2, y}, 4, kTarget);
  label("target");
  cv::circle(image, {x + 2, y}, 6, kStop, 2, cv::LINE_AA);
  label("stop");
}

std::string title_line_1(const SubtaskResult& r) {
  return cat(dataset::scene_file_of(r.record.scene_id), "  episode ", r.record.episode_id.str(), "  subtask ",
             r.record.subtask_index, "  ", dataset::to_string(r.record.modality), ": ", r.category);
}

std::string title_line_2(const SubtaskResult& r, const TraceSubtask& s) {
  std::string outcome = r.success ? std::string("success")
                                  : cat("failed: ", r.error_category == ErrorCategory::none
                                                        ? std::string(r.crashed ? "crashed" : "unclassified")
                                                        : std::string(display_name(r.error_category)));
  return cat(outcome, s.stop_reason.empty() ? "" : "  (stop: " + s.stop_reason + ")");
}

RgbImage to_rgb_image(const cv::Mat& bgr) {
  RgbImage image(bgr.cols, bgr.rows);
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b& p = bgr.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = p[2 - c];
    }
  }
  return image;
}

}  // namespace

std::vector<size_t> choose_map_subtasks(const std::vector<SubtaskResult>& subtasks, size_t max_maps) {
  std::vector<size_t> chosen;
  bool have_success = false;
  std::set<ErrorCategory> have_failure;
  for (size_t i = 0; i < subtasks.size() && chosen.size() < max_maps; ++i) {
    const SubtaskResult& s = subtasks[i];
    if (s.success ? !have_success : have_failure.count(s.error_category) == 0) chosen.push_back(i);
    if (s.success) {
      have_success = true;
    } else {
      have_failure.insert(s.error_category);
    }
  }
  return chosen;
}

RgbImage draw_trajectory_map(const MapScene& scene, const nlohmann::json& trace_subtasks, const SubtaskResult& result) {
  const TraceSubtask s = read_trace_subtask(trace_subtasks, result.record.subtask_index);
  std::vector<Box3f> targets;
  for (std::uint32_t id : s.targets) {
    const auto found = scene.object_boxes.find(id);
    if (found != scene.object_boxes.end()) targets.push_back(found->second);
  }
  const double level_m = walked_level_m(scene, s);
  const MapFrame frame = frame_of(scene, level_m, s, targets);
  cv::Mat image(frame.height_px, frame.width_px, CV_8UC3, kWhite);
  draw_floor(image, frame, scene, level_m);

  // the walk, from the start
  std::vector<cv::Point> walk;
  if (s.start_m) walk.push_back(frame.pixel(*s.start_m));
  for (const Vec3f& p : s.path_m) walk.push_back(frame.pixel(p));
  if (walk.size() > 1) cv::polylines(image, walk, false, kPath, 2, cv::LINE_AA);
  // the targets (footprint, cross at the centre) under the goals: a chosen target stays visible
  for (const Box3f& box : targets) {
    cv::rectangle(image, frame.pixel(box.min_m), frame.pixel(box.max_m), kTarget, 1);
    draw_cross(image, frame.pixel(box.center_m()), 8, kTarget);
  }
  for (const TraceSubtask::Goal& goal : s.goals) draw_goal(image, goal, frame.pixel(goal.position_m));
  if (s.start_m) cv::circle(image, frame.pixel(*s.start_m), 6, kStart, cv::FILLED, cv::LINE_AA);
  if (!walk.empty()) cv::circle(image, walk.back(), 8, kStop, 2, cv::LINE_AA);

  cv::rectangle(image, {0, 0}, {frame.width_px - 1, kTitleHeight_px - 1}, kWhite, cv::FILLED);
  cv::putText(image, title_line_1(result), {8, 18}, kMapFont, 0.45, kInk, 1, cv::LINE_AA);
  cv::putText(image, title_line_2(result, s), {8, 38}, kMapFont, 0.45, kInk, 1, cv::LINE_AA);
  cv::rectangle(image, {0, frame.height_px - kLegendHeight_px}, {frame.width_px - 1, frame.height_px - 1}, kWhite,
                cv::FILLED);
  draw_legend(image);
  return to_rgb_image(image);
}

namespace {

// the stem batch_runner gives a trace: "<scene file stem>__<episode>", '/' and ' ' as '_'
std::string trace_stem(const std::string& scene_id, const std::string& episode_id) {
  std::string name = fs::path(dataset::scene_file_of(scene_id)).stem().string() + "__" + episode_id;
  for (char& c : name) {
    if (c == '/' || c == ' ') c = '_';
  }
  return name;
}

// the "navmesh" section of a run's config, null when it has none
nlohmann::json run_nav_section(const Manifest& manifest) {
  return manifest.config.is_object() && manifest.config.contains("navmesh") ? manifest.config.at("navmesh") : nlohmann::json();
}

class MapSceneCache {
 public:
  const MapScene& get(const std::string& mesh_path, const nlohmann::json& nav) {
    const std::string key = dataset::floor_map_key(mesh_path, nav);
    auto found = scenes_.find(key);
    if (found == scenes_.end()) found = scenes_.emplace(key, dataset::load_floor_map(mesh_path, nav)).first;
    return found->second;
  }

 private:
  std::map<std::string, MapScene> scenes_;
};

// one run's maps into `folder`; what could not be drawn goes into `problems`
std::vector<std::string> run_maps(const std::string& run_dir, const std::string& folder, size_t max_maps,
                                  MapSceneCache* cache, std::set<std::string>* problems) {
  if (!fs::is_directory(run_dir + "/traces")) throw Error("no traces/ folder");
  const Manifest manifest = read_manifest(run_dir);
  const nlohmann::json nav = run_nav_section(manifest);
  const std::vector<SubtaskResult> subtasks = read_run_results(run_dir).subtasks;
  std::vector<std::string> files;
  for (size_t i : choose_map_subtasks(subtasks, max_maps)) {
    const SubtaskResult& s = subtasks[i];
    const std::string stem = trace_stem(s.record.scene_id, s.record.episode_id.str());
    const std::string trace_path = run_dir + "/traces/" + stem + ".json";
    try {
      if (!fs::is_regular_file(trace_path)) throw Error(cat("no trace ", stem, ".json"));
      const MapScene& scene = cache->get(dataset::resolve_scene_mesh(manifest.scenes_dir, s.record.scene_id), nav);
      const nlohmann::json trace = read_json_file(trace_path);
      const RgbImage image = draw_trajectory_map(scene, trace.at("subtasks"), s);
      fs::create_directories(folder);
      const std::string path = cat(folder, "/", stem, "_", s.record.subtask_index, ".png");
      write_rgb_png(path, image);
      files.push_back(path);
    } catch (const Error& e) {
      problems->insert(e.what());
    } catch (const nlohmann::json::exception& e) {
      problems->insert(cat(trace_path, ": ", e.what()));
    }
  }
  return files;
}

}  // namespace

TrajectoryMapsOutput write_trajectory_maps(const std::vector<std::string>& run_dirs, const std::string& out_dir,
                                           size_t max_maps_per_run) {
  TrajectoryMapsOutput output;
  if (max_maps_per_run == 0) return output;
  MapSceneCache cache;
  std::set<std::string> used;
  for (const std::string& run_dir : run_dirs) {
    std::string name = run_folder_name(run_dir);
    for (int n = 2; !used.insert(name).second; ++n) name = cat(run_folder_name(run_dir), "_", n);
    std::set<std::string> problems;
    try {
      const std::vector<std::string> files =
          run_maps(run_dir, out_dir + "/trajectories/" + name, max_maps_per_run, &cache, &problems);
      output.files.insert(output.files.end(), files.begin(), files.end());
    } catch (const Error& e) {
      problems.insert(e.what());
    }
    if (problems.empty()) continue;
    std::string text;
    for (const std::string& p : problems) text += (text.empty() ? "" : "; ") + p;
    output.warnings.push_back(cat(run_dir, ": trajectory maps skipped: ", text));
  }
  return output;
}

}  // namespace stegnav::results

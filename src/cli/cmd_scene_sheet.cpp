// stegnav scene-sheet: one PNG showing a generated scene at a glance.
#include <opencv2/core.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "scene_sheet.hpp"
#include "stegnav/core/image_io.hpp"
#include "stegnav/sim/renderer.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace stegnav::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSceneSheetHelp = R"(usage: stegnav scene-sheet SCENE_DIR --out sheet.png [options]

Draws a contact sheet of a scene written by `stegnav gen-scenes`: a top-down
map (rooms coloured by type and labelled, walls, doors, object footprints
labelled "category #id", the cameras of the views as numbered arrows) above
rendered views (Embree) from the largest rooms. SCENE_DIR holds
<name>.glb and <name>.scene_info.json (with the semantic pair beside them).

options:
  --out FILE          PNG to write
  --views N           rendered views, one per room, largest rooms first (default 4, 0 for the map only)
  --view-size WxH     size of each view in pixels (default 400x300)
  --scale PX          map pixels per metre (default 60)
)";

// <dir>/<name>.scene_info.json -> <name>; exactly one must be there.
std::string scene_stem(const std::string& dir) {
  const std::string suffix = ".scene_info.json";
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string file = entry.path().filename().string();
    if (file.size() > suffix.size() && file.compare(file.size() - suffix.size(), suffix.size(), suffix) == 0) {
      names.push_back(file.substr(0, file.size() - suffix.size()));
    }
  }
  if (ec) throw Error(cat(dir, ": cannot read folder: ", ec.message()));
  if (names.size() != 1) {
    throw Error(cat(dir, ": expected one <name>.scene_info.json (a folder written by stegnav gen-scenes), found ",
                    names.size()));
  }
  return names.front();
}

// A camera near one end of the room's long axis, looking along it and a
// little down, at 1.5 m; the centre when that spot is inside an object.
CameraPose room_view(const scene::RoomInfo& room, const scene::SceneInfo& info) {
  Vec2f lo = room.polygon_xz.front(), hi = lo;
  for (const Vec2f& p : room.polygon_xz) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Vec2f centre = 0.5f * (lo + hi), size = hi - lo;
  const bool long_x = size.x() >= size.y();
  CameraPose pose;
  pose.pitch_deg = -20.0;
  pose.yaw_deg = long_x ? -90.0 : 180.0;  // towards +x, else towards +z
  const float back = 0.3f * (long_x ? size.x() : size.y());
  const Vec3f behind = long_x ? Vec3f(centre.x() - back, 1.5f, centre.y()) : Vec3f(centre.x(), 1.5f, centre.y() - back);
  auto inside_object = [&](const Vec3f& p) {
    for (const scene::ObjectInfo& o : info.objects) {
      if ((p.array() >= o.bounds_m.min_m.array() - 0.2f).all() && (p.array() <= o.bounds_m.max_m.array() + 0.2f).all()) {
        return true;
      }
    }
    return false;
  };
  pose.position_m = inside_object(behind) ? Vec3f(centre.x(), 1.5f, centre.y()) : behind;
  return pose;
}

cv::Mat to_mat(const RgbImage& image) {
  cv::Mat mat(image.height(), image.width(), CV_8UC3);
  std::copy(image.data(), image.data() + image.values().size(), mat.data);
  return mat;
}

RgbImage to_image(const cv::Mat& mat) {
  RgbImage image(mat.cols, mat.rows);
  const cv::Mat continuous = mat.isContinuous() ? mat : mat.clone();
  std::copy(continuous.data, continuous.data + image.values().size(), image.data());
  return image;
}

void parse_size(const std::string& text, int* width, int* height) {
  const size_t x = text.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    *width = std::stoi(text.substr(0, x));
    *height = std::stoi(text.substr(x + 1));
  } catch (const std::exception&) {
    throw Error(cat("stegnav scene-sheet: --view-size = '", text, "': expected WxH, e.g. 400x300"));
  }
  if (*width < 16 || *height < 16 || *width > 4096 || *height > 4096) {
    throw Error(cat("stegnav scene-sheet: --view-size = '", text, "': each side must be in [16, 4096]"));
  }
}

}  // namespace

int run_scene_sheet(const Arguments& arguments) {
  Args args("stegnav scene-sheet", arguments);
  if (args.flag("--help")) {
    std::printf("%s", kSceneSheetHelp);
    return 0;
  }
  const std::string out_path = args.required("--out");
  const int view_count = args.integer("--views", 4);
  int view_w = 400, view_h = 300;
  parse_size(args.value("--view-size").value_or("400x300"), &view_w, &view_h);
  const double scale = args.number("--scale", 60.0);
  const std::vector<std::string> positionals = args.positionals();
  args.finish();
  if (positionals.size() != 1) throw Error("stegnav scene-sheet: expected one SCENE_DIR (see --help)");
  if (view_count < 0 || view_count > 16) throw Error(cat("stegnav scene-sheet: --views = ", view_count, ": must be in [0, 16]"));
  if (!(scale >= 5.0 && scale <= 400.0)) throw Error(cat("stegnav scene-sheet: --scale = ", scale, ": must be in [5, 400]"));

  const std::string dir = positionals.front();
  const std::string stem = scene_stem(dir);
  const scene::SceneInfo info = scene::read_scene_info((fs::path(dir) / (stem + ".scene_info.json")).string());

  // one view per room, largest rooms first
  std::vector<const scene::RoomInfo*> rooms;
  for (const scene::RoomInfo& room : info.rooms) rooms.push_back(&room);
  std::stable_sort(rooms.begin(), rooms.end(), [](const auto* a, const auto* b) { return a->area_m2 > b->area_m2; });
  rooms.resize(std::min<size_t>(rooms.size(), static_cast<size_t>(view_count)));
  std::vector<SheetView> views;
  if (!rooms.empty()) {
    const auto scene = sim::load_scene((fs::path(dir) / (stem + ".glb")).string());
    auto renderer = sim::make_renderer(sim::RendererKind::embree, std::make_shared<const sim::RayCaster>(scene));
    for (const scene::RoomInfo* room : rooms) {
      Camera camera;
      camera.intrinsics.width_px = view_w;
      camera.intrinsics.height_px = view_h;
      camera.intrinsics.hfov_deg = 90.0;
      camera.pose = room_view(*room, info);
      sim::Frame frame;
      renderer->render(camera, &frame);
      views.push_back({camera.pose, cat(views.size() + 1, ": ", room->type, " (", room->region_id, ")"), to_mat(frame.rgb)});
    }
  }
  const cv::Mat map = draw_scene_map(info, views, scale);
  const cv::Mat sheet = tile_sheet(cat(info.scene, ": ", info.rooms.size(), " rooms, ", info.objects.size(), " objects"),
                                   map, views);
  write_rgb_png(out_path, to_image(sheet));
  std::printf("wrote %s (%d x %d: map and %zu views)\n", out_path.c_str(), sheet.cols, sheet.rows, views.size());
  return 0;
}

}  // namespace stegnav::cli

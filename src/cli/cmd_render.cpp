// stegnav render: one RGB-D + instance frame of a scene, written as PNGs.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "nav_options.hpp"
#include "stegnav/core/image_io.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/core/version.hpp"
#include "stegnav/sim/renderer.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace stegnav::cli {
namespace {

constexpr const char* kRenderHelp = R"(usage: stegnav render --scene FILE --position x,y,z --yaw DEG [options] --out DIR

Renders one frame of a scene and writes DIR/rgb.png (8-bit RGB), DIR/depth.png
(16-bit, millimetres of z-depth, 0 = no hit), DIR/instance.png (16-bit semantic
instance id of <scene>.semantic.txt, 0 = none) and DIR/meta.json.

options:
  --scene FILE        render mesh (.glb .gltf .obj .ply); semantic.{glb,txt} beside it are used
  --position x,y,z    camera optical centre in world metres (Habitat frame: y up)
  --yaw DEG           heading; 0 looks along -z, positive turns left
  --pitch DEG         camera tilt; negative looks down (default 0)
  --width W --height H  image size in pixels (default 640 x 480)
  --hfov DEG          horizontal field of view (default 90)
  --max-depth M       depth beyond M metres reads 0 (default 10)
  --renderer NAME     embree (default) or osmesa
  --out DIR           output folder (created when missing)
)";

nlohmann::json visible_instances(const sim::SceneAsset& scene, const InstanceImage& instance) {
  std::map<std::uint32_t, size_t> pixels;
  for (std::uint32_t id : instance.values()) {
    if (id != 0) ++pixels[id];
  }
  nlohmann::json list = nlohmann::json::array();
  for (const auto& [id, count] : pixels) {
    const sim::SemanticObject* object = scene.semantics.find(id);
    list.push_back({{"id", id}, {"category", object ? object->category : "unknown"}, {"pixels", count}});
  }
  return list;
}

}  // namespace

int run_render(const Arguments& arguments) {
  Args args("stegnav render", arguments);
  if (args.flag("--help")) {
    std::printf("%s%s", kRenderHelp, kUpOptionHelp);
    return 0;
  }
  const std::string scene_path = args.required("--scene");
  Camera camera;
  camera.pose.position_m = args.vec3("--position");
  camera.pose.yaw_deg = args.number("--yaw", 0.0);
  camera.pose.pitch_deg = args.number("--pitch", 0.0);
  camera.intrinsics.width_px = args.integer("--width", 640);
  camera.intrinsics.height_px = args.integer("--height", 480);
  camera.intrinsics.hfov_deg = args.number("--hfov", 90.0);
  sim::RenderConfig config;
  config.max_depth_m = args.number("--max-depth", 10.0);
  const sim::RendererKind kind = sim::parse_renderer_kind(args.value("--renderer").value_or("embree"));
  if (kind == sim::RendererKind::embree_raw_depth) throw Error("stegnav render: --renderer must be embree or osmesa");
  const std::string out_dir = args.required("--out");
  sim::SceneLoadOptions load;
  load.up = read_up_option(&args);
  args.finish();
  camera.intrinsics.validate();

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw Error(cat(out_dir, ": cannot create output folder: ", ec.message()));

  const auto scene = sim::load_scene(scene_path, load);
  auto caster = std::make_shared<const sim::RayCaster>(scene);
  auto renderer = sim::make_renderer(kind, caster, config);
  sim::Frame frame;
  const auto start = std::chrono::steady_clock::now();
  renderer->render(camera, &frame);
  const double render_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  const std::filesystem::path dir(out_dir);
  write_rgb_png((dir / "rgb.png").string(), frame.rgb);
  write_depth_png_mm((dir / "depth.png").string(), frame.depth);
  write_instance_png16((dir / "instance.png").string(), frame.instance);
  const nlohmann::json meta = {
      {"stegnav_version", version_string()},
      {"scene", scene_path},
      {"triangles", scene->mesh.triangle_count()},
      {"renderer", renderer->name()},
      {"camera",
       {{"position", {camera.pose.position_m.x(), camera.pose.position_m.y(), camera.pose.position_m.z()}},
        {"yaw_deg", camera.pose.yaw_deg},
        {"pitch_deg", camera.pose.pitch_deg},
        {"width", camera.intrinsics.width_px},
        {"height", camera.intrinsics.height_px},
        {"hfov_deg", camera.intrinsics.hfov_deg},
        {"focal_px", camera.intrinsics.focal_px()}}},
      {"max_depth_m", config.max_depth_m},
      {"depth_encoding", "uint16 millimetres of z-depth, 0 = no hit"},
      {"instance_encoding", "uint16 semantic.txt id, 0 = none"},
      {"render_ms", render_ms},
      {"visible_instances", visible_instances(*scene, frame.instance)},
  };
  write_json_file((dir / "meta.json").string(), meta);
  std::printf("wrote %s/{rgb,depth,instance}.png and meta.json (%d x %d, %s, %.2f ms)\n", out_dir.c_str(),
              camera.intrinsics.width_px, camera.intrinsics.height_px, renderer->name().c_str(), render_ms);
  return 0;
}

}  // namespace stegnav::cli

// stegnav bench render: frames/s of the renderers side by side in one run.
#include <chrono>
#include <cstdio>
#include <ctime>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/sim/renderer.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace stegnav::cli {
namespace {

constexpr const char* kHelp = R"(usage: stegnav bench render --scene FILE [--json] [--seconds S] [--threads N]

Frames/s and Mrays/s (one primary ray a pixel) at 256x256 and 640x480 for three
renderers in one run: embree-raw-depth (packet ray casting, no shading: the
ceiling), embree (RGB + depth + instance) and osmesa (rasterised, same outputs).
The camera sits 1.5 m above the floor at the scene's centre and turns through
twelve headings, pitched -30 degrees, HFOV 90.

options:
  --scene FILE   scene mesh
  --seconds S    time per renderer and size (default 2)
  --threads N    render threads (default 0 = all cores)
  --renderers L  comma list (default embree-raw-depth,embree,osmesa)
  --json         one JSON array of {renderer, width, height, fps, mrays_per_s, triangles}
)";

struct Measurement {
  std::string renderer;
  int width = 0, height = 0;
  double fps = 0.0, mrays_per_s = 0.0;
  double cpu_ms_per_frame = 0.0;  // process CPU time a frame, all threads: robust to a busy machine
  int frames = 0;
};

double process_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return parts;
}

Measurement measure(sim::Renderer& renderer, const sim::SceneAsset& scene, int width, int height,
                    double seconds) {
  Camera camera;
  camera.intrinsics = {width, height, 90.0};
  camera.pose.position_m = scene.bounds.center_m();
  camera.pose.position_m.y() = scene.bounds.min_m.y() + 1.5f;
  camera.pose.pitch_deg = -30.0;
  sim::Frame frame;
  for (int i = 0; i < 3; ++i) renderer.render(camera, &frame);  // warm-up
  Measurement m{renderer.name(), width, height};
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  double elapsed = 0.0;
  while (elapsed < seconds || m.frames < 10) {
    camera.pose.yaw_deg = 30.0 * (m.frames % 12);
    renderer.render(camera, &frame);
    ++m.frames;
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  m.cpu_ms_per_frame = 1e3 * (process_cpu_seconds() - cpu_start) / m.frames;
  m.fps = m.frames / elapsed;
  m.mrays_per_s = m.fps * width * height / 1e6;
  return m;
}

int bench_render(Args& args) {
  const std::string scene_path = args.required("--scene");
  const bool json = args.flag("--json");
  const double seconds = args.number("--seconds", 2.0);
  sim::RenderConfig config;
  config.threads = args.integer("--threads", 0);
  const auto names = split_list(args.value("--renderers").value_or("embree-raw-depth,embree,osmesa"));
  args.finish();

  const auto scene = sim::load_scene(scene_path);
  auto caster = std::make_shared<const sim::RayCaster>(scene);
  std::vector<Measurement> results;
  for (const std::string& name : names) {
    auto renderer = sim::make_renderer(sim::parse_renderer_kind(name), caster, config);
    for (auto [w, h] : {std::pair{256, 256}, std::pair{640, 480}}) {
      results.push_back(measure(*renderer, *scene, w, h, seconds));
    }
  }

  const size_t triangles = scene->mesh.triangle_count();
  if (json) {
    nlohmann::json out = nlohmann::json::array();
    for (const Measurement& m : results) {
      out.push_back({{"renderer", m.renderer}, {"width", m.width}, {"height", m.height}, {"fps", m.fps},
                     {"mrays_per_s", m.mrays_per_s}, {"triangles", triangles}, {"frames", m.frames},
                     {"cpu_ms_per_frame", m.cpu_ms_per_frame}});
    }
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
  }
  std::printf("scene %s: %zu triangles\n", scene_path.c_str(), triangles);
  std::printf("%-18s %10s %10s %10s %14s\n", "renderer", "size", "frames/s", "Mrays/s", "CPU ms/frame");
  for (const Measurement& m : results) {
    std::printf("%-18s %4dx%-5d %10.1f %10.1f %14.3f\n", m.renderer.c_str(), m.width, m.height, m.fps,
                m.mrays_per_s, m.cpu_ms_per_frame);
  }
  return 0;
}

}  // namespace

int run_bench(const Arguments& arguments) {
  if (arguments.empty() || arguments[0] == "--help") {
    std::printf("%s", kHelp);
    return arguments.empty() ? 2 : 0;
  }
  if (arguments[0] != "render") {
    throw Error(cat("stegnav bench: unknown benchmark '", arguments[0], "' (available: render)"));
  }
  Args args("stegnav bench render", Arguments(arguments.begin() + 1, arguments.end()));
  if (args.flag("--help")) {
    std::printf("%s", kHelp);
    return 0;
  }
  return bench_render(args);
}

}  // namespace stegnav::cli

// stegnav bench render: frames/s of the renderers side by side in one run.
#include <chrono>
#include <cstdio>
#include <thread>

#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "stegnav/core/elapsed.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/sim/renderer.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace stegnav::cli {
namespace {

constexpr const char* kBenchHelp = R"(usage: stegnav bench render --scene FILE [--json] [--seconds S] [--threads N]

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
  --mode M       frames (default): one frame at a time, spread over the render
                 threads; parallel: one renderer a core, each single-threaded,
                 rendering at once (how a batch evaluation renders), frames/s summed
  --json         one JSON array of {renderer, width, height, fps, mrays_per_s, triangles}
)";

struct Measurement {
  std::string renderer;
  int width = 0, height = 0;
  double fps = 0.0, mrays_per_s = 0.0;
  double cpu_ms_per_frame = 0.0;  // process CPU time a frame, all threads: robust to a busy machine
  int frames = 0;
};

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

// Frames rendered by one renderer for `seconds` (after a warm-up), the
// camera turning through twelve headings.
int render_for(sim::Renderer& renderer, const sim::SceneAsset& scene, int width, int height, double seconds,
               double* elapsed_s) {
  Camera camera;
  camera.intrinsics = {width, height, 90.0};
  camera.pose.position_m = scene.bounds.center_m();
  camera.pose.position_m.y() = scene.bounds.min_m.y() + 1.5f;
  camera.pose.pitch_deg = -30.0;
  sim::Frame frame;
  for (int i = 0; i < 3; ++i) renderer.render(camera, &frame);  // warm-up
  const auto start = std::chrono::steady_clock::now();
  int frames = 0;
  double elapsed = 0.0;
  while (elapsed < seconds || frames < 10) {
    camera.pose.yaw_deg = 30.0 * (frames % 12);
    renderer.render(camera, &frame);
    ++frames;
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  *elapsed_s = elapsed;
  return frames;
}

// `workers` renderers (one per thread) render at once; frames/s is their sum.
// workers == 0: one renderer that spreads each frame over the render threads.
Measurement measure(const std::string& name, const sim::RayCasterPtr& caster, const sim::RenderConfig& config,
                    int workers, int width, int height, double seconds) {
  Measurement m{name, width, height};
  const double cpu_start = process_cpu_seconds();
  if (workers == 0) {
    auto renderer = sim::make_renderer(sim::parse_renderer_kind(name), caster, config);
    m.renderer = renderer->name();
    double elapsed = 0.0;
    m.frames = render_for(*renderer, caster->scene(), width, height, seconds, &elapsed);
    m.fps = m.frames / elapsed;
  } else {
    sim::RenderConfig one_thread = config;
    one_thread.threads = 1;
    std::vector<std::unique_ptr<sim::Renderer>> renderers;
    for (int w = 0; w < workers; ++w) {
      renderers.push_back(sim::make_renderer(sim::parse_renderer_kind(name), caster, one_thread));
    }
    m.renderer = renderers.front()->name();
    std::vector<int> frames(workers, 0);
    std::vector<double> elapsed(workers, 0.0);
    std::vector<std::thread> threads;
    for (int w = 0; w < workers; ++w) {
      threads.emplace_back([&, w] {
        frames[w] = render_for(*renderers[w], caster->scene(), width, height, seconds, &elapsed[w]);
      });
    }
    for (std::thread& t : threads) t.join();
    for (int w = 0; w < workers; ++w) {
      m.frames += frames[w];
      m.fps += frames[w] / elapsed[w];
    }
  }
  m.cpu_ms_per_frame = 1e3 * (process_cpu_seconds() - cpu_start) / m.frames;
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
  const std::string mode = args.value("--mode").value_or("frames");
  if (mode != "frames" && mode != "parallel") {
    throw Error(cat("stegnav bench render: --mode = ", mode, ": must be frames or parallel"));
  }
  const int workers = mode == "parallel" ? std::max(1u, std::thread::hardware_concurrency()) : 0;
  args.finish();

  const auto scene = sim::load_scene(scene_path);
  auto caster = std::make_shared<const sim::RayCaster>(scene);
  std::vector<Measurement> results;
  for (const std::string& name : names) {
    for (auto [w, h] : {std::pair{256, 256}, std::pair{640, 480}}) {
      results.push_back(measure(name, caster, config, workers, w, h, seconds));
    }
  }

  const size_t triangles = scene->mesh.triangle_count();
  if (json) {
    nlohmann::json out = nlohmann::json::array();
    for (const Measurement& m : results) {
      out.push_back({{"renderer", m.renderer}, {"width", m.width}, {"height", m.height}, {"fps", m.fps},
                     {"mrays_per_s", m.mrays_per_s}, {"triangles", triangles}, {"frames", m.frames},
                     {"cpu_ms_per_frame", m.cpu_ms_per_frame}, {"mode", mode}});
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
  return run_subcommand("stegnav bench", arguments, kBenchHelp, {{"render", bench_render}});
}

}  // namespace stegnav::cli

#include "stegnav/sim/renderer.hpp"

#include "embree_renderer.hpp"
#include "osmesa_renderer.hpp"

namespace stegnav::sim {

RendererKind parse_renderer_kind(const std::string& name) {
  if (name == "embree") return RendererKind::embree;
  if (name == "embree-raw-depth") return RendererKind::embree_raw_depth;
  if (name == "osmesa") return RendererKind::osmesa;
  throw Error(cat("unknown renderer '", name, "' (expected embree, embree-raw-depth or osmesa)"));
}

std::string to_string(RendererKind kind) {
  switch (kind) {
    case RendererKind::embree: return "embree";
    case RendererKind::embree_raw_depth: return "embree-raw-depth";
    case RendererKind::osmesa: return "osmesa";
  }
  return "unknown";
}

std::unique_ptr<Renderer> make_renderer(RendererKind kind, RayCasterPtr caster, const RenderConfig& config) {
  switch (kind) {
    case RendererKind::embree: return make_embree_renderer(std::move(caster), config, EmbreeOutputs::full);
    case RendererKind::embree_raw_depth:
      return make_embree_renderer(std::move(caster), config, EmbreeOutputs::depth_only);
    case RendererKind::osmesa: return make_osmesa_renderer(std::move(caster), config);
  }
  throw Error("unknown renderer kind");
}

}  // namespace stegnav::sim

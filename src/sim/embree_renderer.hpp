#pragma once
// Private to src/sim: the Embree ray-casting renderers.
#include <memory>

#include "stegnav/sim/renderer.hpp"

namespace stegnav::sim {

enum class EmbreeOutputs {
  full,        // RGB (texture x Lambert headlight), depth and instance
  depth_only,  // depth alone, no shading: the ray-casting ceiling
};

std::unique_ptr<Renderer> make_embree_renderer(RayCasterPtr caster, const RenderConfig& config,
                                               EmbreeOutputs outputs);

}  // namespace stegnav::sim

#pragma once
// The OSMesa (llvmpipe) rasterising backend of Renderer: the same rgb, depth
// and instance buffers as the Embree ray caster, for cross-checks
// (`--renderer osmesa`). Private to src/sim: make_renderer() calls it.
//
// Each renderer owns one OSMesa context holding the uploaded scene. render()
// makes that context current on the calling thread and releases it before
// returning, so one renderer may move between threads, and several renderers
// may render at once from different threads (never one renderer from two
// threads at once). llvmpipe's own thread count comes from LP_NUM_THREADS
// (default: all cores); RenderConfig::threads is not used.
#include <memory>

#include "stegnav/sim/renderer.hpp"

namespace stegnav::sim {

// Uploads caster->scene() once. Throws stegnav::Error for a bad config or
// when no OpenGL 3.3 context can be created.
std::unique_ptr<Renderer> make_osmesa_renderer(RayCasterPtr caster, const RenderConfig& config);

}  // namespace stegnav::sim

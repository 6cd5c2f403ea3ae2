#pragma once
// The OSMesa (llvmpipe) rasterising backend of Renderer: the same rgb, depth
// and instance buffers as the Embree ray caster, for cross-checks
// (`--renderer osmesa`). Private to src/sim: make_renderer() calls it.
//
// It matches the ray caster's sampling (pixel centres, no back-face culling,
// nearest texels with repeat wrap) and its outputs, with one difference: the
// near clipping plane is at max(min_depth_m, 0.01 m), so with min_depth_m
// below 1 cm, surfaces closer than 1 cm are not seen.
//
// Each renderer owns one OSMesa context holding the uploaded scene. render()
// makes that context current on the calling thread and releases it before
// returning, so a renderer may move between threads and several renderers
// may render at once from different threads (one renderer from one thread at
// a time). llvmpipe's own thread count comes from the LP_NUM_THREADS
// environment variable (default: all cores); RenderConfig::threads is not used.
#include <memory>

#include "stegnav/sim/renderer.hpp"

namespace stegnav::sim {

// Uploads caster->scene() once. Throws stegnav::Error for a bad config or
// when no OpenGL 3.3 context can be created.
std::unique_ptr<Renderer> make_osmesa_renderer(RayCasterPtr caster, const RenderConfig& config);

}  // namespace stegnav::sim

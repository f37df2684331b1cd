// OSMesa (Mesa llvmpipe, OpenGL 4.5 core) rasterising backend, producing the same images as
// the Embree backend (render/renderer.h's light model, camera.h's pixel rays).
//
// - The scene is uploaded once: one vertex buffer (3 vertices per triangle, carrying the
//   triangle index as a flat attribute), a buffer texture with each triangle's geometric
//   normal and albedo, and the material textures with mipmaps. Triangles are grouped by
//   texture and sorted into spatial clusters; each view draws only the clusters whose box
//   meets its frustum (conservative, so images are unchanged). No back-face culling: the
//   Embree backend sees back faces too.
// - A framebuffer per context with RGBA8 + R32I (triangle index + 1) + 32-bit float depth,
//   reversed-z with an infinite far plane, so depth = near / window-z is exact to float
//   precision at every distance. The projection flips y so that GL's first row is the
//   image's top row: read-back needs no flip.
// - Threads: OSMesa binds a context to one thread at a time. The renderer keeps a pool of
//   contexts sharing the uploaded scene; every render()/renderViews() call takes a free
//   context (making one if all are busy), so calls from any number of threads are safe and
//   run concurrently. renderViews() spreads the views over `threads` contexts (one thread
//   each); a single view is rendered in the calling thread. Neither leaves a GL context
//   current in the calling thread.
// - Process-wide, before the first context: mallopt thresholds raised (llvmpipe's per-draw
//   buffers otherwise cost an mmap each) and LP_NUM_THREADS set to raster_threads, 0 by
//   default (unless the user set it): each context then rasterises in the thread that uses
//   it, so llvmpipe runs on exactly the `threads` threads emnav asked for (its geometry stage
//   is single-threaded per context anyway; more contexts, not more raster threads, scale).
// Failures to create a context or render a size throw emnav::Error with one line that
// suggests --renderer embree.
#pragma once

#include "render/renderer.h"

namespace emnav::render {

struct OsmesaConfig {
  int threads = 0;         // contexts/threads renderViews() uses; 0 = all cores
  int raster_threads = 0;  // llvmpipe's LP_NUM_THREADS (process-wide, first context only); 0 = in the caller
  int cluster_size = 64;   // triangles per culling cluster (and per sub-draw)
};

std::unique_ptr<Renderer> makeOsmesaRenderer(assets::ScenePtr scene, const OsmesaConfig& cfg);
std::unique_ptr<Renderer> makeOsmesaRenderer(assets::ScenePtr scene, int threads = 0);

}  // namespace emnav::render

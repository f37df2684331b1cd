// The one rendering interface. Backends: Embree ray casting (embree_renderer.h) and OSMesa
// rasterisation (osmesa_renderer.h); callers only see this header and makeRenderer(), plus
// ray_tracer.h for what only a ray tracer can do (arbitrary rays, equirect panoramas).
//
// Light model, identical in every backend so that their images agree:
//   albedo = material.diffuse * texture(uv)  (bilinear, texture optional)
//   rgb    = 255 * clamp(albedo * (kAmbient + (1 - kAmbient) * |dot(n_face, ray_dir)|))
// i.e. ambient plus a headlight at the camera, with the geometric face normal; or, for a scene
// with baked light (Scene::light, render/light_bake.h),
//   rgb    = 255 * clamp(albedo * light), light interpolated across the triangle from its vertices.
// Pixels that hit nothing: rgb 0, depth 0 (MatterSim's "no depth"), object 0, category 0,
// region -1.
#pragma once

#include "assets/scene.h"
#include "render/camera.h"
#include "render/image.h"

#include <memory>
#include <string>
#include <vector>

namespace emnav::render {

constexpr float kAmbient = 0.3f;

enum Output : unsigned { kRGB = 1u, kDepth = 2u, kSemantic = 4u, kAll = 7u };

struct RenderOptions {
  unsigned outputs = kAll;
  bool textures = true;
};

struct Frame {
  ImageRGB rgb;     // 3 channels, when kRGB
  ImageF depth;     // z-depth along the optical axis in metres, when kDepth
  ImageI triangle;  // triangle index + 1 (0 = no hit), when kSemantic
  ImageI object;    // object id, when kSemantic
  ImageI category;  // category id, when kSemantic
  ImageI region;    // region index or -1, when kSemantic
};

class RayTracer;  // ray_tracer.h

class Renderer {
 public:
  virtual ~Renderer() = default;
  virtual std::string name() const = 0;
  virtual const assets::Scene& scene() const = 0;
  // Renders one view. Safe to call from several threads at once unless the backend says
  // otherwise in its header.
  virtual void render(const CameraPose& pose, const Intrinsics& k, const RenderOptions& opt, Frame& out) const = 0;
  // Renders many views (a panorama); backends may parallelise across views.
  virtual void renderViews(const std::vector<CameraPose>& poses, const Intrinsics& k, const RenderOptions& opt,
                           std::vector<Frame>& out) const;
  // The backend's ray-tracing extras (ray_tracer.h), or nullptr when it cannot trace
  // arbitrary rays (a rasteriser).
  virtual const RayTracer* rayTracer() const { return nullptr; }
};

struct RendererConfig {
  std::string backend = "embree";  // "embree" | "osmesa"
  int threads = 0;                 // 0 = all cores
};

// Throws emnav::Error naming the backend when it cannot be created.
std::unique_ptr<Renderer> makeRenderer(assets::ScenePtr scene, const RendererConfig& cfg = {});

// Fills object/category/region from the triangle image (shared by all backends).
void resolveSemantics(const assets::Scene& scene, Frame& f);

}  // namespace emnav::render

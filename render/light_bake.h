// Light baked into a scene's vertices (Scene::light): daylight through windows and ceiling
// lamps, each with soft shadows, and ambient light darkened by ambient occlusion. Baked once,
// when a house is made, so that both renderers show it at no cost per view (the Embree
// renderer interpolates it per pixel, OSMesa per fragment).
#pragma once

#include "assets/scene.h"

#include <cstdint>
#include <vector>

namespace emnav::render {

using assets::Vec3;

// A lamp: a small sphere that shines equally every way; `power` is the irradiance it gives a
// surface facing it 1 m away.
struct LampLight {
  Vec3 position = Vec3::Zero();
  Vec3 color = Vec3::Ones();
  float power = 1.0f;
  float radius = 0.1f;  // soft shadows: samples spread over the sphere
  float reach = 7.0f;   // surfaces farther away do not see it (walls would hide it anyway)
};

// A window: the rectangle origin + s u + t v (s, t in [0, 1]) lets in daylight of `radiance`
// towards `normal` (into the room), with the cosine falloff of an area light.
struct WindowLight {
  Vec3 origin = Vec3::Zero(), u = Vec3::UnitX(), v = Vec3::UnitZ(), normal = Vec3::UnitY();
  Vec3 radiance = Vec3::Ones();
  float reach = 9.0f;
};

struct LightRig {
  std::vector<LampLight> lamps;
  std::vector<WindowLight> windows;
  Vec3 ambient = Vec3::Constant(0.3f);  // light from everywhere (bounces), times the occlusion
  // Materials that glow: lamp shades and window panes show this light, whatever falls on them.
  std::vector<std::pair<int, Vec3>> emissive;
  std::vector<std::pair<int, Vec3>> emissive_objects;  // ... and objects (ids), whatever their materials
};

// Every vertex is lit with the same sample pattern (no randomness), so that neighbours agree.
struct BakeOptions {
  int ao_rays = 16;
  float ao_radius = 1.0f;  // occluders farther than this do not darken
  int lamp_samples = 4;    // points over each lamp's sphere
  int window_samples = 9;  // a grid over each window
  float exposure = 2.0f;   // light = 1 - exp(-exposure * irradiance), per channel
  int threads = 1;
};

// Fills scene.light: one value per vertex, from the vertex's position and normal (vertices at
// the same place with the same normal share the work). Deterministic: the same for the same
// scene and options, whatever the thread count.
void bakeLight(assets::Scene& scene, const LightRig& rig, const BakeOptions& options = {});

}  // namespace emnav::render

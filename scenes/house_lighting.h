// Light as homes have it (`gen-houses --light homes`): windows in the outside walls that let
// daylight in, a lamp on every room's ceiling, baked into the house's vertices with ambient
// occlusion and soft shadows (render/light_bake.h). "flat" keeps the renderers' headlight.
//
// Where windows go follows how houses are built: in outside walls only (a wall no other room
// of those heights touches), one per stretch of 1.2 m or more, two on a stretch over 4.5 m,
// clear of doors by 0.2 m; sills at 0.9 m (kitchens 1.05 m over the worktop, bathrooms and
// toilets 1.5 m for privacy), heads at 2.2 m. None in closets and stairwells. Panes and frames
// lie in the wall's plane, so the walkable space and the graph stay as they were.
#pragma once

#include "assets/scene_builder.h"
#include "render/light_bake.h"
#include "scenes/floor_plan.h"
#include "scenes/furniture.h"

#include <string>
#include <vector>

namespace emnav::scenes {

const std::vector<std::string>& lightNames();  // "flat", "homes"

std::vector<Window> planWindows(const FloorPlan& plan);

// Windows and furniture agreed, as people furnish: a painting or mirror hung where a window is
// goes; a window that a piece taller than its sill stands against (a wardrobe, a bookshelf) is
// not made. Everything else stays as it was drawn.
void clearWindows(const FloorPlan& plan, std::vector<Window>& windows, std::vector<std::vector<Item>>& room_items);

// Builds the house's windows (pane and flush frame, category "window") and ceiling lamps
// (category "lamp") into `b`, and returns the light they give: daylight strength, lamps on or
// off and their warmth drawn from `rng` (one draw per house, so that houses are lit unlike each
// other). `add_object(name, category, room)` makes an object and returns its id.
struct LightMaterials {
  int glass = 0, frame = 0, lamp_on = 0, lamp_off = 0;
};
template <class AddObject>
render::LightRig buildLights(assets::SceneBuilder& b, const FloorPlan& plan, const std::vector<Window>& windows,
                             const LightMaterials& m, Rng& rng, AddObject&& add_object);

// Subdivides the house's large triangles and bakes `rig` into them (Scene::light).
void bakeHouseLight(assets::Scene& scene, const render::LightRig& rig);

// -- implementation details the template needs --
struct LightDraw {
  float daylight = 1.0f;  // window radiance
  float ambient = 0.3f;
  assets::Vec3 sky{0.9f, 0.95f, 1.0f}, lamp{1.0f, 0.9f, 0.75f};
  std::vector<bool> lamp_on;  // per room
};
LightDraw drawLight(const FloorPlan& plan, Rng& rng);
// Adds window i's geometry; returns its light.
render::WindowLight windowGeometry(assets::SceneBuilder& b, const FloorPlan& plan, const Window& w, int glass_m,
                                   int frame_m, int obj, float daylight, const assets::Vec3& sky);
bool hasCeilingLamp(const Room& r);
// Adds room r's ceiling lamp (a flat shade under the ceiling); returns its light.
render::LampLight lampGeometry(assets::SceneBuilder& b, const FloorPlan& plan, const Room& r, int lamp_m, int obj,
                               const assets::Vec3& color);

template <class AddObject>
render::LightRig buildLights(assets::SceneBuilder& b, const FloorPlan& plan, const std::vector<Window>& windows,
                             const LightMaterials& m, Rng& rng, AddObject&& add_object) {
  const LightDraw d = drawLight(plan, rng);
  render::LightRig rig;
  rig.ambient = assets::Vec3::Constant(d.ambient);
  for (std::size_t i = 0; i < windows.size(); ++i) {
    const int obj = add_object("window_" + std::to_string(i), "window", windows[i].room);
    rig.windows.push_back(windowGeometry(b, plan, windows[i], m.glass, m.frame, obj, d.daylight, d.sky));
  }
  for (const Room& r : plan.rooms) {
    if (!hasCeilingLamp(r)) continue;
    const int obj = add_object("ceiling_lamp_" + r.name, "lamp", r.index);
    const bool on = d.lamp_on[std::size_t(r.index)];
    const render::LampLight L = lampGeometry(b, plan, r, on ? m.lamp_on : m.lamp_off, obj, d.lamp);
    if (on) rig.lamps.push_back(L);
  }
  rig.emissive = {{m.glass, d.sky * std::min(1.0f, 0.55f + 0.35f * d.daylight)},
                  {m.lamp_on, assets::Vec3(1.0f, 0.97f, 0.9f)},
                  {m.lamp_off, assets::Vec3::Constant(0.6f)}};
  return rig;
}

}  // namespace emnav::scenes

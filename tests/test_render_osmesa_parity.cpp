// The OSMesa backend renders the same images as the Embree backend: for every one of the 36
// views of several panoramas, depth agrees (1 cm or 0.5 %) on >= 99 % of pixels, object /
// category / region ids on >= 98 %, RGB (textures off) within a mean 3/255, and the pixels
// that differ lie on edges of the Embree image (checked by looking, within 2 px, for a
// neighbour on another triangle or across a depth jump) or, in meshes with overlapping
// faces, show the other of two coincident triangles.
#include "assets/mesh_subdivide.h"
#include "assets/scene_builder.h"
#include "render/light_bake.h"
#include "render/osmesa_renderer.h"
#include "render/panorama.h"
#include "render/renderer.h"

#if __has_include("scenes/house_generator.h")
#include "scenes/house_generator.h"
#define EMNAV_HAVE_HOUSES 1
#endif

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

using namespace emnav;
using assets::Vec2;
using assets::Vec3;

namespace {

// An 8 x 6 x 3 m room split into two regions, with furniture boxes, a column, a cone lamp,
// a thin shelf and a floating slab, each its own object with a distinct colour.
assets::ScenePtr furnishedRoom() {
  assets::SceneBuilder b;
  assets::Region left, right;
  left.label = "living room", left.name = "living_0", left.polygon = {{0, 0}, {4, 0}, {4, 6}, {0, 6}};
  right.label = "bedroom", right.name = "bedroom_0", right.polygon = {{4, 0}, {8, 0}, {8, 6}, {4, 6}};
  b.addRegion(left);
  b.addRegion(right);
  auto mat = [&](const char* n, float r, float g, float bl) { return b.addMaterial(n, Vec3(r, g, bl)); };
  const int wall = mat("wall", 0.85f, 0.82f, 0.75f), floor = mat("floor", 0.55f, 0.35f, 0.2f),
            ceil = mat("ceiling", 0.95f, 0.95f, 0.95f);
  // Shell: floor, ceiling, four walls, as separate objects (faces towards the inside).
  const Vec3 p[8] = {{0, 0, 0}, {8, 0, 0}, {8, 6, 0}, {0, 6, 0}, {0, 0, 3}, {8, 0, 3}, {8, 6, 3}, {0, 6, 3}};
  b.quad(p[0], p[1], p[2], p[3], floor, b.addObject("floor", "floor"));
  b.quad(p[4], p[7], p[6], p[5], ceil, b.addObject("ceiling", "ceiling"));
  b.quad(p[0], p[4], p[5], p[1], wall, b.addObject("wall_s", "wall"));
  b.quad(p[2], p[6], p[7], p[3], wall, b.addObject("wall_n", "wall"));
  b.quad(p[1], p[5], p[6], p[2], wall, b.addObject("wall_e", "wall"));
  b.quad(p[3], p[7], p[4], p[0], wall, b.addObject("wall_w", "wall"));
  b.box(Vec3(1, 1, 0), Vec3(2.5f, 2, 0.75f), mat("red", 0.8f, 0.1f, 0.1f), b.addObject("table", "table"));
  b.box(Vec3(5, 3.5f, 0), Vec3(7.5f, 5.8f, 0.5f), mat("blue", 0.1f, 0.2f, 0.85f), b.addObject("bed", "bed"));
  b.box(Vec3(0.2f, 4.5f, 0), Vec3(1.0f, 5.8f, 2.0f), mat("green", 0.1f, 0.7f, 0.2f), b.addObject("cabinet", "cabinet"));
  b.box(Vec3(3, 5.5f, 1.5f), Vec3(4.5f, 5.9f, 1.55f), mat("cyan", 0.1f, 0.8f, 0.8f), b.addObject("shelf", "shelf"));
  b.box(Vec3(5.5f, 0.5f, 2.2f), Vec3(6.5f, 1.2f, 2.4f), mat("grey", 0.4f, 0.4f, 0.4f), b.addObject("vent", "vent"));
  b.cylinder(Vec3(4, 1.5f, 0), 0.3f, 3.0f, mat("yellow", 0.9f, 0.85f, 0.1f), b.addObject("column", "column"), 24);
  b.cylinder(Vec3(6.8f, 1, 0), 0.25f, 1.6f, mat("magenta", 0.8f, 0.1f, 0.7f), b.addObject("lamp", "lamp"), 16, 0.05f);
  return std::make_shared<const assets::Scene>(b.build());
}

struct Stats {
  std::size_t pixels = 0, depth_ok = 0, object_ok = 0, category_ok = 0, region_ok = 0;
  std::size_t differing = 0, differing_on_edge = 0, coincident = 0, no_hit = 0;
  double rgb_abs = 0.0;  // sum over channels
  double depthFraction() const { return double(depth_ok) / double(pixels); }
  double objectFraction() const { return double(object_ok) / double(pixels); }
  double rgbMad() const { return rgb_abs / double(3 * pixels); }
};

bool depthAgrees(float a, float b) {
  if (a == 0.0f || b == 0.0f) return a == b;
  return std::abs(a - b) <= std::max(0.01f, 0.005f * b);
}

// True when the Embree image has, within `r` px of (x, y), a pixel on another triangle (or
// no hit) or a depth jump of more than 5 %: an edge of the mesh as seen from the camera.
bool nearEdge(const render::Frame& e, int x, int y, int r = 2) {
  const int t = e.triangle.at(x, y);
  const float d = e.depth.at(x, y);
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const int nx = x + dx, ny = y + dy;
      if (nx < 0 || ny < 0 || nx >= e.object.width || ny >= e.object.height) continue;
      if (e.triangle.at(nx, ny) != t) return true;
      const float nd = e.depth.at(nx, ny);
      if (std::abs(nd - d) > 0.05f * std::max(d, nd)) return true;
    }
  return false;
}

Stats compare(const render::Frame& e, const render::Frame& g) {
  Stats s;
  const int w = e.depth.width, h = e.depth.height;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      ++s.pixels;
      s.no_hit += e.depth.at(x, y) == 0.0f || g.depth.at(x, y) == 0.0f;
      const bool dok = depthAgrees(g.depth.at(x, y), e.depth.at(x, y));
      const bool ook = g.object.at(x, y) == e.object.at(x, y);
      s.depth_ok += dok;
      s.object_ok += ook;
      s.category_ok += g.category.at(x, y) == e.category.at(x, y);
      s.region_ok += g.region.at(x, y) == e.region.at(x, y);
      int rgb_max = 0;
      for (int c = 0; c < 3; ++c) {
        const int diff = std::abs(int(g.rgb.at(x, y, c)) - int(e.rgb.at(x, y, c)));
        s.rgb_abs += diff;
        rgb_max = std::max(rgb_max, diff);
      }
      // A differing pixel is explained when it lies on an edge, or when the two backends
      // show two different coincident triangles (the mesh has overlapping faces: z-fighting).
      if (!dok || !ook || rgb_max > 8) {
        ++s.differing;
        const bool coincident = g.triangle.at(x, y) != e.triangle.at(x, y) &&
                                std::abs(g.depth.at(x, y) - e.depth.at(x, y)) <= 1e-4f * e.depth.at(x, y);
        const bool edge = nearEdge(e, x, y);
        s.differing_on_edge += edge;
        s.coincident += !edge && coincident;
        if (!edge && !coincident && s.differing - s.differing_on_edge - s.coincident <= 3)  // show a few
          std::printf("  off-edge pixel %d,%d: depth %.4f/%.4f object %d/%d triangle %d/%d rgb %d/%d\n", x, y,
                      e.depth.at(x, y), g.depth.at(x, y), e.object.at(x, y), g.object.at(x, y), e.triangle.at(x, y),
                      g.triangle.at(x, y), e.rgb.at(x, y, 0), g.rgb.at(x, y, 0));
      }
    }
  return s;
}

// Renders the panorama at `cam` with both backends and checks every view.
Stats checkPanorama(const render::Renderer& embree, const render::Renderer& gl, const Vec3& cam,
                    const render::Intrinsics& k, const std::string& label) {
  render::RenderOptions opt;
  opt.textures = false;
  const auto pe = render::renderPanorama(embree, cam, k, opt);
  const auto pg = render::renderPanorama(gl, cam, k, opt);
  Stats total;
  for (int v = 0; v < render::kViews; ++v) {
    const Stats s = compare(pe.views[std::size_t(v)], pg.views[std::size_t(v)]);
    SCOPED_TRACE(label + " view " + std::to_string(v));
    EXPECT_GE(s.depthFraction(), 0.99);
    EXPECT_GE(s.objectFraction(), 0.98);
    EXPECT_GE(double(s.category_ok) / double(s.pixels), 0.98);
    EXPECT_GE(double(s.region_ok) / double(s.pixels), 0.98);
    EXPECT_LT(s.rgbMad(), 3.0);
    total.pixels += s.pixels, total.depth_ok += s.depth_ok, total.object_ok += s.object_ok;
    total.category_ok += s.category_ok, total.region_ok += s.region_ok, total.rgb_abs += s.rgb_abs;
    total.differing += s.differing, total.differing_on_edge += s.differing_on_edge, total.no_hit += s.no_hit;
    total.coincident += s.coincident;
  }
  // Across the panorama, nearly every differing pixel is within 2 px of an edge or on
  // coincident faces (generated houses have a few: 22 of 386 in house 3, room 1).
  if (total.differing > 0) {
    EXPECT_GE(double(total.differing_on_edge + total.coincident) / double(total.differing), 0.99) << label;
  }
  std::printf(
      "%s: depth %.4f objects %.4f rgb MAD %.3f/255; %zu differing pixels: %zu on edges, %zu on coincident faces\n",
      label.c_str(), total.depthFraction(), total.objectFraction(), total.rgbMad(), total.differing,
      total.differing_on_edge, total.coincident);
  return total;
}

}  // namespace

TEST(OsmesaParity, FurnishedRoomAllViews) {
  auto scene = furnishedRoom();
  auto embree = render::makeRenderer(scene, {"embree", 2});
  auto gl = render::makeOsmesaRenderer(scene, 1);
  const render::Intrinsics k{160, 120, float(M_PI) / 3.0f};
  for (const Vec3& cam : {Vec3(3, 3, 1.5f), Vec3(6.2f, 2.2f, 1.2f), Vec3(1.6f, 3.4f, 1.7f)}) {
    const Stats s =
        checkPanorama(*embree, *gl, cam, k, "room at " + std::to_string(cam.x()) + "," + std::to_string(cam.y()));
    // The room is closed: every pixel hits something (up to Embree's rare seam leaks: it is
    // built without RTC_SCENE_FLAG_ROBUST, about 1 ray in 2.4 M slips through).
    EXPECT_LE(s.no_hit, s.pixels / 10000);
  }
}

TEST(OsmesaParity, OutsideTheRoomBackFacesAndEmptySky) {
  // From outside, the shell's walls are back faces (they face inwards): both backends must
  // draw them, and the sky above and below is "no hit" (depth 0, object 0, region -1).
  auto scene = furnishedRoom();
  auto embree = render::makeRenderer(scene, {"embree", 2});
  auto gl = render::makeOsmesaRenderer(scene, 1);
  const render::Intrinsics k{128, 96, float(M_PI) / 3.0f};
  checkPanorama(*embree, *gl, Vec3(-4, 3, 1.5f), k, "outside");
  render::Frame f;
  gl->render({Vec3(-4, 3, 1.5f), float(M_PI) / 2, 0.0f}, k, {}, f);  // facing the west wall
  EXPECT_NEAR(f.depth.at(64, 48), 4.0f, 0.02f);
  EXPECT_EQ(scene->objects[std::size_t(f.object.at(64, 48) - 1)].name, "wall_w");
  gl->render({Vec3(-4, 3, 1.5f), -float(M_PI) / 2, 0.0f}, k, {}, f);  // facing away: nothing
  for (std::size_t i = 0; i < f.depth.data.size(); ++i) {
    ASSERT_EQ(f.depth.data[i], 0.0f);
    ASSERT_EQ(f.object.data[i], 0);
    ASSERT_EQ(f.triangle.data[i], 0);
    ASSERT_EQ(f.region.data[i], -1);
    ASSERT_EQ(f.rgb.data[3 * i], 0);
  }
}

TEST(OsmesaParity, DepthIsAnalyticZDepthAtCorners) {
  // Box [0,6]x[0,4]x[0,3] seen from inside: z-depth through pixel centres, against the
  // closed-form ray-box distance (the forward component of pixelRay is 1).
  assets::SceneBuilder b;
  b.box(Vec3(0, 0, 0), Vec3(6, 4, 3), b.addMaterial("w", Vec3(0.8f, 0.8f, 0.8f)), b.addObject("room", "wall"), true);
  auto gl = render::makeOsmesaRenderer(std::make_shared<const assets::Scene>(b.build()), 1);
  const render::Intrinsics k{96, 64, float(M_PI) / 3.0f};
  const Vec3 cam(2.0f, 1.5f, 1.2f);
  const auto pano = render::renderPanorama(*gl, cam, k);
  for (int v = 0; v < render::kViews; ++v) {
    const auto f = render::CameraFrame::of(render::viewHeading(v), render::viewElevation(v));
    for (int x : {0, k.width / 2, k.width - 1})
      for (int y : {0, k.height / 3, k.height - 1}) {
        const Vec3 d = render::pixelRay(f, k, x + 0.5f, y + 0.5f);
        float t = INFINITY;
        for (int a = 0; a < 3; ++a) {
          const float hi = a == 0 ? 6.f : (a == 1 ? 4.f : 3.f);
          if (d[a] > 1e-9f) t = std::min(t, (hi - cam[a]) / d[a]);
          if (d[a] < -1e-9f) t = std::min(t, -cam[a] / d[a]);
        }
        EXPECT_NEAR(pano.views[std::size_t(v)].depth.at(x, y), t, 1e-3f * t) << "view " << v << " " << x << "," << y;
      }
  }
}

TEST(OsmesaParity, TexturedWallMatchesWhenMagnified) {
  // A 4x4-texel texture stretched over a 2 m wall seen from 1.5 m: magnified, so GL samples
  // mip level 0 bilinearly, as Embree does; RGB agree on average within 3/255.
  assets::SceneBuilder b;
  assets::Texture t;
  t.source = "checker";
  t.width = t.height = 4;
  t.channels = 3;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      const bool on = (x + y) % 2 == 0;
      t.texels.insert(t.texels.end(),
                      {std::uint8_t(on ? 230 : 20), std::uint8_t(40 + 50 * x), std::uint8_t(200 - 40 * y)});
    }
  const int tex = b.addTexture(t);
  const int m = b.addMaterial("checker", Vec3(1, 1, 1), tex);
  // Wall in the plane y = 1.5 facing -y, uv 0..1 over 2 m.
  b.quad(Vec3(1, 1.5f, 0), Vec3(-1, 1.5f, 0), Vec3(-1, 1.5f, 2), Vec3(1, 1.5f, 2), m, b.addObject("wall", "wall"),
         2.0f);
  auto scene = std::make_shared<const assets::Scene>(b.build());
  auto embree = render::makeRenderer(scene, {"embree", 1});
  auto gl = render::makeOsmesaRenderer(scene, 1);
  const render::Intrinsics k{80, 60, float(M_PI) / 3.0f};
  const render::CameraPose pose{Vec3(0, 0, 1), 0.0f, 0.0f};
  render::Frame fe, fg;
  embree->render(pose, k, {}, fe);
  gl->render(pose, k, {}, fg);
  double mad = 0.0, spread = 0.0;
  for (std::size_t i = 0; i < fe.rgb.data.size(); ++i) {
    mad += std::abs(int(fe.rgb.data[i]) - int(fg.rgb.data[i]));
    spread += std::abs(int(fe.rgb.data[i]) - int(fe.rgb.data[0]));
  }
  mad /= double(fe.rgb.data.size());
  EXPECT_LT(mad, 3.0);
  EXPECT_GT(spread / double(fe.rgb.data.size()), 20.0);  // the texture is visible, not flat
}

TEST(OsmesaParity, BakedLightAllViews) {
  // Baked light (Scene::light) replaces the headlight in both backends, interpolated across
  // each triangle: a lamp and a window over the furnished room, its faces subdivided.
  assets::Scene lit = *furnishedRoom();
  assets::subdivideTriangles(lit, 0.5f, std::vector<bool>(lit.triangles.size(), true));
  render::LightRig rig;
  rig.lamps.push_back({Vec3(3, 3, 2.7f), Vec3(1, 0.9f, 0.8f), 2.5f});
  rig.windows.push_back({Vec3(2, 0.001f, 1), Vec3(2, 0, 0), Vec3(0, 0, 1.2f), Vec3(0, 1, 0), Vec3(1, 1, 1.1f)});
  render::bakeLight(lit, rig);
  auto scene = std::make_shared<const assets::Scene>(std::move(lit));
  auto embree = render::makeRenderer(scene, {"embree", 2});
  auto gl = render::makeOsmesaRenderer(scene, 1);
  const render::Intrinsics k{160, 120, float(M_PI) / 3.0f};
  for (const Vec3& cam : {Vec3(3, 3, 1.5f), Vec3(6.2f, 2.2f, 1.2f)})
    checkPanorama(*embree, *gl, cam, k, "lit room at " + std::to_string(cam.x()) + "," + std::to_string(cam.y()));
}

#ifdef EMNAV_HAVE_HOUSES
TEST(OsmesaParity, GeneratedHouseWithBakedLight) {
  // Windows, ceiling lamps and baked light (`gen-houses --light homes`) look alike in both.
  scenes::HouseParams params;
  params.seed = 3;
  params.plan.generator = "homes";
  params.light = "homes";
  const scenes::House house = scenes::generateHouse(params);
  ASSERT_FALSE(house.scene.light.empty());
  auto scene = std::make_shared<const assets::Scene>(house.scene);
  auto embree = render::makeRenderer(scene, {"embree", 2});
  auto gl = render::makeOsmesaRenderer(scene, 1);
  const render::Intrinsics k{128, 96, float(M_PI) / 3.0f};
  checkPanorama(*embree, *gl, house.views[0].position, k,
                "lit house 3 room 0 (" + std::to_string(scene->triangleCount()) + " triangles)");
}

TEST(OsmesaParity, GeneratedHouseAllViews) {
  // A generated house (walls, doors, furniture, procedural textures) from the camera spot of
  // its first rooms; textures off as the light model's parity is what is compared.
  scenes::HouseParams params;
  params.seed = 3;
  const scenes::House house = scenes::generateHouse(params);
  ASSERT_FALSE(house.views.empty());
  auto scene = std::make_shared<const assets::Scene>(house.scene);
  auto embree = render::makeRenderer(scene, {"embree", 2});
  auto gl = render::makeOsmesaRenderer(scene, 1);
  const render::Intrinsics k{128, 96, float(M_PI) / 3.0f};
  const std::size_t rooms = std::min<std::size_t>(house.views.size(), 2);
  for (std::size_t i = 0; i < rooms; ++i)
    checkPanorama(*embree, *gl, house.views[i].position, k,
                  "house " + std::to_string(params.seed) + " room " + std::to_string(i) + " (" +
                      std::to_string(scene->triangleCount()) + " triangles)");
}
#endif

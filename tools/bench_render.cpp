// `emnav bench render`: panoramas per second of the Embree renderer on a generated ~100k
// triangle scene (four furnished rooms), next to the raw Embree ceiling measured in the same
// run on the same rays (a bare rtcIntersect16 loop, no shading, no image writes).
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "assets/scene_builder.h"
#include "render/embree_renderer.h"
#include "render/light_bake.h"
#include "render/osmesa_renderer.h"
#include "render/panorama.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <sstream>
#include <thread>

namespace emnav::tools {
namespace {

using assets::Vec3;
using Clock = std::chrono::steady_clock;

struct BenchRenderConfig {
  std::string sizes = "128x96,640x480";
  std::string threads = "1,2";
  double seconds = 1.0;  // per measurement and round
  int rounds = 3;        // best of
  int positions = 4;     // camera positions (one per room), cycled
  int seed = 7;
  bool osmesa = true;  // also time the OSMesa backend (same scene, poses, threads)
  std::string out;
};

// Four 6 x 5 m rooms in a 2 x 2 grid, each with tables, chairs, shelves of books, lamps and
// vases: ~25k triangles per room. Camera spots (room centres, 1.5 m) stay clear.
assets::Scene benchScene(int seed, std::vector<Vec3>& cameras) {
  assets::SceneBuilder b;
  std::mt19937 rng{unsigned(seed)};
  std::uniform_real_distribution<float> U(0.0f, 1.0f);
  const int wall = b.addMaterial("wall", Vec3(0.85f, 0.82f, 0.75f));
  const int floor = b.addMaterial("floor", Vec3(0.55f, 0.4f, 0.3f));
  const int wood = b.addMaterial("wood", Vec3(0.6f, 0.45f, 0.25f));
  const int metal = b.addMaterial("metal", Vec3(0.7f, 0.7f, 0.75f));
  std::vector<int> paper;
  for (int i = 0; i < 6; ++i) paper.push_back(b.addMaterial("book" + std::to_string(i), Vec3(U(rng), U(rng), U(rng))));
  const float W = 6.0f, D = 5.0f, H = 2.7f;
  for (int ry = 0; ry < 2; ++ry)
    for (int rx = 0; rx < 2; ++rx) {
      const float x0 = rx * W, y0 = ry * D;
      assets::Region reg;
      reg.label = "living room";
      reg.name = "room_" + std::to_string(2 * ry + rx);
      reg.polygon = {{x0, y0}, {x0 + W, y0}, {x0 + W, y0 + D}, {x0, y0 + D}};
      reg.height = H;
      b.addRegion(reg);
      const Vec3 cam(x0 + W / 2, y0 + D / 2, 1.5f);
      cameras.push_back(cam);
      b.box(Vec3(x0, y0, 0), Vec3(x0 + W, y0 + D, H), wall, b.addObject(reg.name + "_walls", "wall"), true);
      b.quad(Vec3(x0, y0, 0.001f), Vec3(x0 + W, y0, 0.001f), Vec3(x0 + W, y0 + D, 0.001f), Vec3(x0, y0 + D, 0.001f),
             floor, b.addObject(reg.name + "_floor", "floor"));
      // A random spot inside the room, at least `clear` from the camera column.
      auto spot = [&](float margin, float clear) {
        for (;;) {
          const Vec3 p(x0 + margin + U(rng) * (W - 2 * margin), y0 + margin + U(rng) * (D - 2 * margin), 0);
          if ((p - Vec3(cam.x(), cam.y(), 0)).norm() > clear) return p;
        }
      };
      for (int i = 0; i < 12; ++i) {  // tables: top + 4 legs (~200 triangles)
        const Vec3 p = spot(0.6f, 1.2f);
        const int o = b.addObject(reg.name + "_table" + std::to_string(i), "table");
        b.box(p + Vec3(-0.5f, -0.35f, 0.72f), p + Vec3(0.5f, 0.35f, 0.76f), wood, o);
        for (int l = 0; l < 4; ++l)
          b.cylinder(p + Vec3(l & 1 ? 0.45f : -0.45f, l & 2 ? 0.3f : -0.3f, 0), 0.03f, 0.72f, wood, o, 12);
      }
      for (int i = 0; i < 40; ++i) {  // chairs: seat, back, 4 legs (~150 triangles)
        const Vec3 p = spot(0.4f, 1.0f);
        const int o = b.addObject(reg.name + "_chair" + std::to_string(i), "chair");
        b.box(p + Vec3(-0.2f, -0.2f, 0.42f), p + Vec3(0.2f, 0.2f, 0.46f), wood, o);
        b.box(p + Vec3(-0.2f, 0.17f, 0.46f), p + Vec3(0.2f, 0.2f, 0.9f), wood, o);
        for (int l = 0; l < 4; ++l)
          b.cylinder(p + Vec3(l & 1 ? 0.17f : -0.17f, l & 2 ? 0.17f : -0.17f, 0), 0.02f, 0.42f, metal, o, 8);
      }
      for (int s = 0; s < 4; ++s) {  // shelves along the walls with 150 books each
        const float sx = x0 + 0.5f + s * 1.3f, sy = y0 + 0.05f;
        const int o = b.addObject(reg.name + "_shelf" + std::to_string(s), "shelving");
        for (int level = 0; level < 5; ++level)
          b.box(Vec3(sx, sy, 0.4f * level), Vec3(sx + 1.2f, sy + 0.3f, 0.4f * level + 0.02f), wood, o);
        for (int k = 0; k < 150; ++k) {
          const int level = k / 30;
          const float bx = sx + 0.02f + (k % 30) * 0.039f, bh = 0.2f + 0.15f * U(rng);
          b.box(Vec3(bx, sy + 0.02f, 0.4f * level + 0.02f), Vec3(bx + 0.035f, sy + 0.25f, 0.4f * level + 0.02f + bh),
                paper[std::size_t(k) % paper.size()],
                b.addObject(reg.name + "_book" + std::to_string(s * 150 + k), "book"));
        }
      }
      for (int i = 0; i < 20; ++i) {  // floor lamps: pole + shade (~256 triangles)
        const Vec3 p = spot(0.3f, 1.0f);
        const int o = b.addObject(reg.name + "_lamp" + std::to_string(i), "lamp");
        b.cylinder(p, 0.02f, 1.5f, metal, o, 32);
        b.cylinder(p + Vec3(0, 0, 1.5f), 0.25f, 0.3f, paper[0], o, 32, 0.12f);
      }
      for (int i = 0; i < 40; ++i) {  // vases on the floor (~96 triangles)
        const Vec3 p = spot(0.3f, 0.9f);
        b.cylinder(p, 0.06f + 0.05f * U(rng), 0.2f + 0.4f * U(rng), paper[std::size_t(i) % paper.size()],
                   b.addObject(reg.name + "_vase" + std::to_string(i), "vase"), 24, 0.04f);
      }
    }
  return b.build();
}

// Runs fn repeatedly for `seconds`; returns calls per second (best of `rounds`).
template <typename Fn>
double rate(double seconds, int rounds, Fn&& fn) {
  double best = 0.0;
  for (int r = 0; r < rounds; ++r) {
    const auto t0 = Clock::now();
    long n = 0;
    double el = 0.0;
    do {
      fn();
      ++n;
      el = std::chrono::duration<double>(Clock::now() - t0).count();
    } while (el < seconds);
    best = std::max(best, double(n) / el);
  }
  return best;
}

// Baked light (render/light_bake.h) against the headlight, on the same triangles and poses,
// measured back to back: what realistic light costs per view (a light interpolation instead of
// a Lambert term), and what the bake itself costs once.
nlohmann::json lightComparison(const assets::ScenePtr& flat, const std::vector<Vec3>& cams,
                               const std::vector<std::pair<int, int>>& sizes, int t, const BenchRenderConfig& cfg) {
  assets::Scene lit_scene = *flat;
  render::LightRig rig;
  for (const Vec3& c : cams) rig.lamps.push_back({Vec3(c.x(), c.y(), 2.5f), Vec3(1, 0.9f, 0.8f), 2.5f});
  render::BakeOptions bo;
  bo.threads = t;
  const auto t0 = Clock::now();
  render::bakeLight(lit_scene, rig, bo);
  const double bake_s = std::chrono::duration<double>(Clock::now() - t0).count();
  auto lit = std::make_shared<const assets::Scene>(std::move(lit_scene));
  std::printf("\nbaked light against the headlight (%d threads; bake %.2f s for %zu vertices):\n", t, bake_s,
              lit->positions.size());
  std::printf("%-9s %12s %12s %7s %14s %14s %7s\n", "view", "flat pano/s", "lit pano/s", "lit/flat", "osmesa flat",
              "osmesa lit", "lit/flat");
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& [w, h] : sizes) {
    const render::Intrinsics k{w, h, float(M_PI) / 3.0f};
    std::vector<std::vector<render::CameraPose>> poses;
    for (const auto& c : cams) poses.push_back(render::panoramaPoses(c));
    double e[2] = {0, 0}, g[2] = {0, 0};
    for (int which = 0; which < 2; ++which) {
      const assets::ScenePtr& sc = which ? lit : flat;
      auto r = render::makeRenderer(sc, {"embree", t});
      std::vector<render::Frame> frames;
      r->renderViews(poses[0], k, {}, frames);
      std::size_t next = 0;
      e[which] = rate(cfg.seconds, cfg.rounds, [&] { r->renderViews(poses[next++ % poses.size()], k, {}, frames); });
      if (!cfg.osmesa) continue;
      auto gl = render::makeOsmesaRenderer(sc, t);
      gl->renderViews(poses[0], k, {}, frames);
      g[which] = rate(cfg.seconds, cfg.rounds, [&] { gl->renderViews(poses[next++ % poses.size()], k, {}, frames); });
    }
    std::printf("%4dx%-4d %12.2f %12.2f %7.2fx %14.2f %14.2f %7.2fx\n", w, h, e[0], e[1], e[1] / e[0], g[0], g[1],
                g[0] > 0 ? g[1] / g[0] : 0.0);
    rows.push_back({{"width", w},
                    {"height", h},
                    {"threads", t},
                    {"embree_flat", e[0]},
                    {"embree_lit", e[1]},
                    {"osmesa_flat", g[0]},
                    {"osmesa_lit", g[1]}});
  }
  return {{"bake_s", bake_s}, {"vertices", lit->positions.size()}, {"panoramas_per_s", rows}};
}

void runBenchRender(const BenchRenderConfig& cfg) {
  std::vector<std::pair<int, int>> sizes;
  {
    std::stringstream ss(cfg.sizes);
    std::string item;
    while (std::getline(ss, item, ',')) sizes.push_back(parseSize("--sizes", item));
    if (sizes.empty()) throw Error("--sizes", "empty list");
  }
  const std::vector<int> threads = parseIntList("--threads", cfg.threads);
  if (!(cfg.seconds > 0) || cfg.rounds < 1 || cfg.positions < 1)
    throw Error("bench render", "--seconds, --rounds and --positions must be positive");

  std::vector<Vec3> cams;
  const auto tb = Clock::now();
  auto scene = std::make_shared<const assets::Scene>(benchScene(cfg.seed, cams));
  const double gen_ms = std::chrono::duration<double, std::milli>(Clock::now() - tb).count();
  cams.resize(std::min<std::size_t>(cams.size(), std::size_t(cfg.positions)));
  std::printf("scene: %zu triangles, %zu objects, %zu rooms (generated in %.0f ms); %zu camera positions\n",
              scene->triangleCount(), scene->objects.size(), scene->regions.size(), gen_ms, cams.size());
  std::printf("each figure: best of %d rounds of %.1f s; full = RGB + depth + semantics, 36 views per panorama\n\n",
              cfg.rounds, cfg.seconds);
  std::printf("%-9s %3s %9s %10s %10s %12s %9s %8s %11s\n", "view", "thr", "build ms", "pano/s", "Mrays/s",
              "raw Mrays/s", "full/raw", "raw", "osmesa p/s");
  nlohmann::json results = nlohmann::json::array();
  for (const auto& [w, h] : sizes) {
    const render::Intrinsics k{w, h, float(M_PI) / 3.0f};
    const double rays_per_pano = double(render::kViews) * w * h;
    for (int t : threads) {
      const auto t0 = Clock::now();
      auto r = render::makeRenderer(scene, {"embree", t});
      const double build_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
      std::vector<std::vector<render::CameraPose>> poses;
      std::vector<render::CameraPose> all;
      for (const auto& c : cams) {
        poses.push_back(render::panoramaPoses(c));
        all.insert(all.end(), poses.back().begin(), poses.back().end());
      }
      std::vector<render::Frame> frames;
      r->renderViews(poses[0], k, {}, frames);  // warm-up, allocates the reused buffers
      std::size_t next = 0;
      const double pano_s =
          rate(cfg.seconds, cfg.rounds, [&] { r->renderViews(poses[next++ % poses.size()], k, {}, frames); });
      // Raw ceiling: the same rays; stored packets when they fit in 256 MB, else generated in the loop.
      const bool store = rays_per_pano * double(poses.size()) * 48.0 <= 256.0 * 1024 * 1024;
      render::RawTraceBench raw(*r, all, k, t, store);
      const double raw_passes = rate(cfg.seconds, cfg.rounds, [&] { raw.trace(); });
      const double full_rays = pano_s * rays_per_pano, raw_rays = raw_passes * double(raw.rays());
      const double ratio = full_rays / raw_rays;
      double gl_s = 0.0;  // OSMesa: `t` contexts in `t` threads, same poses and outputs
      if (cfg.osmesa) {
        auto g = render::makeOsmesaRenderer(scene, t);
        std::vector<render::Frame> gframes;
        g->renderViews(poses[0], k, {}, gframes);  // warm-up: shader compilation, framebuffers
        gl_s = rate(cfg.seconds, cfg.rounds, [&] { g->renderViews(poses[next++ % poses.size()], k, {}, gframes); });
      }
      std::printf("%4dx%-4d %3d %9.1f %10.2f %10.1f %12.1f %8.0f%% %8s %11.2f\n", w, h, t, build_ms, pano_s,
                  full_rays / 1e6, raw_rays / 1e6, 100.0 * ratio, store ? "stored" : "gen", gl_s);
      std::fflush(stdout);
      results.push_back({{"width", w},
                         {"height", h},
                         {"threads", t},
                         {"bvh_build_ms", build_ms},
                         {"panoramas_per_s", pano_s},
                         {"rays_per_s", full_rays},
                         {"raw_rays_per_s", raw_rays},
                         {"raw_rays", store ? "stored packets" : "generated in the loop"},
                         {"full_over_raw", ratio},
                         {"osmesa_panoramas_per_s", gl_s}});
      if (cfg.osmesa)
        std::printf("%21s faster: %s (%.1fx)\n", "", gl_s > pano_s ? "osmesa" : "embree",
                    gl_s > pano_s ? gl_s / pano_s : pano_s / std::max(gl_s, 1e-9));
    }
  }
  // Scaling: panoramas/s at the largest thread count over 1 thread, per size.
  std::printf("\n");
  nlohmann::json scaling = nlohmann::json::object();
  for (const auto& [w, h] : sizes) {
    double one = 0, most = 0;
    int tmax = 0;
    for (const auto& r : results)
      if (r["width"] == w && r["height"] == h) {
        if (r["threads"] == 1) one = r["panoramas_per_s"];
        if (int(r["threads"]) > tmax) tmax = r["threads"], most = r["panoramas_per_s"];
      }
    if (one > 0 && tmax > 1) {
      std::printf("scaling %dx%d: %.2fx from 1 to %d threads\n", w, h, most / one, tmax);
      scaling[std::to_string(w) + "x" + std::to_string(h)] = most / one;
    }
  }
  const nlohmann::json light =
      lightComparison(scene, cams, sizes, *std::max_element(threads.begin(), threads.end()), cfg);
  if (!cfg.out.empty()) {
    const std::filesystem::path dir(cfg.out);
    std::filesystem::create_directories(dir);
    nlohmann::json j{{"scene",
                      {{"triangles", scene->triangleCount()},
                       {"objects", scene->objects.size()},
                       {"rooms", scene->regions.size()},
                       {"positions", cams.size()}}},
                     {"hardware_threads", std::thread::hardware_concurrency()},
                     {"results", results},
                     {"scaling", scaling},
                     {"baked_light", light}};
    writeJsonAtomic(dir / "bench_render.json", j);
    writeConfig(dir, "bench render",
                {{"sizes", cfg.sizes},
                 {"threads", cfg.threads},
                 {"seconds", cfg.seconds},
                 {"rounds", cfg.rounds},
                 {"positions", cfg.positions},
                 {"seed", cfg.seed},
                 {"osmesa", cfg.osmesa},
                 {"out", cfg.out}});
    std::printf("wrote %s\n", (dir / "bench_render.json").c_str());
  }
}

}  // namespace

void addBenchRender(CLI::App& bench) {
  auto cfg = std::make_shared<BenchRenderConfig>();
  CLI::App* c = bench.add_subcommand(
      "render",
      "Panoramas/s and rays/s of the Embree renderer (and OSMesa's panoramas/s) on a generated ~100k-triangle scene, "
      "next to the raw Embree ceiling (bare rtcIntersect16 over the same rays)");
  c->add_option("--sizes", cfg->sizes, "per-view sizes WxH, comma separated")->capture_default_str();
  c->add_option("--threads", cfg->threads, "thread counts, comma separated")->capture_default_str();
  c->add_option("--seconds", cfg->seconds, "seconds per measurement round")->capture_default_str();
  c->add_option("--rounds", cfg->rounds, "rounds per measurement (the best is reported)")->capture_default_str();
  c->add_option("--positions", cfg->positions, "camera positions (1-4 room centres), cycled")->capture_default_str();
  c->add_option("--seed", cfg->seed, "scene generator seed")->capture_default_str();
  c->add_flag("--osmesa,!--no-osmesa", cfg->osmesa, "also time the OSMesa backend")->capture_default_str();
  c->add_option("--out", cfg->out, "folder for bench_render.json and config.json (none: print only)");
  c->callback([cfg] { runBenchRender(*cfg); });
}

}  // namespace emnav::tools

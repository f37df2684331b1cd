// `emnav bench houses`: (a) generation time per house by stage (layout + furniture + mesh +
// textures, sidecar JSON, plan image, GLB file); (b) do houses differ in appearance while
// sharing semantics? The centre view of every room of N houses is rendered (Embree, horizon,
// facing the room's longest free direction), reduced to a 4x4x4 RGB histogram, and a
// leave-one-out 1-nearest-neighbour classifier (L1 distance) predicts the house and the room
// type; chance levels are those of guessing the label of a random other view. The same is
// repeated with each camera turned to the heading that shows the most furniture, which is
// also what the contact sheet of the first house shows (one labelled view per room).
#include "assets/core/atomic_file.h"
#include "assets/exporter.h"
#include "render/canvas.h"
#include "render/image_io.h"
#include "render/renderer.h"
#include "scenes/house_generator.h"
#include "scenes/plan_image.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

namespace emnav::tools {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct BenchHousesOptions {
  int houses = 20;
  std::uint64_t seed = 1;
  std::string size = "128x96";
  std::string sheet_size = "320x240";
  std::string out = "bench_houses";
  int threads = 0;
};

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

std::vector<float> histogram(const render::ImageRGB& img) {
  std::vector<float> h(64, 0.0f);
  const std::size_t n = std::size_t(img.width) * img.height;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = img.data.data() + i * 3;
    h[std::size_t((p[0] >> 6) * 16 + (p[1] >> 6) * 4 + (p[2] >> 6))] += 1.0f / float(n);
  }
  return h;
}

// Of the 12 horizon headings, the one whose view shows the most furniture pixels (walls,
// floors, ceilings and doors not counted): what a person would look at in the room.
float furnitureHeading(const render::Renderer& r, const assets::Scene& scene, const assets::Vec3& pos) {
  const render::Intrinsics k{32, 24, float(M_PI) / 3.0f};
  render::RenderOptions ro;
  ro.outputs = render::kSemantic;
  std::vector<int> structural;
  for (const char* c : {"wall", "floor", "ceiling", "door"}) structural.push_back(scene.categoryId(c));
  int best = -1;
  float heading = 0;
  for (int i = 0; i < 12; ++i) {
    const float hd = float(i) * float(M_PI) / 6.0f;
    render::Frame f;
    r.render({pos, hd, 0.0f}, k, ro, f);
    int n = 0;
    for (int c : f.category.data) n += c > 0 && std::find(structural.begin(), structural.end(), c) == structural.end();
    if (n > best) best = n, heading = hd;
  }
  return heading;
}

struct Loo {
  double accuracy = 0, chance = 0;
};

// Leave-one-out 1-NN accuracy for `labels`, and the chance of a random other sample's label
// matching.
Loo leaveOneOut(const std::vector<std::vector<float>>& x, const std::vector<int>& labels) {
  const std::size_t n = x.size();
  std::map<int, int> count;
  for (int l : labels) ++count[l];
  Loo r;
  for (std::size_t i = 0; i < n; ++i) {
    double best = 1e30;
    std::size_t arg = i;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      double d = 0;
      for (std::size_t k = 0; k < x[i].size(); ++k) d += std::abs(x[i][k] - x[j][k]);
      if (d < best) best = d, arg = j;
    }
    r.accuracy += labels[arg] == labels[i];
    r.chance += double(count[labels[i]] - 1) / double(n - 1);
  }
  r.accuracy /= double(n), r.chance /= double(n);
  return r;
}

void run(const BenchHousesOptions& o) {
  const auto [w, h] = parseSize("--size", o.size);
  const auto [sw, sh] = parseSize("--sheet-size", o.sheet_size);
  const fs::path out(o.out);
  fs::create_directories(out);
  writeConfig(out, "bench houses",
              {{"houses", o.houses}, {"seed", o.seed}, {"size", o.size}, {"sheet_size", o.sheet_size}});
  const fs::path tmp = out / "tmp_house";
  double t_gen = 0, t_sidecar = 0, t_plan = 0, t_glb = 0;
  std::size_t tris = 0, rooms_total = 0;
  std::vector<std::vector<float>> feats, feats_furn;
  std::vector<int> house_label, room_label;
  std::map<std::string, int> type_id;
  const render::Intrinsics k{w, h, float(M_PI) / 3.0f};
  render::ImageRGB sheet;
  for (int i = 0; i < o.houses; ++i) {
    scenes::HouseParams p;
    p.seed = scenes::houseSeed(o.seed, i);
    auto t0 = Clock::now();
    scenes::House house = scenes::generateHouse(p);
    t_gen += msSince(t0);
    t0 = Clock::now();
    const std::string sidecar = scenes::houseSemantics(house).dump(2);
    t_sidecar += msSince(t0);
    t0 = Clock::now();
    const std::string png = render::encodePngRGB(scenes::drawPlan(house));
    t_plan += msSince(t0);
    t0 = Clock::now();
    fs::create_directories(tmp);
    assets::saveScene(house.scene, tmp / "house.glb", false);
    t_glb += msSince(t0);
    tris += house.scene.triangleCount();
    rooms_total += house.plan.rooms.size();

    auto scene = std::make_shared<const assets::Scene>(std::move(house.scene));
    auto renderer = render::makeRenderer(scene, {"embree", resolveThreads(o.threads)});
    render::RenderOptions ro;
    ro.outputs = render::kRGB;
    std::vector<float> best_heading;
    for (const auto& room : house.plan.rooms) {
      const auto& v = house.views[std::size_t(room.index)];
      render::Frame f;
      renderer->render({v.position, v.heading, 0.0f}, k, ro, f);
      feats.push_back(histogram(f.rgb));
      house_label.push_back(i);
      room_label.push_back(type_id.emplace(room.label, int(type_id.size())).first->second);
      const float hd = furnitureHeading(*renderer, *scene, v.position);
      best_heading.push_back(hd);
      renderer->render({v.position, hd, 0.0f}, k, ro, f);
      feats_furn.push_back(histogram(f.rgb));
    }
    if (i == 0) {  // contact sheet: one labelled view per room
      const int cols = 4, n = int(house.plan.rooms.size()), rows = (n + cols - 1) / cols;
      const int label_h = 22;
      render::Canvas cv(cols * sw, rows * (sh + label_h), render::colors::kWhite);
      const render::Intrinsics ks{sw, sh, float(M_PI) / 3.0f};
      for (int r = 0; r < n; ++r) {
        const auto& v = house.views[std::size_t(r)];
        render::Frame f;
        renderer->render({v.position, best_heading[std::size_t(r)], 0.0f}, ks, ro, f);
        const int x = (r % cols) * sw, y = (r / cols) * (sh + label_h);
        cv.blit(f.rgb, x, y + label_h);
        cv.text({float(x + 4), float(y + 4)}, house.plan.rooms[std::size_t(r)].name, render::colors::kBlack, 1.6f);
      }
      sheet = cv.take();
      render::writePngRGB(out / "contact_sheet.png", sheet);
      writeFileAtomic(out / "contact_sheet_plan.png", png);
    }
  }
  fs::remove_all(tmp);
  const Loo by_house = leaveOneOut(feats, house_label), by_type = leaveOneOut(feats, room_label);
  const Loo by_house_f = leaveOneOut(feats_furn, house_label), by_type_f = leaveOneOut(feats_furn, room_label);
  const double n = double(o.houses);
  nlohmann::json j;
  j["houses"] = o.houses;
  j["rooms"] = rooms_total;
  j["mean_triangles"] = double(tris) / n;
  j["ms_per_house"] = {{"generate_mesh_textures", t_gen / n},
                       {"sidecar_json", t_sidecar / n},
                       {"plan_png", t_plan / n},
                       {"glb", t_glb / n},
                       {"total", (t_gen + t_sidecar + t_plan + t_glb) / n}};
  j["appearance"] = {
      {"views", feats.size()},
      {"image", o.size},
      {"histogram", "4x4x4 RGB, L1, leave-one-out 1-NN"},
      {"house_accuracy", by_house.accuracy},
      {"house_chance", by_house.chance},
      {"room_type_accuracy", by_type.accuracy},
      {"room_type_chance", by_type.chance},
      {"room_types", type_id.size()},
      {"furniture_view", {{"house_accuracy", by_house_f.accuracy}, {"room_type_accuracy", by_type_f.accuracy}}}};
  j["contact_sheet"] = (out / "contact_sheet.png").string();
  writeJsonAtomic(out / "bench_houses.json", j);
  std::printf(
      "generation (%d houses, %.0f triangles each): %.1f ms/house total = mesh+textures %.1f + sidecar %.1f + "
      "plan %.1f + glb %.1f\n",
      o.houses, double(tris) / n, (t_gen + t_sidecar + t_plan + t_glb) / n, t_gen / n, t_sidecar / n, t_plan / n,
      t_glb / n);
  std::printf(
      "appearance (%zu room views, 1-NN on colour histograms): house id %.1f%% (chance %.1f%%), room type "
      "%.1f%% (chance %.1f%%)\n",
      feats.size(), 100 * by_house.accuracy, 100 * by_house.chance, 100 * by_type.accuracy, 100 * by_type.chance);
  std::printf("  facing the most furniture instead: house id %.1f%%, room type %.1f%% (same chance levels)\n",
              100 * by_house_f.accuracy, 100 * by_type_f.accuracy);
  std::printf("contact sheet: %s\n", (out / "contact_sheet.png").string().c_str());
}

}  // namespace

void addBenchHouses(CLI::App& bench) {
  auto o = std::make_shared<BenchHousesOptions>();
  CLI::App* c = bench.add_subcommand("houses", "house generation speed and the appearance/semantics measurement");
  c->add_option("--houses", o->houses, "houses to generate and render")
      ->check(CLI::Range(2, 10000))
      ->capture_default_str();
  c->add_option("--seed", o->seed, "seed of the houses (as gen-houses --seed)")->capture_default_str();
  c->add_option("--size", o->size, "view size WxH for the histograms")->capture_default_str();
  c->add_option("--sheet-size", o->sheet_size, "view size WxH on the contact sheet")->capture_default_str();
  c->add_option("--out", o->out, "output folder")->capture_default_str();
  c->add_option("--threads", o->threads, "render threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  c->callback([o] { run(*o); });
}

}  // namespace emnav::tools

#include "sim/rollout/rollout.h"

#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "assets/core/progress.h"
#include "assets/importer.h"
#include "render/canvas.h"
#include "render/image_io.h"
#include "render/panorama.h"
#include "render/renderer.h"
#include "sim/episodes/task_house_io.h"
#include "sim/nav/connectivity.h"
#include "sim/nav/continuous_agent.h"
#include "sim/nav/physics_world.h"
#include "sim/rollout/episode_log.h"
#include "sim/rollout/gif_writer.h"
#include "sim/rollout/html_report.h"
#include "sim/rollout/topdown_map.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <map>
#include <mutex>
#include <set>
#include <thread>
#include <unordered_map>

namespace emnav::sim {

namespace fs = std::filesystem;
using render::Vec2;

// ---------------------------------------------------------------- policies

namespace {

class BaselinePolicy : public RolloutPolicy {
 public:
  BaselinePolicy(Baseline b, BaselineConfig cfg) : b_(b), cfg_(cfg) {}
  std::string name() const override { return std::string("baseline ") + baselineName(b_); }
  PolicyEpisode act(const Task& task, const NavGraph& g, std::size_t index) const override {
    return {runBaseline(b_, task, g, index, cfg_), {}};
  }

 private:
  Baseline b_;
  BaselineConfig cfg_;
};

class PredictionsPolicy : public RolloutPolicy {
 public:
  PredictionsPolicy(std::string file, std::vector<Prediction> preds) : file_(std::move(file)) {
    for (auto& p : preds) by_id_.emplace(p.instr_id, std::move(p));
  }
  std::string name() const override { return file_; }
  bool covers(const Task& t) const override { return by_id_.count(t.id) > 0; }
  PolicyEpisode act(const Task& task, const NavGraph&, std::size_t) const override {
    auto it = by_id_.find(task.id);
    if (it == by_id_.end()) throw Error(file_, "no prediction for episode '" + task.id + "'");
    return {it->second, {}};
  }

 private:
  std::string file_;
  std::unordered_map<std::string, Prediction> by_id_;
};

}  // namespace

std::unique_ptr<RolloutPolicy> makeBaselinePolicy(Baseline b, const BaselineConfig& cfg) {
  return std::make_unique<BaselinePolicy>(b, cfg);
}

std::unique_ptr<RolloutPolicy> makePredictionsPolicy(const fs::path& file, const std::vector<Task>& tasks) {
  std::vector<Prediction> preds = readPredictions(file);
  std::set<std::string> ids;
  for (const auto& t : tasks) ids.insert(t.id);
  for (std::size_t i = 0; i < preds.size(); ++i)
    if (!ids.count(preds[i].instr_id))
      throw Error(file.string() + ": entry " + std::to_string(i) + ": field 'instr_id': no episode '" +
                  preds[i].instr_id + "' in the tasks");
  return std::make_unique<PredictionsPolicy>(file.string(), std::move(preds));
}

// ---------------------------------------------------------------- inputs

fs::path findConnectivity(const RolloutInput& in, const std::string& scan) {
  std::vector<fs::path> candidates;
  if (!in.graphs.empty()) candidates.push_back(connectivityPath(in.graphs, scan));
  candidates.push_back(connectivityPath(in.houses / scan, scan));
  candidates.push_back(connectivityPath(in.houses / "graphs", scan));
  candidates.push_back(connectivityPath(in.tasks.parent_path() / "graphs", scan));
  std::error_code ec;
  std::string looked;
  for (const auto& c : candidates) {
    if (fs::exists(c, ec)) return c;
    looked += (looked.empty() ? "" : ", ") + c.string();
  }
  throw Error(in.tasks.string(), "no nav graph for scan '" + scan + "' (looked at " + looked + "; give --graphs DIR)");
}

std::string episodeFolder(const std::string& id) {
  std::string s = id;
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) c = '_';
  if (s.empty() || s == "." || s == "..") s = "_" + s;
  return s;
}

// ---------------------------------------------------------------- one episode

namespace {

// The 12 horizon views of one single-channel image of each frame, side by side.
template <typename T>
render::Image<T> horizonStrip(const std::vector<render::Frame>& views, render::Image<T> render::Frame::*channel) {
  const render::Image<T>& first = views[0].*channel;
  render::Image<T> strip(first.width * render::kHeadings, first.height);
  for (int v = 0; v < render::kHeadings; ++v) {
    const render::Image<T>& img = views[std::size_t(v)].*channel;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) strip.at(v * img.width + x, y) = img.at(x, y);
  }
  return strip;
}

struct House {
  assets::ScenePtr scene;
  std::unique_ptr<render::Renderer> renderer;
  NavGraphPtr graph;
  std::unique_ptr<TopDownMap> step_map, big_map;
  CollisionMeshPtr collision;
};

char* stepName(char* buf, std::size_t n, const char* prefix, int step) {
  std::snprintf(buf, n, "%s_%03d.png", prefix, step);
  return buf;
}

// The view with the candidates drawn: rings at each neighbour (projected 0.5 m above its
// floor point, so that near ones below the view's lower edge still land inside), the chosen
// one filled, and a caption bar.
void drawCandidates(render::Canvas& cv, const render::CameraPose& pose, const render::Intrinsics& k, const NavGraph& g,
                    const StepLog& s) {
  const float scale = std::max(1.0f, float(k.height) / 240.0f);
  for (std::size_t c = 0; c < s.candidates.size(); ++c) {
    const bool chosen = s.chosen == int(c) + 1;
    const Vec3 p = g.node(s.candidates[c].node).floorPoint() + Vec3(0, 0, 0.5f);
    float px = 0, py = 0;
    const render::Rgb col = chosen ? map_colors::kStart : render::colors::kCyan;
    if (render::projectPoint(pose, k, p, px, py) && px >= 0 && px < float(k.width)) {
      py = std::clamp(py, 12.0f * scale, float(k.height) - 10.0f * scale);
      const Vec2 q(px, py);
      if (chosen) {
        cv.disc(q, 9.0f * scale, col, 0.85f);
        cv.circle(q, 11.0f * scale, render::colors::kWhite, 2.0f * scale);
      } else {
        cv.circle(q, 7.0f * scale, col, 2.0f * scale, 0.9f);
      }
      char label[64];
      if (s.probabilities.size() > c + 1)
        std::snprintf(label, sizeof label, "%.1fm p=%.2f", s.candidates[c].distance, s.probabilities[c + 1]);
      else
        std::snprintf(label, sizeof label, "%.1fm", s.candidates[c].distance);
      cv.text(q + Vec2(12.0f * scale, -4.0f * scale), label, render::colors::kWhite, scale);
    } else if (chosen) {
      // Out of view: an arrow at the side it lies on.
      const bool right = s.candidates[c].rel_heading > 0;
      const float y = float(k.height) * 0.5f, x0 = right ? float(k.width) - 30 * scale : 30 * scale;
      cv.arrow(Vec2(x0, y), Vec2(right ? float(k.width) - 4 : 4.0f, y), col, 4.0f * scale, 12.0f * scale);
    }
  }
  // Caption.
  cv.fillRect(0, 0, float(k.width), 11.0f * scale, render::colors::kBlack, 0.6f);
  char cap[160];
  // Viewpoint ids are long hashes: the caption shows their first 8 characters.
  std::snprintf(cap, sizeof cap, "step %d  %s%s%.8s  heading %.0f", s.step, s.action.c_str(),
                s.next_viewpoint.empty() ? "" : " -> ", s.next_viewpoint.c_str(), s.heading * 180.0 / M_PI);
  if (!s.probabilities.empty())
    std::snprintf(cap + std::strlen(cap), sizeof cap - std::strlen(cap), "  p(stop)=%.2f", s.probabilities[0]);
  cv.text(Vec2(3, 2), cap, render::colors::kWhite, scale);
  if (s.action == "stop") {
    const Vec2 sz = render::Canvas::textSize("STOP", 3.0f * scale);
    cv.text(Vec2(0.5f * (float(k.width) - sz.x()), float(k.height) - sz.y() - 6), "STOP", map_colors::kGoal,
            3.0f * scale);
  }
  if (s.collided) cv.text(Vec2(3, 14.0f * scale), "collision", map_colors::kGoal, 1.5f * scale);
}

struct EpisodeJob {
  const Task* task = nullptr;
  const House* house = nullptr;
  PolicyEpisode policy;
  nlohmann::json metrics;
  fs::path dir;
};

int stepsOf(const EpisodeJob& j) { return int(j.policy.prediction.trajectory.size()); }

// The map's fixed marks: the reference path, the start and the goal (or the goal region).
MapOverlay episodeOverlay(const Task& task, const NavGraph& g) {
  MapOverlay ov;
  for (const auto& id : task.path) ov.reference.push_back(g.index(id));
  ov.start = g.index(task.start);
  if (task.kind == TaskKind::kNDH) {
    for (const auto& id : task.goal_region) ov.goal_region.push_back(g.index(id));
  } else if (!task.path.empty()) {
    ov.goal = g.index(task.path.back());
  }
  return ov;
}

// Step t of a trajectory: where the agent is, its candidates sorted by angle from the view
// centre (MatterSim's order), the policy's probabilities in that order, and the action taken.
StepLog stepLog(const NavGraph& g, const PolicyEpisode& policy, const std::vector<int>& nodes, int t,
                const Vec3& position) {
  const auto& traj = policy.prediction.trajectory;
  StepLog s;
  s.step = t;
  s.node = nodes[std::size_t(t)];
  s.viewpoint = traj[std::size_t(t)].viewpoint;
  s.heading = traj[std::size_t(t)].heading;
  s.elevation = traj[std::size_t(t)].elevation;
  s.position = position;
  for (const auto& nb : g.neighbors(s.node)) {
    const Vec3& q = g.node(nb.node).position;
    Candidate c;
    c.node = nb.node;
    c.viewpoint = g.node(nb.node).id;
    c.rel_heading = wrapAngle(headingTo(s.position, q) - float(s.heading));
    c.rel_elevation = elevationTo(s.position, q) - float(s.elevation);
    c.distance = (q - s.position).norm();
    s.candidates.push_back(c);
  }
  std::stable_sort(s.candidates.begin(), s.candidates.end(), [](const Candidate& a, const Candidate& b) {
    return std::abs(a.rel_heading) < std::abs(b.rel_heading);
  });
  if (t < int(policy.probabilities.size())) {
    const ActionProbabilities& p = policy.probabilities[std::size_t(t)];
    s.probabilities.push_back(p.stop);
    for (const Candidate& c : s.candidates) {
      auto it = p.moves.find(c.viewpoint);
      s.probabilities.push_back(it == p.moves.end() ? 0.0f : it->second);  // not offered: masked
    }
  }
  if (t + 1 == int(traj.size())) {
    s.action = "stop";
    s.chosen = 0;
  } else if (nodes[std::size_t(t + 1)] == s.node) {
    s.action = "turn";
  } else {
    s.next_viewpoint = traj[std::size_t(t + 1)].viewpoint;
    s.action = "jump";
    for (std::size_t c = 0; c < s.candidates.size(); ++c)
      if (s.candidates[c].node == nodes[std::size_t(t + 1)]) s.action = "forward", s.chosen = int(c) + 1;
  }
  return s;
}

// A step's images: the agent's view with its candidates beside the map (returned, for the
// GIF), and the 12 horizon views with the one it faces framed (and their depth and semantics).
render::ImageRGB writeStepImages(const House& h, const RolloutConfig& cfg, const fs::path& dir, MapOverlay& ov,
                                 const std::vector<int>& nodes, StepLog& s) {
  const render::Intrinsics k{cfg.width, cfg.height, cfg.vfov};
  const render::Intrinsics pk{std::max(8, cfg.width / 2), std::max(6, cfg.height / 2), cfg.vfov};
  const unsigned pano_out = render::kRGB | (cfg.depth ? render::kDepth : 0u) | (cfg.semantic ? render::kSemantic : 0u);
  char name[64];
  const int t = s.step;
  const render::CameraPose pose{s.position, float(s.heading), float(s.elevation)};
  render::Frame view;
  h.renderer->render(pose, k, {render::kRGB, true}, view);
  render::Canvas vc(std::move(view.rgb));
  drawCandidates(vc, pose, k, *h.graph, s);
  ov.agent.assign(nodes.begin(), nodes.begin() + t + 1);
  ov.current = s.node;
  ov.position = s.position;
  ov.heading = float(s.heading);
  const render::ImageRGB map = h.step_map->draw(ov);
  render::Canvas step(cfg.width + cfg.height, cfg.height, render::colors::kWhite);
  step.blit(vc.image(), 0, 0);
  step.blit(map, cfg.width, 0, cfg.height, cfg.height);
  s.image = stepName(name, sizeof name, "step", t);
  render::writePngRGB(dir / s.image, step.image());

  std::vector<render::CameraPose> poses;
  for (int v = 0; v < render::kHeadings; ++v) poses.push_back({s.position, float(v) * render::kViewStep, 0.0f});
  std::vector<render::Frame> pano;
  h.renderer->renderViews(poses, pk, {pano_out, true}, pano);
  render::Canvas strip(pk.width * render::kHeadings, pk.height, render::colors::kBlack);
  for (int v = 0; v < render::kHeadings; ++v) strip.blit(pano[std::size_t(v)].rgb, v * pk.width, 0);
  const int facing = int(std::lround(s.heading / render::kViewStep)) % render::kHeadings;
  const int fv = (facing + render::kHeadings) % render::kHeadings;
  strip.strokeRect(float(fv * pk.width) + 1, 1, float((fv + 1) * pk.width) - 1, float(pk.height) - 1,
                   render::colors::kYellow, 2.0f);
  s.panorama = stepName(name, sizeof name, "pano", t);
  render::writePngRGB(dir / s.panorama, strip.image());
  if (cfg.depth) {
    s.depth = stepName(name, sizeof name, "depth", t);
    render::writeDepthPng(dir / s.depth, horizonStrip(pano, &render::Frame::depth));
  }
  if (cfg.semantic) {
    s.semantic = stepName(name, sizeof name, "semantic", t);
    render::writeSemanticPng(dir / s.semantic, horizonStrip(pano, &render::Frame::object));
  }
  return step.take();
}

// Continuous mode: walks to `target` with collisions (turn to face it, then forward in short
// calls so that the swept path follows any sliding), then puts the body there: the discrete
// trajectory goes on from the next viewpoint (the metrics score it), so that a blocked move
// does not shift every later step.
void walkTo(ContinuousAgent& agent, const Vec3& target, float step_length, MapOverlay& ov, StepLog& s) {
  const Vec3 from = agent.floorPoint();
  agent.turn(wrapAngle(headingTo(from, target) - agent.heading()));
  float left = Eigen::Vector2f(target.x() - from.x(), target.y() - from.y()).norm();
  while (left > 1e-3f) {
    const float d = std::min(step_length, left);
    const MoveResult r = agent.moveForward(d);
    s.swept.push_back(agent.camera());
    ov.swept.push_back(agent.camera());
    if (r.collided) {
      s.collided = true;
      ov.collisions.push_back(agent.floorPoint());
    }
    if (r.blocked || r.moved < 1e-4f) {
      s.blocked = r.blocked || r.moved < 1e-4f;
      break;
    }
    left -= r.moved;
  }
  agent.reset(target, agent.heading());
  ov.swept.push_back(agent.camera());
}

void runEpisode(const EpisodeJob& job, const RolloutConfig& cfg, const std::string& policy_name, Progress* bar) {
  const Task& task = *job.task;
  const House& h = *job.house;
  const NavGraph& g = *h.graph;
  const auto& traj = job.policy.prediction.trajectory;
  fs::create_directories(job.dir);
  std::vector<int> nodes;
  for (const auto& s : traj) nodes.push_back(g.index(s.viewpoint));
  MapOverlay ov = episodeOverlay(task, g);
  std::unique_ptr<PhysicsWorld> world;
  std::unique_ptr<ContinuousAgent> agent;
  if (cfg.continuous) {
    world = std::make_unique<PhysicsWorld>(h.collision);
    agent = std::make_unique<ContinuousAgent>(*world);
    try {
      agent->reset(g.node(nodes[0]).floorPoint(), float(traj[0].heading));
    } catch (const Error& e) {
      throw Error("episode " + task.id + ": start " + task.start + ": " + e.what());
    }
    ov.swept.push_back(agent->camera());
  }
  std::vector<render::ImageRGB> frames;
  EpisodeLog log;
  log.policy = policy_name;
  log.continuous = cfg.continuous;
  log.metrics = job.metrics;
  for (int t = 0; t < int(traj.size()); ++t) {
    const int node = nodes[std::size_t(t)];
    StepLog s = stepLog(g, job.policy, nodes, t, cfg.continuous ? agent->camera() : g.node(node).position);
    render::ImageRGB step = writeStepImages(h, cfg, job.dir, ov, nodes, s);
    if (cfg.gif) frames.push_back(std::move(step));
    if (cfg.continuous && t + 1 < int(traj.size()) && nodes[std::size_t(t + 1)] != s.node)
      walkTo(*agent, g.node(nodes[std::size_t(t + 1)]).floorPoint(), cfg.continuous_step, ov, s);
    log.steps.push_back(std::move(s));
    if (bar) bar->tick();
  }
  // Final map (larger), GIF, episode.json, the page.
  ov.agent = nodes;
  render::writePngRGB(job.dir / "map.png", h.big_map->draw(ov));
  if (cfg.gif && !frames.empty()) writeGif(job.dir / "rollout.gif", frames);
  const nlohmann::json ej = episodeToJson(task, log);
  writeJsonAtomic(job.dir / "episode.json", ej);
  writeFileAtomic(job.dir / "index.html", episodeHtml(ej));
}

}  // namespace

// ---------------------------------------------------------------- the run

namespace {

// The episodes to roll out, in file order (or --ids order).
std::vector<std::size_t> selectEpisodes(const TaskFile& tf, const RolloutInput& in, const RolloutPolicy& policy) {
  std::vector<std::size_t> sel;
  if (!in.ids.empty()) {
    std::unordered_map<std::string, std::size_t> idx;
    for (std::size_t i = 0; i < tf.tasks.size(); ++i) idx.emplace(tf.tasks[i].id, i);
    for (const auto& id : in.ids) {
      auto it = idx.find(id);
      if (it == idx.end()) throw Error(in.tasks.string(), "--ids: no episode '" + id + "'");
      sel.push_back(it->second);
    }
  } else {
    for (std::size_t i = 0; i < tf.tasks.size(); ++i)
      if (policy.covers(tf.tasks[i])) sel.push_back(i);
    if (in.episodes > 0 && sel.size() > std::size_t(in.episodes)) sel.resize(std::size_t(in.episodes));
  }
  if (sel.empty()) throw Error(in.tasks.string(), "no episodes to roll out");
  return sel;
}

// Each house's scene, renderer and maps (and collision mesh for continuous motion).
void loadHouses(const fs::path& houses_dir, const RolloutConfig& cfg, std::map<std::string, House>& houses) {
  std::map<std::string, fs::path> house_dir;
  for (const auto& r : listHouses(houses_dir)) house_dir[r.scan] = r.dir;
  for (auto& [scan, h] : houses) {
    auto it = house_dir.find(scan);
    if (it == house_dir.end())
      throw Error(houses_dir.string(), "no house for scan '" + scan + "' (no " + scan + "/house.glb)");
    std::vector<std::string> warnings;
    assets::ImportOptions io;
    io.log_warnings = false;
    h.scene = std::make_shared<const assets::Scene>(assets::loadScene(it->second / "house.glb", io, &warnings));
    h.renderer = render::makeRenderer(h.scene, {"embree", 0});
    h.step_map = std::make_unique<TopDownMap>(*h.scene, h.graph, cfg.height, cfg.height, it->second);
    h.big_map = std::make_unique<TopDownMap>(*h.scene, h.graph, cfg.map_size, cfg.map_size, it->second);
    if (cfg.continuous) h.collision = std::make_shared<const CollisionMesh>(*h.scene);
  }
}

// The episodes over the workers; one renderer per house shared by all of them. The first
// error stops the others and is rethrown.
void runJobs(const std::vector<EpisodeJob>& jobs, const RolloutConfig& cfg, const std::string& policy_name,
             int total_steps) {
  Progress bar("rollout", std::size_t(total_steps), cfg.progress && isatty(2));
  int workers = cfg.threads > 0 ? cfg.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  workers = std::min<int>(workers, int(jobs.size()));
  std::atomic<std::size_t> next{0};
  std::mutex mu;
  std::exception_ptr error;
  auto work = [&] {
    for (;;) {
      const std::size_t e = next.fetch_add(1);
      if (e >= jobs.size()) return;
      {
        std::lock_guard<std::mutex> lock(mu);
        if (error) return;
      }
      try {
        runEpisode(jobs[e], cfg, policy_name, &bar);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

// OUT/index.html's rows: one per episode with its scores.
std::vector<ReportRow> reportRows(const std::vector<Task>& tasks, const std::vector<EpisodeJob>& jobs,
                                  const EvalReport& report) {
  std::vector<ReportRow> rows;
  for (std::size_t e = 0; e < jobs.size(); ++e) {
    const EpisodeScore& s = report.episodes[e];
    ReportRow r;
    r.id = tasks[e].id;
    r.folder = "episodes/" + jobs[e].dir.filename().string();
    r.task = taskKindName(tasks[e].kind);
    r.scan = tasks[e].scan;
    r.steps = stepsOf(jobs[e]);
    r.sr = s.sr, r.spl = s.spl, r.pl = s.pl, r.ne = s.ne;
    r.ndh = s.ndh;
    r.progress = s.ndh ? s.progress : 0.0;
    rows.push_back(r);
  }
  return rows;
}

nlohmann::json rolloutConfig(const RolloutInput& in, const RolloutConfig& cfg, const std::string& policy_name,
                             std::size_t episodes) {
  nlohmann::json config;
  config["command"] = "rollout";
  config["houses"] = in.houses.string();
  config["graphs"] = in.graphs.string();
  config["tasks"] = in.tasks.string();
  config["policy"] = policy_name;
  config["episodes"] = episodes;
  config["size"] = std::to_string(cfg.width) + "x" + std::to_string(cfg.height);
  config["continuous"] = cfg.continuous;
  config["depth"] = cfg.depth;
  config["semantic"] = cfg.semantic;
  config["map_size"] = cfg.map_size;
  return config;
}

}  // namespace

RolloutSummary runRollouts(const RolloutInput& in, const RolloutPolicy& policy, const RolloutConfig& cfg,
                           const fs::path& out, const std::function<void(const fs::path&)>& write_config) {
  const TaskFile tf = loadTaskFile(in.tasks, in.ndh_path);
  const std::vector<std::size_t> sel = selectEpisodes(tf, in, policy);

  // Graphs, policies, metrics: every input error surfaces here, before anything is written.
  std::map<std::string, House> houses;
  GraphMap graphs;
  for (std::size_t i : sel) {
    const std::string& scan = tf.tasks[i].scan;
    if (graphs.count(scan)) continue;
    auto g = std::make_shared<const NavGraph>(readConnectivity(findConnectivity(in, scan)));
    graphs[scan] = g;
    houses[scan].graph = g;
  }
  std::vector<Task> tasks;
  std::vector<PolicyEpisode> eps;
  std::vector<Prediction> preds;
  for (std::size_t i : sel) {
    tasks.push_back(tf.tasks[i]);
    eps.push_back(policy.act(tf.tasks[i], *graphs.at(tf.tasks[i].scan), i));
    preds.push_back(eps.back().prediction);
  }
  const EvalReport report = evaluatePredictions(tasks, graphs, preds, policy.name(), cfg.metrics);
  const nlohmann::json rep_json = reportToJson(report);
  loadHouses(in.houses, cfg, houses);

  AtomicPath dir(out);
  fs::create_directories(dir.tmp() / "episodes");
  std::vector<EpisodeJob> jobs(tasks.size());
  std::set<std::string> folders;
  int total_steps = 0;
  for (std::size_t e = 0; e < tasks.size(); ++e) {
    EpisodeJob& j = jobs[e];
    j.task = &tasks[e];
    j.house = &houses.at(tasks[e].scan);
    j.policy = std::move(eps[e]);
    j.metrics = rep_json["per_episode"][e];
    std::string f = episodeFolder(tasks[e].id);
    while (folders.count(f)) f += "_";
    folders.insert(f);
    j.dir = dir.tmp() / "episodes" / f;
    total_steps += stepsOf(j);
  }
  const auto t0 = std::chrono::steady_clock::now();
  runJobs(jobs, cfg, policy.name(), total_steps);  // on an error, `dir` removes the temporary folder
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json metrics = rep_json;
  metrics["tasks"] = in.tasks.string();
  metrics["predictions"] = policy.name();
  writeJsonAtomic(dir.tmp() / "metrics.json", metrics);
  writeFileAtomic(dir.tmp() / "index.html",
                  indexHtml(reportRows(tasks, jobs, report),
                            "emnav rollout: " + in.tasks.filename().string() + " (" + policy.name() + ")"));
  if (write_config)
    write_config(dir.tmp());
  else
    writeJsonAtomic(dir.tmp() / "config.json", rolloutConfig(in, cfg, policy.name(), tasks.size()));
  dir.commit();

  RolloutSummary sum;
  sum.episodes = int(tasks.size());
  sum.steps = total_steps;
  sum.seconds = seconds;
  sum.report = report;
  return sum;
}

}  // namespace emnav::sim

#include "agent/train/graph_environment.h"

#include "assets/core/error.h"

#include <algorithm>
#include <cmath>

namespace emnav::agent {
namespace {

constexpr float kStep = float(M_PI / 6);  // 30 degrees between views

// The view (of 36) nearest an absolute heading/elevation.
int nearestView(float heading, float elevation) {
  const int h = int(std::lround(heading / kStep)) % 12;
  const int e = elevation < -kStep / 2 ? 0 : elevation > kStep / 2 ? 2 : 1;
  return 12 * e + (h + 12) % 12;
}

void appendFeature(float* dst, const float* view, int D, float rel_heading, float rel_elevation) {
  std::copy_n(view, D, dst);
  dst[D] = std::sin(rel_heading), dst[D + 1] = std::cos(rel_heading);
  dst[D + 2] = std::sin(rel_elevation), dst[D + 3] = std::cos(rel_elevation);
}

}  // namespace

GraphEnvironment::GraphEnvironment(std::shared_ptr<const GraphTaskSet> set) : set_(std::move(set)) {}

Observation GraphEnvironment::reset(const Episode& e) {
  if (e.key < 0 || e.key >= std::int64_t(set_->tasks.size()))
    throw Error("episode " + e.id, "key out of range of the task set");
  task_ = &set_->tasks[e.key];
  auto g = set_->graphs.find(task_->scan);
  if (g == set_->graphs.end()) throw Error("task " + task_->id, "no nav graph for scan '" + task_->scan + "'");
  graph_ = g->second;
  path_.clear(), goals_.clear();
  for (const auto& v : task_->path) path_.push_back(graph_->index(v));
  for (const auto& v : task_->goal_region) goals_.push_back(graph_->index(v));
  if ((goals_.empty() || (task_->kind == sim::TaskKind::kNDH && set_->ndh_reward_location)) && !path_.empty())
    goals_ = {path_.back()};
  if (goals_.empty()) throw Error("task " + task_->id, "no goal (empty path and goal region)");
  node_ = graph_->index(task_->start);
  heading_ = float(task_->heading);
  visited_ = {node_};
  return observe();
}

double GraphEnvironment::goalDistance(int node) const {
  double d = sim::kUnreachable;
  for (int g : goals_) d = std::min<double>(d, graph_->distance(node, g));
  return d;
}

StepResult GraphEnvironment::step(int action) {
  if (!task_) throw Error("graph environment", "step() before reset()");
  if (action < 0 || action >= int(candidates_.size()))
    throw Error("task " + task_->id, "action " + std::to_string(action) + " out of range");
  StepResult r;
  const double before = goalDistance(node_);
  if (action == 0) {
    r.done = true;
    r.reward = before <= set_->success_distance ? 1.0f : 0.0f;
    return r;
  }
  const int next = candidates_[action];
  heading_ = graph_->heading(node_, next);
  node_ = next;
  visited_.push_back(node_);
  r.reward = float(before - goalDistance(node_));
  r.observation = observe();
  return r;
}

Observation GraphEnvironment::observe() {
  const int D = set_->features->dim(), F = D + 4;
  const float* raw = set_->features->views(task_->scan, graph_->node(node_).id).get();
  Observation o;
  o.feature_dim = F;
  o.viewpoint = graph_->node(node_).id;
  o.heading = heading_;
  auto views = std::make_shared<std::vector<float>>(std::size_t(kNumViews) * F);
  for (int v = 0; v < kNumViews; ++v)
    appendFeature(views->data() + v * F, raw + v * D, D, sim::wrapAngle((v % 12) * kStep - heading_),
                  (v / 12 - 1) * kStep);
  o.views = std::shared_ptr<const float>(views, views->data());

  // Stop (stay) first, then neighbours by angular distance from the heading (MatterSim).
  candidates_ = {node_};
  std::vector<std::pair<float, int>> order;
  for (const auto& n : graph_->neighbors(node_)) {
    const float dh = sim::wrapAngle(graph_->heading(node_, n.node) - heading_);
    const float de = graph_->elevation(node_, n.node);
    order.emplace_back(std::hypot(dh, de), n.node);
  }
  std::sort(order.begin(), order.end());
  for (auto& [a, n] : order) candidates_.push_back(n);
  o.num_candidates = int(candidates_.size());
  for (int n : candidates_) o.candidate_viewpoints.push_back(graph_->node(n).id);
  o.candidates.resize(std::size_t(o.num_candidates) * F);
  o.candidate_views.resize(std::size_t(o.num_candidates));
  o.candidate_views[0] = nearestView(heading_, 0);
  appendFeature(o.candidates.data(), raw + o.candidate_views[0] * D, D, 0, 0);
  for (int k = 1; k < o.num_candidates; ++k) {
    const float h = graph_->heading(node_, candidates_[k]), e = graph_->elevation(node_, candidates_[k]);
    o.candidate_views[k] = nearestView(h, e);
    appendFeature(o.candidates.data() + std::size_t(k) * F, raw + o.candidate_views[k] * D, D,
                  sim::wrapAngle(h - heading_), e);
  }
  if (set_->images) {
    o.images = set_->images->views(task_->scan, o.viewpoint);
    o.image_width = set_->images->width(), o.image_height = set_->images->height();
  }

  // Teacher: along the reference path while on it, else the shortest way to the goal.
  int next = -1;
  auto it = std::find(path_.rbegin(), path_.rend(), node_);
  if (it != path_.rend()) {
    auto fwd = it.base();  // element after the match
    next = fwd == path_.end() ? node_ : *fwd;
  } else {
    int best = goals_[0];
    for (int g : goals_)
      if (graph_->distance(node_, g) < graph_->distance(node_, best)) best = g;
    next = graph_->nextHop(node_, best);
  }
  o.teacher_action = 0;
  for (int k = 1; k < o.num_candidates; ++k)
    if (candidates_[k] == next) o.teacher_action = k;
  return o;
}

std::vector<Episode> episodesFromTasks(const std::vector<sim::Task>& tasks, const Vocabulary& vocab,
                                       const std::map<std::string, int>& house_ids, int max_tokens) {
  std::vector<Episode> out;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const auto& t = tasks[i];
    auto h = house_ids.find(t.scan);
    if (h == house_ids.end()) throw Error("task " + t.id, "scan '" + t.scan + "' is not a known house");
    Episode e;
    e.id = t.id;
    e.task = t.kind == sim::TaskKind::kVLN ? Task::kVln : Task::kNdh;
    e.house = h->second;
    e.key = std::int64_t(i);
    e.tokens = vocab.encode(tokenize(t.instruction), max_tokens);
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace emnav::agent

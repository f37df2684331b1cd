#include "agent/train/synthetic_world.h"

#include "assets/core/error.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace emnav::agent {
namespace {

const char* kDirWords[4] = {"north", "east", "south", "west"};
const std::vector<std::string> kChatter = {"hello", "where", "should", "i",  "go",     "?",    "the", "goal",
                                           "is",    "near",  "you",    "ok", "thanks", "head", "room"};

int gridDistance(int a, int b, int g) { return std::abs(a % g - b % g) + std::abs(a / g - b / g); }

class SyntheticEnv : public Environment {
 public:
  explicit SyntheticEnv(std::shared_ptr<const SyntheticWorld> w) : w_(std::move(w)) {}

  Observation reset(const Episode& e) override {
    if (e.key < 0 || e.key >= std::int64_t(w_->episodes().size())) throw Error("synthetic", "bad episode key");
    route_ = &w_->route(e.key);
    node_ = route_->start;
    steps_ = 0;
    return observe();
  }

  StepResult step(int action) override {
    StepResult r;
    if (action < 0 || action >= int(dirs_.size())) throw Error("synthetic", "action out of range");
    const int g = w_->config().grid;
    const int before = gridDistance(node_, route_->goal, g);
    ++steps_;
    if (action == 0) {
      r.done = true;
      r.reward = node_ == route_->goal ? 1.0f : 0.0f;
      return r;
    }
    node_ = w_->neighbour(node_, dirs_[action]);
    r.reward = float(before - gridDistance(node_, route_->goal, g));
    r.observation = observe();
    return r;
  }

 private:
  Observation observe() {
    const int F = w_->config().feature_dim, g = w_->config().grid;
    Observation o;
    o.feature_dim = F;
    auto& feats = *w_;
    o.views = std::shared_ptr<const float>(w_, feats.views(route_->house, node_));
    o.viewpoint = std::to_string(route_->house) + ":" + std::to_string(node_);
    // Candidates: stop (the view ahead), then the neighbours in a per-(node, step) shuffled order.
    dirs_ = {-1};
    for (int d = 0; d < 4; ++d)
      if (w_->neighbour(node_, d) >= 0) dirs_.push_back(d);
    std::mt19937 rng(std::uint32_t(node_ * 131 + steps_ * 7 + route_->house * 1009 + route_->goal));
    std::shuffle(dirs_.begin() + 1, dirs_.end(), rng);
    o.num_candidates = int(dirs_.size());
    o.candidates.resize(size_t(o.num_candidates) * F);
    for (int k = 0; k < o.num_candidates; ++k) {
      const int view = 12 + (k == 0 ? 0 : dirs_[k] * 3);  // horizon row, heading 0/90/180/270
      std::copy_n(o.views.get() + view * F, F, o.candidates.begin() + k * F);
    }
    // Teacher: follow the instructed route while on it, else a shortest move to the goal.
    int next = -1;
    auto it = std::find(route_->nodes.begin(), route_->nodes.end(), node_);
    if (it != route_->nodes.end() && it + 1 != route_->nodes.end()) next = *(it + 1);
    o.teacher_action = 0;
    if (node_ != route_->goal) {
      for (int k = 1; k < o.num_candidates; ++k) {
        const int n = w_->neighbour(node_, dirs_[k]);
        if (next >= 0 ? n == next : gridDistance(n, route_->goal, g) < gridDistance(node_, route_->goal, g)) {
          o.teacher_action = k;
          break;
        }
      }
    }
    return o;
  }

  std::shared_ptr<const SyntheticWorld> w_;
  const SyntheticWorld::Route* route_ = nullptr;
  int node_ = 0, steps_ = 0;
  std::vector<int> dirs_;
};

}  // namespace

std::shared_ptr<const SyntheticWorld> SyntheticWorld::create(const SyntheticWorldConfig& config) {
  return std::make_shared<const SyntheticWorld>(config);
}

int SyntheticWorld::neighbour(int node, int dir) const {
  const int g = config_.grid, x = node % g, y = node / g;
  static const int dx[4] = {0, 1, 0, -1}, dy[4] = {1, 0, -1, 0};
  const int nx = x + dx[dir], ny = y + dy[dir];
  if (nx < 0 || ny < 0 || nx >= g || ny >= g) return -1;
  return ny * g + nx;
}

const float* SyntheticWorld::views(int house, int node) const {
  return features_[size_t(house) * config_.grid * config_.grid + node]->data();
}

SyntheticWorld::SyntheticWorld(const SyntheticWorldConfig& c) : config_(c) {
  if (c.houses < 1 || c.grid < 2 || c.feature_dim < 5 || c.min_route < 1 || c.max_route < c.min_route)
    throw Error("synthetic world", "bad configuration");
  std::vector<std::string> words = {"walk", "then", "stop", "."};
  for (auto* d : kDirWords) words.push_back(d);
  words.insert(words.end(), kChatter.begin(), kChatter.end());
  std::sort(words.begin(), words.end());
  words.erase(std::unique(words.begin(), words.end()), words.end());
  vocab_ = Vocabulary(words);

  std::mt19937_64 rng(c.seed);
  std::normal_distribution<float> normal(0.f, 1.f);
  const int N = c.grid * c.grid, F = c.feature_dim;
  for (int h = 0; h < c.houses; ++h)
    for (int n = 0; n < N; ++n) {
      auto f = std::make_shared<std::vector<float>>(size_t(kNumViews) * F);
      for (int v = 0; v < kNumViews; ++v) {
        float* p = f->data() + v * F;
        for (int i = 0; i < F - 4; ++i) p[i] = normal(rng);
        const double heading = (v % 12) * M_PI / 6, elevation = (v / 12 - 1) * M_PI / 6;
        p[F - 4] = float(std::sin(heading)), p[F - 3] = float(std::cos(heading));
        p[F - 2] = float(std::sin(elevation)), p[F - 1] = float(std::cos(elevation));
      }
      features_.push_back(std::move(f));
    }

  std::uniform_int_distribution<int> node_d(0, N - 1), len_d(c.min_route, c.max_route), dir_d(0, 3);
  std::uniform_real_distribution<double> u01(0, 1);
  for (int h = 0; h < c.houses; ++h)
    for (int e = 0; e < c.episodes_per_house; ++e) {
      Route r{h, node_d(rng), 0, {}};
      std::vector<int> dirs;
      r.nodes = {r.start};
      const int len = len_d(rng);
      for (int tries = 0; int(dirs.size()) < len && tries < 100; ++tries) {
        const int d = dir_d(rng), n = neighbour(r.nodes.back(), d);
        if (n < 0 || std::find(r.nodes.begin(), r.nodes.end(), n) != r.nodes.end()) continue;
        r.nodes.push_back(n);
        dirs.push_back(d);
      }
      r.goal = r.nodes.back();
      Episode ep;
      ep.task = u01(rng) < c.ndh_fraction ? Task::kNdh : Task::kVln;
      ep.house = h;
      ep.key = std::int64_t(routes_.size());
      ep.id = std::to_string(h) + "_" + std::to_string(e);
      std::vector<std::string> text;
      if (ep.task == Task::kNdh)
        for (int i = 0; i < 6; ++i) text.push_back(kChatter[rng() % kChatter.size()]);
      text.push_back("walk");
      for (size_t i = 0; i < dirs.size(); ++i) {
        if (i) text.push_back("then");
        text.push_back(kDirWords[dirs[i]]);
      }
      text.push_back("then");
      text.push_back("stop");
      text.push_back(".");
      const int target = ep.task == Task::kNdh ? c.ndh_length : c.vln_length;
      if (int(text.size()) < target)
        text.insert(text.begin(), size_t(target) - text.size(), kChatter[rng() % kChatter.size()]);
      ep.tokens = vocab_.encode(text);
      routes_.push_back(std::move(r));
      episodes_.push_back(std::move(ep));
    }
}

std::unique_ptr<Environment> SyntheticWorld::makeEnvironment() const {
  return std::make_unique<SyntheticEnv>(shared_from_this());
}

bool SyntheticWorld::succeeded(const Trajectory& t) const {
  if (!t.stopped || t.steps.empty()) return false;
  const auto& r = routes_[t.episode.key];
  return t.steps.back().observation.viewpoint == std::to_string(r.house) + ":" + std::to_string(r.goal);
}

double SyntheticWorld::randomSuccessRate(int max_steps, int repeats, std::uint64_t seed) const {
  std::mt19937_64 rng(seed);
  auto env = makeEnvironment();
  int ok = 0, n = 0;
  for (int rep = 0; rep < repeats; ++rep)
    for (const auto& e : episodes_) {
      Trajectory t;
      t.episode = e;
      Observation o = env->reset(e);
      for (int s = 0; s < max_steps; ++s) {
        const int a = int(rng() % std::uint64_t(o.num_candidates));
        TrajectoryStep st;
        st.action = a;
        auto r = env->step(a);
        st.observation = std::move(o);
        t.steps.push_back(std::move(st));
        if (a == 0 || r.done) {
          t.stopped = a == 0;
          break;
        }
        o = std::move(r.observation);
      }
      ok += succeeded(t);
      ++n;
    }
  return n ? double(ok) / n : 0;
}

}  // namespace emnav::agent

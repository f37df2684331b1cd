#include "sim/nav/nav_graph.h"

#include "assets/core/error.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <set>

namespace emnav::sim {

float headingTo(const Vec3& from, const Vec3& to) {
  const float h = std::atan2(to.x() - from.x(), to.y() - from.y());
  return h < 0.0f ? h + float(2.0 * M_PI) : h;
}

float elevationTo(const Vec3& from, const Vec3& to) {
  const Vec3 d = to - from;
  return std::atan2(d.z(), std::hypot(d.x(), d.y()));
}

float wrapAngle(float a) {
  const float two_pi = float(2.0 * M_PI);
  a = std::fmod(a, two_pi);
  if (a <= -float(M_PI)) a += two_pi;
  if (a > float(M_PI)) a -= two_pi;
  return a;
}

NavGraph::NavGraph(std::string scan, std::vector<NavNode> nodes, const std::vector<std::pair<int, int>>& edges)
    : scan_(std::move(scan)), nodes_(std::move(nodes)) {
  const int n = int(nodes_.size());
  for (int i = 0; i < n; ++i)
    if (!index_.emplace(nodes_[i].id, i).second) throw Error(scan_, "duplicate viewpoint id '" + nodes_[i].id + "'");
  std::set<std::pair<int, int>> unique;
  for (const auto& [a, b] : edges) {
    if (a < 0 || b < 0 || a >= n || b >= n)
      throw Error(scan_, "edge (" + std::to_string(a) + ", " + std::to_string(b) + ") out of range for " +
                             std::to_string(n) + " nodes");
    if (a != b) unique.emplace(std::min(a, b), std::max(a, b));
  }
  adjacency_.resize(std::size_t(n));
  for (const auto& [a, b] : unique) {
    const float len = (nodes_[a].position - nodes_[b].position).norm();
    edges_.push_back({a, b, len});
    adjacency_[a].push_back({b, len});
    adjacency_[b].push_back({a, len});
  }
  for (auto& adj : adjacency_)
    std::sort(adj.begin(), adj.end(), [](const Neighbor& x, const Neighbor& y) { return x.node < y.node; });
  computeShortestPaths();
}

void NavGraph::computeShortestPaths() {
  const std::size_t n = nodes_.size();
  dist_.assign(n * n, kUnreachable);
  next_.assign(n * n, -1);
  std::vector<double> d(n);
  std::vector<int> first(n);
  using Item = std::pair<double, int>;
  for (std::size_t s = 0; s < n; ++s) {
    std::fill(d.begin(), d.end(), std::numeric_limits<double>::infinity());
    std::fill(first.begin(), first.end(), -1);
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
    d[s] = 0.0;
    first[s] = int(s);
    pq.push({0.0, int(s)});
    while (!pq.empty()) {
      const auto [du, u] = pq.top();
      pq.pop();
      if (du > d[u]) continue;
      for (const Neighbor& nb : adjacency_[u]) {
        const double nd = du + double(nb.length);
        if (nd < d[nb.node]) {
          d[nb.node] = nd;
          first[nb.node] = (u == int(s)) ? nb.node : first[u];
          pq.push({nd, nb.node});
        }
      }
    }
    for (std::size_t t = 0; t < n; ++t) {
      dist_[s * n + t] = std::isinf(d[t]) ? kUnreachable : float(d[t]);
      next_[s * n + t] = first[t];
    }
  }
  component_.assign(n, -1);
  components_ = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (component_[i] >= 0) continue;
    for (std::size_t j = i; j < n; ++j)
      if (component_[j] < 0 && dist_[i * n + j] != kUnreachable) component_[j] = components_;
    ++components_;
  }
}

bool NavGraph::adjacent(int a, int b) const {
  const auto& adj = adjacency_[std::size_t(a)];
  return std::binary_search(adj.begin(), adj.end(), Neighbor{b, 0.0f},
                            [](const Neighbor& x, const Neighbor& y) { return x.node < y.node; });
}

int NavGraph::find(const std::string& id) const {
  auto it = index_.find(id);
  return it == index_.end() ? -1 : it->second;
}

int NavGraph::index(const std::string& id) const {
  const int i = find(id);
  if (i < 0) throw Error(scan_, "unknown viewpoint '" + id + "'");
  return i;
}

std::vector<int> NavGraph::shortestPath(int a, int b) const {
  std::vector<int> path;
  if (nextHop(a, b) < 0) return path;
  path.push_back(a);
  // Each hop follows a shortest path tree, so the walk is a shortest path and terminates
  // within n steps; the bound only guards against corrupt data.
  for (int u = a, steps = 0; u != b && steps <= size(); ++steps) {
    u = nextHop(u, b);
    path.push_back(u);
  }
  return path;
}

std::vector<std::string> NavGraph::shortestPath(const std::string& a, const std::string& b) const {
  std::vector<std::string> ids;
  for (int i : shortestPath(index(a), index(b))) ids.push_back(nodes_[i].id);
  return ids;
}

float NavGraph::pathLength(const std::vector<int>& path) const {
  double len = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) len += euclidean(path[i - 1], path[i]);
  return float(len);
}

int NavGraph::nearest(const Vec3& p) const {
  int best = -1;
  float best_d = std::numeric_limits<float>::infinity();
  for (int i = 0; i < size(); ++i) {
    const float d = (nodes_[i].position - p).squaredNorm();
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

int NavGraph::nearestAlongGraph(int from, const std::vector<std::string>& ids) const {
  int best = -1;
  for (const auto& id : ids) {
    const int v = index(id);
    if (best < 0 || distance(from, v) < distance(from, best)) best = v;
  }
  return best;
}

double NavGraph::meanEdgeLength() const {
  if (edges_.empty()) return 0.0;
  double s = 0.0;
  for (const auto& e : edges_) s += e.length;
  return s / double(edges_.size());
}

double NavGraph::meanDegree() const {
  return nodes_.empty() ? 0.0 : 2.0 * double(edges_.size()) / double(nodes_.size());
}

}  // namespace emnav::sim

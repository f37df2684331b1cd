// A plain Dijkstra over an edge list, written independently of NavGraph, so that tests can
// check NavGraph's shortest paths against it.
#pragma once

#include <cmath>
#include <functional>
#include <queue>
#include <tuple>
#include <utility>
#include <vector>

namespace emnav::test {

inline std::vector<double> dijkstra(int n, const std::vector<std::tuple<int, int, double>>& edges, int s) {
  std::vector<std::vector<std::pair<int, double>>> adj(static_cast<std::size_t>(n));
  for (auto [a, b, w] : edges) adj[a].push_back({b, w}), adj[b].push_back({a, w});
  std::vector<double> d(static_cast<std::size_t>(n), INFINITY);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  d[s] = 0;
  pq.push({0, s});
  while (!pq.empty()) {
    auto [du, u] = pq.top();
    pq.pop();
    if (du > d[u]) continue;
    for (auto [v, w] : adj[u])
      if (du + w < d[v]) d[v] = du + w, pq.push({d[v], v});
  }
  return d;
}

}  // namespace emnav::test

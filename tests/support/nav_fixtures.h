// Small nav-graph fixtures shared by the sim tests.
#pragma once

#include "sim/nav/connectivity.h"
#include "sim/nav/nav_graph.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace emnav::test {

// A viewpoint at (x, y, z) with its camera pose, as the connectivity reader makes them.
inline sim::NavNode testNode(const std::string& id, float x, float y, float z = 1.5f) {
  sim::NavNode n;
  n.id = id;
  n.position = sim::Vec3(x, y, z);
  n.pose = sim::cameraPose(n.position);
  return n;
}

// The plus-shaped graph of scan "house0" the agent's environment tests walk on:
//   C (0,4)
//   |
//   B (0,2) -- D (2,2)
//   |
//   A (0,0)
inline std::shared_ptr<const sim::NavGraph> plusGraph() {
  std::vector<sim::NavNode> nodes(4);
  const char* ids[4] = {"A", "B", "C", "D"};
  const float xy[4][2] = {{0, 0}, {0, 2}, {0, 4}, {2, 2}};
  for (int i = 0; i < 4; ++i) {
    nodes[i].id = ids[i];
    nodes[i].position = sim::Vec3(xy[i][0], xy[i][1], 1.5f);
  }
  return std::make_shared<const sim::NavGraph>("house0", nodes,
                                               std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {1, 3}});
}

}  // namespace emnav::test

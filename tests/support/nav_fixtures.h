// Small nav-graph fixtures shared by the sim tests.
#pragma once

#include "sim/connectivity.h"
#include "sim/nav_graph.h"

#include <string>

namespace emnav::test {

// A viewpoint at (x, y, z) with its camera pose, as the connectivity reader makes them.
inline sim::NavNode testNode(const std::string& id, float x, float y, float z = 1.5f) {
  sim::NavNode n;
  n.id = id;
  n.position = sim::Vec3(x, y, z);
  n.pose = sim::cameraPose(n.position);
  return n;
}

}  // namespace emnav::test

// A navigation graph (R2R / MatterSim style): viewpoints joined where the agent can walk
// straight between them. Immutable once built; share it as NavGraphPtr across threads.
//
// Edge lengths are 3D euclidean distances between the camera positions (pose translations),
// as the official R2R code (`load_nav_graphs`) does, so geodesic distances computed here equal
// the ones R2R's evaluation uses. All-pairs shortest paths are computed once at construction
// (Dijkstra from every node): distance(a, b) and nextHop(a, b) are O(1) lookups.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace emnav::sim {

using Vec3 = Eigen::Vector3f;

struct NavNode {
  std::string id;                                      // Matterport image_id, or emnav's generated id
  Vec3 position = Vec3::Zero();                        // camera position, world frame (z up, metres)
  Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();  // camera-to-world, as in the connectivity file
  float height = 1.5f;                                 // camera height above the floor ("height" field)
  bool included = true;                                // Matterport's "included"
  int floor = -1;                                      // floor level, -1 when unknown (Matterport graphs)
  int room = -1;                                       // index into the scene's regions, -1 when unknown
  Vec3 floorPoint() const { return position - Vec3(0.0f, 0.0f, height); }
};

struct NavEdge {
  int a = 0, b = 0;  // a < b
  float length = 0.0f;
};

struct Neighbor {
  int node = 0;
  float length = 0.0f;
};

constexpr float kUnreachable = std::numeric_limits<float>::infinity();

// Heading (clockwise from +y towards +x, in [0, 2pi)) and elevation (positive up) of the
// direction from -> to, MatterSim's convention: heading = atan2(dx, dy).
float headingTo(const Vec3& from, const Vec3& to);
float elevationTo(const Vec3& from, const Vec3& to);
// Wraps an angle to (-pi, pi].
float wrapAngle(float a);

class NavGraph {
 public:
  // Edges are (index, index) pairs; duplicates and both directions are merged, self loops
  // dropped. Throws emnav::Error for an out-of-range index or a duplicate node id.
  NavGraph(std::string scan, std::vector<NavNode> nodes, const std::vector<std::pair<int, int>>& edges);

  const std::string& scan() const { return scan_; }
  int size() const { return int(nodes_.size()); }
  const std::vector<NavNode>& nodes() const { return nodes_; }
  const NavNode& node(int i) const { return nodes_[std::size_t(i)]; }
  const std::vector<NavEdge>& edges() const { return edges_; }
  // Neighbours of node i, sorted by node index.
  const std::vector<Neighbor>& neighbors(int i) const { return adjacency_[std::size_t(i)]; }
  bool adjacent(int a, int b) const;

  // Index of a viewpoint id; index() throws emnav::Error("scan: unknown viewpoint 'id'").
  int index(const std::string& id) const;
  int find(const std::string& id) const;  // -1 when absent
  bool contains(const std::string& id) const { return find(id) >= 0; }

  // Geodesic (shortest-path) distance in metres; kUnreachable when in different components.
  float distance(int a, int b) const { return dist_[std::size_t(a) * nodes_.size() + std::size_t(b)]; }
  float distance(const std::string& a, const std::string& b) const { return distance(index(a), index(b)); }
  // The first node after a on a shortest path to b; a when a == b, -1 when unreachable.
  int nextHop(int a, int b) const { return next_[std::size_t(a) * nodes_.size() + std::size_t(b)]; }
  // Shortest path a..b inclusive (node indices / ids); empty when unreachable.
  std::vector<int> shortestPath(int a, int b) const;
  std::vector<std::string> shortestPath(const std::string& a, const std::string& b) const;
  // Length of a path given as node indices (sum of euclidean steps; consecutive nodes need
  // not be adjacent).
  float pathLength(const std::vector<int>& path) const;

  float heading(int a, int b) const { return headingTo(nodes_[a].position, nodes_[b].position); }
  float elevation(int a, int b) const { return elevationTo(nodes_[a].position, nodes_[b].position); }
  float euclidean(int a, int b) const { return (nodes_[a].position - nodes_[b].position).norm(); }

  // Connected components: component(i) in [0, componentCount()), numbered by smallest node.
  int component(int i) const { return component_[std::size_t(i)]; }
  int componentCount() const { return components_; }
  // The node nearest a point (euclidean, camera positions); -1 for an empty graph.
  int nearest(const Vec3& p) const;
  // Of the viewpoints `ids`, the one nearest `from` along the graph (the first on ties);
  // -1 for an empty list. A goal region's entry point (NDH's end_panos).
  int nearestAlongGraph(int from, const std::vector<std::string>& ids) const;

  double meanEdgeLength() const;
  double meanDegree() const;

 private:
  void computeShortestPaths();

  std::string scan_;
  std::vector<NavNode> nodes_;
  std::vector<NavEdge> edges_;
  std::vector<std::vector<Neighbor>> adjacency_;
  std::unordered_map<std::string, int> index_;
  std::vector<float> dist_;         // n x n
  std::vector<std::int32_t> next_;  // n x n
  std::vector<int> component_;
  int components_ = 0;
};

using NavGraphPtr = std::shared_ptr<const NavGraph>;

}  // namespace emnav::sim

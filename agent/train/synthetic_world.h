// A tiny synthetic world for tests and benchmarks, no renderer needed: each house is a grid
// graph whose nodes have random view features; instructions spell the route ("walk north then
// east then stop"), NDH dialogs wrap it in chatter. Candidate order is shuffled per node so
// only the candidates' orientation features tell the directions apart.
#pragma once

#include "agent/formats/env_interface.h"
#include "agent/formats/trajectory.h"
#include "agent/formats/vocabulary.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace emnav::agent {

struct SyntheticWorldConfig {
  int houses = 2;
  int grid = 4;                      // grid x grid nodes per house
  int feature_dim = 20;              // including the 4 orientation values
  int min_route = 2, max_route = 4;  // moves per route
  int episodes_per_house = 64;
  double ndh_fraction = 0.5;
  // Pad instructions with chatter in front of the route to these lengths (0 = natural length):
  // benchmarks use R2R-like 30 tokens for VLN and CVDN-like 80 for NDH.
  int vln_length = 0, ndh_length = 0;
  std::uint64_t seed = 7;
};

class SyntheticWorld : public std::enable_shared_from_this<SyntheticWorld> {
 public:
  static std::shared_ptr<const SyntheticWorld> create(const SyntheticWorldConfig& config);
  const SyntheticWorldConfig& config() const { return config_; }
  const Vocabulary& vocabulary() const { return vocab_; }
  const std::vector<Episode>& episodes() const { return episodes_; }
  std::unique_ptr<Environment> makeEnvironment() const;
  // Stopped at the goal node.
  bool succeeded(const Trajectory& t) const;
  // Success rate of a uniformly random policy over navigable candidates (stop included),
  // capped at max_steps, over `repeats` passes of every episode.
  double randomSuccessRate(int max_steps, int repeats, std::uint64_t seed) const;

  struct Route {
    int house, start, goal;
    std::vector<int> nodes;  // start ... goal
  };
  const Route& route(std::int64_t key) const { return routes_[key]; }
  int neighbour(int node, int dir) const;  // dir 0 N, 1 E, 2 S, 3 W; -1 when off the grid
  const float* views(int house, int node) const;

  explicit SyntheticWorld(const SyntheticWorldConfig& config);  // use create()

 private:
  SyntheticWorldConfig config_;
  Vocabulary vocab_;
  std::vector<Episode> episodes_;
  std::vector<Route> routes_;
  std::vector<std::shared_ptr<const std::vector<float>>> features_;  // [house * nodes] -> [36 * F]
};

}  // namespace emnav::agent

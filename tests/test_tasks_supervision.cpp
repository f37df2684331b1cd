// NDH supervision to the goal room (sim::useGoalRoomPaths) on the plus-shaped graph:
//   C (0,4)
//   |
//   B (0,2) -- D (2,2)
//   |
//   A (0,0)
#include "assets/core/error.h"
#include "sim/tasks/task.h"
#include "support/nav_fixtures.h"

#include <gtest/gtest.h>

using namespace emnav;
using Path = std::vector<std::string>;

namespace {

sim::Task ndh(const Path& player, const Path& region) {
  sim::Task t;
  t.kind = sim::TaskKind::kNDH;
  t.id = "7";
  t.scan = "house0";
  t.start = "A";
  t.planner_path = {"A", "B"};
  t.path = t.planner_path;
  t.player_path = player;
  t.goal_region = region;
  return t;
}

}  // namespace

TEST(TasksSupervision, GoalRoomPathsPreferThePlayerThenTheShortestWay) {
  const sim::GraphMap graphs = {{"house0", test::plusGraph()}};
  std::vector<sim::Task> tasks = {
      ndh({"A", "B", "D"}, {"C", "D"}),  // the navigator reached the goal room: its path
      ndh({"A", "B", "D"}, {"C"}),       // it did not: the shortest way to the room
      ndh({"A", "C"}, {"C"}),            // a player path with a gap is no walk: shortest way
      ndh({"A", "B"}, {"D", "C"}),       // nearest region node wins (D and C tie: the first)
  };
  sim::Task vln;
  vln.kind = sim::TaskKind::kVLN, vln.scan = "house0", vln.start = "A", vln.path = {"A", "B", "C"};
  vln.goal_region = {"C"};
  tasks.push_back(vln);
  tasks[3].player_path = {"A"};
  sim::useGoalRoomPaths(tasks, graphs);
  EXPECT_EQ(tasks[0].path, (Path{"A", "B", "D"}));
  EXPECT_EQ(tasks[1].path, (Path{"A", "B", "C"}));
  EXPECT_EQ(tasks[2].path, (Path{"A", "B", "C"}));
  EXPECT_EQ(tasks[3].path, (Path{"A", "B", "D"}));
  EXPECT_EQ(tasks[4].path, (Path{"A", "B", "C"}));
  // The planner segment is kept for evaluation.
  EXPECT_EQ(tasks[1].planner_path, (Path{"A", "B"}));

  std::vector<sim::Task> unknown = {ndh({"A"}, {"C"})};
  unknown[0].scan = "house9";
  EXPECT_THROW(sim::useGoalRoomPaths(unknown, graphs), Error);
}

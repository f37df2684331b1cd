// R2R / NDH / prediction readers: round trips, and errors that name file, entry and field.
#include "assets/core/error.h"
#include "sim/eval/metrics_eval.h"
#include "sim/nav/nav_graph.h"
#include "sim/tasks/task.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace emnav;
using namespace emnav::sim;
using nlohmann::json;

namespace {

json r2rEntry() {
  return json::parse(R"({"distance": 4.0, "scan": "toy", "path_id": 7, "path": ["a", "b", "c"],
                          "heading": 1.5, "instructions": ["go", "walk", "move"]})");
}

json ndhEntry() {
  return json::parse(R"({"inst_idx": 3, "scan": "toy", "target": "plant", "game_idx": 1,
    "dialog_history": [{"nav_idx": 0, "role": "navigator", "message": "where?"},
                       {"nav_idx": 0, "role": "oracle", "message": "go ahead"}],
    "nav_history": ["a"], "planner_path": ["a", "b"], "player_path": ["a", "b", "c"],
    "start_pano": {"heading": 0.5, "elevation": 17.5, "pano": "a"}, "end_panos": ["c"]})");
}

// The message of the emnav::Error that f throws ("" if none).
template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// a - b - c on a line, 2 m apart, and d joined to a only.
GraphMap toyGraphs() {
  std::vector<NavNode> nodes(4);
  const char* ids[] = {"a", "b", "c", "d"};
  const float xs[] = {0, 2, 4, -2};
  for (int i = 0; i < 4; ++i) {
    nodes[i].id = ids[i];
    nodes[i].position = Vec3(xs[i], 0, 1.5f);
  }
  GraphMap g;
  g["toy"] = std::make_shared<const NavGraph>("toy", nodes, std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {0, 3}});
  return g;
}

}  // namespace

TEST(TaskReaders, R2RRoundTripKeepsEveryField) {
  json doc = json::array({r2rEntry()});
  doc[0]["label"] = 1;
  const auto entries = parseR2R(doc, "x.json");
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0].path_id, 7);
  EXPECT_EQ(entries[0].path.size(), 3u);
  EXPECT_DOUBLE_EQ(*entries[0].distance, 4.0);
  EXPECT_EQ(r2rToJson(entries[0]), doc[0]);
  const auto tasks = tasksFromR2R(entries);
  ASSERT_EQ(tasks.size(), 3u);
  EXPECT_EQ(tasks[2].id, "7_2");
  EXPECT_EQ(tasks[2].instruction, "move");
  EXPECT_EQ(tasks[2].goal_region, std::vector<std::string>{"c"});
}

TEST(TaskReaders, R2RErrorsNameFileEntryAndField) {
  json doc = json::array({r2rEntry(), r2rEntry()});
  doc[1]["path_id"] = 8;
  doc[1].erase("scan");
  EXPECT_EQ(errorOf([&] { parseR2R(doc, "R2R_x.json"); }), "R2R_x.json: entry 1: field 'scan': missing");
  doc[1]["scan"] = 5;
  EXPECT_EQ(errorOf([&] { parseR2R(doc, "R2R_x.json"); }),
            "R2R_x.json: entry 1: field 'scan': expected a string, got integer");
  doc[1]["scan"] = "toy";
  doc[1]["path"] = json::array({"a", 3});
  EXPECT_EQ(errorOf([&] { parseR2R(doc, "R2R_x.json"); }),
            "R2R_x.json: entry 1: field 'path': element 1: expected a string, got integer");
  doc[1]["path"] = json::array();
  EXPECT_NE(errorOf([&] { parseR2R(doc, "R2R_x.json"); }).find("entry 1: field 'path': empty"), std::string::npos);
  doc[1]["path"] = json::array({"a"});
  doc[1]["heading"] = "north";
  EXPECT_EQ(errorOf([&] { parseR2R(doc, "R2R_x.json"); }),
            "R2R_x.json: entry 1: field 'heading': expected a number, got string");
  doc[1]["heading"] = 0.0;
  doc[1]["path_id"] = 7;
  EXPECT_EQ(errorOf([&] { parseR2R(doc, "R2R_x.json"); }), "R2R_x.json: entry 1: field 'path_id': repeats path_id 7");
  EXPECT_EQ(errorOf([&] { parseR2R(json::object(), "R2R_x.json"); }),
            "R2R_x.json: expected a JSON list of entries, got object");
  EXPECT_EQ(errorOf([&] { parseR2R(json::array({1}), "R2R_x.json"); }),
            "R2R_x.json: entry 0: expected an object, got integer");
}

TEST(TaskReaders, NdhRoundTripAndTask) {
  const json doc = json::array({ndhEntry()});
  const auto entries = parseNdh(doc, "n.json");
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(ndhToJson(entries[0]), doc[0]);  // game_idx kept in extra
  const auto tasks = tasksFromNdh(entries);
  ASSERT_EQ(tasks.size(), 1u);
  EXPECT_EQ(tasks[0].id, "3");
  EXPECT_EQ(tasks[0].kind, TaskKind::kNDH);
  EXPECT_EQ(tasks[0].path, (std::vector<std::string>{"a", "b"}));  // planner path by default
  EXPECT_EQ(tasks[0].instruction, "<TAR> plant <NAV> where? <ORA> go ahead");
  EXPECT_EQ(tasksFromNdh(entries, NdhPath::kPlayer)[0].path.size(), 3u);
  // Trusted: the player path passes the planner's goal b (index 1), so it is trusted.
  EXPECT_EQ(tasksFromNdh(entries, NdhPath::kTrusted)[0].path.size(), 3u);
}

TEST(TaskReaders, NdhErrorsNameNestedFields) {
  json doc = json::array({ndhEntry()});
  doc[0]["dialog_history"][1]["role"] = "robot";
  EXPECT_EQ(errorOf([&] { parseNdh(doc, "NDH_x.json"); }),
            "NDH_x.json: entry 0: field 'dialog_history[1].role': expected \"navigator\" or \"oracle\", got \"robot\"");
  doc = json::array({ndhEntry()});
  doc[0]["start_pano"].erase("pano");
  EXPECT_EQ(errorOf([&] { parseNdh(doc, "NDH_x.json"); }), "NDH_x.json: entry 0: field 'start_pano.pano': missing");
  doc = json::array({ndhEntry()});
  doc[0]["end_panos"] = json::array();
  EXPECT_NE(errorOf([&] { parseNdh(doc, "NDH_x.json"); }).find("entry 0: field 'end_panos': empty"), std::string::npos);
  doc = json::array({ndhEntry()});
  doc[0]["inst_idx"] = 2.5;
  EXPECT_EQ(errorOf([&] { parseNdh(doc, "NDH_x.json"); }),
            "NDH_x.json: entry 0: field 'inst_idx': expected an integer, got number");
}

TEST(TaskReaders, ValidationNamesUnknownScansViewpointsAndGaps) {
  const GraphMap g = toyGraphs();
  TaskFile tf;
  tf.file = "R2R_x.json";
  tf.r2r = parseR2R(json::array({r2rEntry()}), tf.file);
  EXPECT_NO_THROW(validateTaskFile(tf, g));
  tf.r2r[0].path = {"a", "c"};
  EXPECT_EQ(
      errorOf([&] { validateTaskFile(tf, g); }),
      "R2R_x.json: entry 0: field 'path': viewpoints 0 ('a') and 1 ('c') are not adjacent in the graph of scan toy");
  EXPECT_NO_THROW(validateTaskFile(tf, g, /*check_edges=*/false));
  tf.r2r[0].path = {"a", "zz"};
  EXPECT_EQ(errorOf([&] { validateTaskFile(tf, g); }),
            "R2R_x.json: entry 0: field 'path': viewpoint 'zz' is not in the graph of scan toy");
  tf.r2r[0].scan = "other";
  EXPECT_EQ(errorOf([&] { validateTaskFile(tf, g); }), "R2R_x.json: entry 0: field 'scan': no graph for scan 'other'");

  TaskFile nf;
  nf.file = "NDH_x.json";
  nf.ndh = parseNdh(json::array({ndhEntry()}), nf.file);
  EXPECT_NO_THROW(validateTaskFile(nf, g));
  nf.ndh[0].end_panos = {"c", "q"};
  EXPECT_EQ(errorOf([&] { validateTaskFile(nf, g); }),
            "NDH_x.json: entry 0: field 'end_panos': viewpoint 'q' is not in the graph of scan toy");
}

TEST(TaskReaders, PredictionsAndTheirErrors) {
  const GraphMap g = toyGraphs();
  const auto tasks = tasksFromR2R(parseR2R(json::array({r2rEntry()}), "R2R_x.json"));
  json preds = json::array();
  for (int k = 0; k < 3; ++k)
    preds.push_back({{"instr_id", "7_" + std::to_string(k)},
                     {"trajectory", json::array({json::array({"a", 0.0, 0.0}), json::array({"b", 1.57, 0.0})})}});
  // Two steps of 2 m along a - b - c: final b, 2 m from the goal c -> success, SPL 4/max(2,4) = 1.
  EvalReport r = evaluatePredictions(tasks, g, parsePredictions(preds, "p.json"), "p.json");
  EXPECT_EQ(r.mean.episodes, 3);
  EXPECT_DOUBLE_EQ(r.mean.sr, 1.0);
  EXPECT_NEAR(r.mean.ne, 2.0, 1e-6);
  EXPECT_NEAR(r.mean.pl, 2.0, 1e-6);

  json bad = preds;
  bad[1]["instr_id"] = "9_0";
  EXPECT_EQ(errorOf([&] { evaluatePredictions(tasks, g, parsePredictions(bad, "p.json"), "p.json"); }),
            "p.json: entry 1: field 'instr_id': no episode '9_0' in the tasks");
  bad = preds;
  bad[2]["trajectory"][1][0] = "nowhere";
  EXPECT_EQ(errorOf([&] { evaluatePredictions(tasks, g, parsePredictions(bad, "p.json"), "p.json"); }),
            "p.json: entry 2 ('7_2'): field 'trajectory[1]': viewpoint 'nowhere' is not in the graph of scan toy");
  bad = preds;
  bad[0]["trajectory"][0][0] = "b";
  EXPECT_NE(errorOf([&] {
              evaluatePredictions(tasks, g, parsePredictions(bad, "p.json"), "p.json");
            }).find("field 'trajectory[0]': starts at 'b', not at the episode's start 'a'"),
            std::string::npos);
  bad = preds;
  bad.erase(1);
  EXPECT_EQ(errorOf([&] { evaluatePredictions(tasks, g, parsePredictions(bad, "p.json"), "p.json"); }),
            "p.json: no prediction for episode '7_1' (1 episodes missing)");
  EXPECT_EQ(evaluatePredictions(tasks, g, parsePredictions(bad, "p.json"), "p.json", {}, true).missing, 1);
  bad = preds;
  bad[0]["trajectory"][1] = json::array({"b", 1.0});
  EXPECT_EQ(errorOf([&] { parsePredictions(bad, "p.json"); }),
            "p.json: entry 0: field 'trajectory[1]': expected [viewpoint (string), heading (number), elevation "
            "(number)], got [\"b\",1.0]");
  bad = preds;
  bad[2]["instr_id"] = "7_0";
  EXPECT_EQ(errorOf([&] { parsePredictions(bad, "p.json"); }), "p.json: entry 2: field 'instr_id': repeats id '7_0'");
  // CVDN's integer inst_idx key.
  const auto ndh = parsePredictions(json::parse(R"([{"inst_idx": 3, "trajectory": [["a", 0, 0]]}])"), "n.json");
  EXPECT_EQ(ndh[0].instr_id, "3");
  EXPECT_EQ(predictionsToJson(ndh, TaskKind::kNDH)[0]["inst_idx"], 3);
}

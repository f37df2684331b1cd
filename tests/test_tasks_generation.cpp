// Generated VLN and NDH tasks on a few generated houses: formats, path validity, three
// different instructions, landmarks that really are in sight (re-rendered here at another
// resolution), CVDN-shaped dialogs, and the reference baselines.
#include "render/renderer.h"
#include "scenes/house_generator.h"
#include "sim/episodes/instruction_generator.h"
#include "sim/episodes/task_generator.h"
#include "sim/eval/baseline.h"
#include "sim/eval/metrics_eval.h"
#include "sim/nav/graph_builder.h"
#include "sim/tasks/task.h"
#include "sim/tasks/vocab.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

using namespace emnav;
using namespace emnav::sim;
namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The fixture's task settings: few episodes per house, a small vocabulary threshold.
TaskGenConfig fixtureConfig() {
  TaskGenConfig cfg;
  cfg.vln_per_house = 8;
  cfg.ndh_per_house = 2;
  cfg.min_vocab_count = 2;
  return cfg;
}

struct World {
  std::vector<TaskHouse> houses;
  GraphMap graphs;
  GeneratedTasks tasks;
};

// Three houses: train, val_unseen, test.
const World& world() {
  static const World w = [] {
    World w;
    const char* splits[] = {"train", "val_unseen", "test"};
    for (int i = 0; i < 3; ++i) {
      scenes::HouseParams p;
      p.seed = scenes::houseSeed(7, i);
      p.plan.min_rooms = 5;
      p.plan.max_rooms = 7;
      scenes::House house = scenes::generateHouse(p);
      TaskHouse h;
      h.scan = "house_" + std::to_string(i);
      h.split = splits[i];
      h.object_color = house.object_color;
      auto scene = std::make_shared<const assets::Scene>(std::move(house.scene));
      h.scene = scene;
      GraphBuilderConfig gc;
      gc.scan = h.scan;
      h.graph = std::make_shared<const NavGraph>(buildNavGraph(*scene, gc));
      computeVisibility(h);
      w.graphs[h.scan] = h.graph;
      w.houses.push_back(std::move(h));
    }
    w.tasks = generateTasks(w.houses, fixtureConfig());
    return w;
  }();
  return w;
}

const TaskHouse& houseOf(const std::string& scan) {
  for (const auto& h : world().houses)
    if (h.scan == scan) return h;
  throw std::runtime_error("no house " + scan);
}

// Checks one "landmarks" record against the house and the text it came from.
void checkLandmarks(const TaskHouse& h, const nlohmann::json& list, const std::string& text,
                    const std::vector<std::string>& path_nodes, int& checked) {
  for (const auto& l : list) {
    const int object = l["object"];
    const std::string vp = l["viewpoint"];
    const std::string phrase = l["phrase"];
    EXPECT_NE(lower(text).find(lower(phrase)), std::string::npos) << phrase << " | " << text;
    EXPECT_TRUE(std::find(path_nodes.begin(), path_nodes.end(), vp) != path_nodes.end()) << vp;
    EXPECT_EQ(l["category"].get<std::string>(), h.category(object));
    // "the [<colour> ]<category or a synonym of it>", with the colour the house gave the object.
    std::vector<std::string> names = categoryNames(h.category(object));
    names.push_back(h.category(object));
    bool matches = false;
    for (const auto& n : names)
      matches = matches || phrase == "the " + n || phrase == "the " + h.color(object) + " " + n;
    EXPECT_TRUE(matches) << phrase << " for a " << h.color(object) << " " << h.category(object);
    // Within sight: an independent render of the viewpoint's panorama shows the object.
    static std::map<std::string, std::unique_ptr<render::Renderer>> renderers;
    auto& r = renderers[h.scan];
    if (!r) r = render::makeRenderer(h.scene, {"embree", 0});
    static std::map<std::string, std::vector<std::pair<int, int>>> cache;  // viewpoint -> objects
    auto it = cache.find(h.scan + "/" + vp);
    if (it == cache.end())
      it =
          cache.emplace(h.scan + "/" + vp, renderVisibleObjects(*r, h.graph->node(h.graph->index(vp)).position, 64, 48))
              .first;
    const auto& seen = it->second;
    const bool visible = std::any_of(seen.begin(), seen.end(), [&](const auto& p) { return p.first == object; });
    EXPECT_TRUE(visible) << phrase << " (object " << object << ") not visible from " << vp;
    ++checked;
  }
}

}  // namespace

TEST(TasksGeneration, VlnPathsAreValidWithThreeDifferentInstructions) {
  const World& w = world();
  std::size_t paths = 0;
  for (const char* split : {"train", "val_seen", "val_unseen", "test"}) {
    const auto& s = w.tasks.splits.at(split);
    EXPECT_GT(s.r2r.size(), 0u) << split;
    TaskFile tf;
    tf.file = split;
    tf.r2r = s.r2r;
    EXPECT_NO_THROW(validateTaskFile(tf, w.graphs)) << split;
    for (const auto& e : s.r2r) {
      const NavGraph& g = *w.graphs.at(e.scan);
      ASSERT_GE(e.path.size(), 5u);
      ASSERT_LE(e.path.size(), 7u);
      EXPECT_GE(*e.distance, 5.0 - 0.01);
      EXPECT_LE(*e.distance, 20.0 + 0.01);
      // It is the shortest path between its ends.
      EXPECT_NEAR(g.distance(e.path.front(), e.path.back()), *e.distance, 0.01);
      ASSERT_EQ(e.instructions.size(), 3u);
      EXPECT_EQ(std::set<std::string>(e.instructions.begin(), e.instructions.end()).size(), 3u) << e.instructions[0];
      for (const auto& i : e.instructions) EXPECT_GE(countWords(i), 4) << i;
      ++paths;
    }
  }
  // val_seen paths are new: no start-goal pair of train is reused.
  std::set<std::pair<std::string, std::string>> train;
  for (const auto& e : w.tasks.splits.at("train").r2r) train.insert({e.path.front(), e.path.back()});
  for (const auto& e : w.tasks.splits.at("val_seen").r2r) EXPECT_FALSE(train.count({e.path.front(), e.path.back()}));
  EXPECT_GT(paths, 10u);
}

TEST(TasksGeneration, EveryNamedLandmarkIsVisibleFromThePath) {
  const World& w = world();
  int checked = 0;
  for (const auto& [split, s] : w.tasks.splits) {
    for (const auto& e : s.r2r) {
      const auto& lm = e.extra.at("landmarks");
      ASSERT_EQ(lm.size(), 3u);
      for (std::size_t k = 0; k < 3; ++k) checkLandmarks(houseOf(e.scan), lm[k], e.instructions[k], e.path, checked);
    }
    for (const auto& e : s.ndh) {
      std::vector<std::string> nodes = e.planner_path;
      nodes.insert(nodes.end(), e.end_panos.begin(), e.end_panos.end());
      checkLandmarks(houseOf(e.scan), e.extra.at("landmarks"), e.dialog_history.back().message, nodes, checked);
    }
  }
  EXPECT_GT(checked, 20);
}

TEST(TasksGeneration, NdhInstancesFollowCvdnShape) {
  const World& w = world();
  std::map<long long, std::vector<const NdhEntry*>> games;
  for (const auto& [split, s] : w.tasks.splits) {
    TaskFile tf;
    tf.file = split;
    tf.ndh = s.ndh;
    EXPECT_NO_THROW(validateTaskFile(tf, w.graphs)) << split;
    for (const auto& e : s.ndh) games[e.extra.at("game_idx").get<long long>()].push_back(&e);
  }
  ASSERT_GT(games.size(), 3u);
  int long_answers_reaching = 0;  // planner paths of 4-5 edges into the goal room
  for (const auto& [game, inst] : games) {
    const TaskHouse& h = houseOf(inst.front()->scan);
    const NavGraph& g = *h.graph;
    for (std::size_t i = 0; i < inst.size(); ++i) {
      const NdhEntry& e = *inst[i];
      EXPECT_EQ(e.dialog_history.size(), 2 * (i + 1));  // Q1 A1 ... Qi Ai
      EXPECT_EQ(e.dialog_history.front().role, "navigator");
      EXPECT_EQ(e.dialog_history.back().role, "oracle");
      EXPECT_EQ(e.start_pano.pano, e.planner_path.front());
      EXPECT_EQ(e.player_path.front(), e.planner_path.front());
      EXPECT_EQ(e.nav_history.back(), e.planner_path.front());
      EXPECT_LE(e.planner_path.size(), 6u);
      // The planner path is a prefix of a shortest path towards the goal room.
      std::vector<int> p;
      for (const auto& v : e.planner_path) p.push_back(g.index(v));
      float to_goal = kUnreachable;
      for (const auto& v : e.end_panos) to_goal = std::min(to_goal, g.distance(p.front(), g.index(v)));
      float to_goal_end = kUnreachable;
      for (const auto& v : e.end_panos) to_goal_end = std::min(to_goal_end, g.distance(p.back(), g.index(v)));
      EXPECT_NEAR(to_goal - to_goal_end, geodesicPathLength(g, p), 1e-3);
      if (i > 0) {
        EXPECT_EQ(inst[i - 1]->player_path.back(), e.player_path.front());
        // The answer describes the whole planner path: when that path ends in the goal room,
        // however long it is, the answer says the target is there.
        const bool reaches =
            std::find(e.end_panos.begin(), e.end_panos.end(), e.planner_path.back()) != e.end_panos.end();
        if (reaches) {
          EXPECT_NE(e.dialog_history.back().message.find(e.target), std::string::npos)
              << e.dialog_history.back().message;
          long_answers_reaching += e.planner_path.size() > 4;
        }
      }
      // end_panos are exactly the nodes of the room holding the target category.
      const int room = h.node_room[std::size_t(g.index(e.end_panos.front()))];
      std::size_t reachable = 0;
      for (int v : h.roomNodes(room)) reachable += g.distance(p.front(), v) != kUnreachable;
      EXPECT_EQ(e.end_panos.size(), reachable);
      bool has_target = false;
      for (const auto& o : h.scene->objects)
        has_target = has_target || (o.region == room && h.scene->categories[std::size_t(o.category)] == e.target);
      EXPECT_TRUE(has_target) << e.target;
    }
    // The game ends in the goal room.
    const auto& last = *inst.back();
    EXPECT_TRUE(std::find(last.end_panos.begin(), last.end_panos.end(), last.player_path.back()) !=
                last.end_panos.end());
  }
  EXPECT_GE(long_answers_reaching, 3);
}

// Calls visit(house, grammar, graph, v, edge) for every edge v -> edge.node of every fixture
// house's nav graph.
template <class Visit>
void forEachEdge(Visit&& visit) {
  for (const auto& h : world().houses) {
    const InstructionGrammar grammar(h);
    const NavGraph& g = *h.graph;
    for (int v = 0; v < g.size(); ++v)
      for (const auto& edge : g.neighbors(v)) visit(h, grammar, g, v, edge);
  }
}

// The oracle and the instructions say which way when two neighbours read the same ("turn
// left" with two doors on the left): the room only that step enters, or the one to take
// counted from the left after the turn; nothing when the step is the only one that way.
TEST(TasksGeneration, WhichWayTellsApartStepsThatReadTheSame) {
  std::mt19937_64 rng(3);
  int ambiguous = 0, by_room = 0, by_side = 0;
  forEachEdge([&](const TaskHouse& h, const InstructionGrammar& grammar, const NavGraph& g, int v, const auto& step) {
    for (int f = 0; f < 8; ++f) {
      const double facing = f * M_PI / 4;
      const Turn t = classifyTurn(wrapAngle(float(g.heading(v, step.node) - facing)));
      std::vector<int> same;  // the other neighbours with the same turn words
      for (const auto& o : g.neighbors(v))
        if (o.node != step.node && classifyTurn(wrapAngle(float(g.heading(v, o.node) - facing))) == t)
          same.push_back(o.node);
      bool names_room = true;
      const std::string way = grammar.whichWay(v, step.node, facing, rng, &names_room);
      if (!same.empty()) {
        ASSERT_FALSE(way.empty()) << h.scan << " node " << v;
        ++ambiguous;
      }
      if (way.empty()) {
        EXPECT_FALSE(names_room);
        continue;
      }
      if (names_room) {
        ++by_room;
        for (int o : same) EXPECT_NE(h.node_room[std::size_t(o)], h.node_room[std::size_t(step.node)]) << way;
        std::vector<std::string> names = roomNames(h.roomLabel(step.node));
        names.push_back(h.roomLabel(step.node));
        bool said = false;
        for (const auto& n : names) said = said || way.find(" the " + n) != std::string::npos;
        EXPECT_TRUE(said) << way << " for a step into the " << h.roomLabel(step.node);
        continue;
      }
      ++by_side;
      // Left and right as seen after the turn (behind you they swap).
      auto seen = [&](int n) {
        const double d = wrapAngle(float(g.heading(v, n) - facing));
        return t == Turn::kAround ? double(wrapAngle(float(d - M_PI))) : d;
      };
      const bool left = way.find("left") != std::string::npos, right = way.find("right") != std::string::npos;
      const bool middle = way.find("middle") != std::string::npos;
      ASSERT_EQ(int(left) + int(right) + int(middle), 1) << way;
      for (int o : same) {
        if (left) {
          EXPECT_LT(seen(step.node), seen(o)) << way;
        }
        if (right) {
          EXPECT_GT(seen(step.node), seen(o)) << way;
        }
      }
    }
  });
  std::printf("which way: %d ambiguous steps, %d told by room, %d by side\n", ambiguous, by_room, by_side);
  EXPECT_GT(ambiguous, 50);
  EXPECT_GT(by_room, 5);
  EXPECT_GT(by_side, 20);
}

// A step that is not the straightest way on is always said: after a straight first step, a
// slight turn where another neighbour lies straighter gets its side ("bear right") in every
// style, where before it was left unsaid two times in three and no listener could follow it.
TEST(TasksGeneration, StepsThatDoNotGoOnGetTurnWords) {
  std::mt19937_64 rng(5);
  int checked = 0, sharp_turns = 0, sharp_back = 0;
  forEachEdge([&](const TaskHouse& h, const InstructionGrammar& grammar, const NavGraph& g, int v, const auto& from) {
    const double facing = g.heading(from.node, v);
    int going_on = 0;
    for (const auto& step : g.neighbors(v)) {
      if (!grammar.goesOn(v, step.node, facing)) continue;
      ++going_on;  // then it is the straightest, by 15 degrees
      for (const auto& o : g.neighbors(v))
        if (o.node != step.node) {
          EXPECT_GT(std::abs(wrapAngle(float(g.heading(v, o.node) - facing))),
                    std::abs(wrapAngle(float(g.heading(v, step.node) - facing))) + 0.26);
        }
    }
    EXPECT_LE(going_on, 1);
    // A sharp turn back is told apart from the other ways back, not from where one came.
    for (const auto& step : g.neighbors(v)) {
      const double d = wrapAngle(float(g.heading(v, step.node) - facing));
      if (step.node == from.node || classifyTurn(d) != Turn::kAround) continue;
      bool same = false;
      for (const auto& o : g.neighbors(v)) {
        const double od = wrapAngle(float(g.heading(v, o.node) - facing));
        same = same || (o.node != step.node && o.node != from.node && classifyTurn(od) == Turn::kAround) ||
               (o.node != step.node && std::abs(wrapAngle(float(od - d))) < 30 * M_PI / 180);
      }
      EXPECT_EQ(grammar.whichWay(v, step.node, facing, rng, nullptr, from.node).empty(), !same) << h.scan;
      sharp_back += !same;
      ++sharp_turns;
    }
    for (const auto& step : g.neighbors(v)) {
      const Turn t = classifyTurn(wrapAngle(float(g.heading(v, step.node) - facing)));
      if (step.node == from.node || grammar.goesOn(v, step.node, facing) ||
          (t != Turn::kSlightLeft && t != Turn::kSlightRight))
        continue;
      const std::string side = t == Turn::kSlightLeft ? "left" : "right";
      for (int style = 0; style < 3; ++style) {
        const std::string text = grammar.instruction({from.node, v, step.node}, facing, style, rng).text;
        EXPECT_NE(text.find(side), std::string::npos) << h.scan << ": " << text;
        ++checked;
      }
    }
  });
  std::printf("slight turns off the straightest way: %d instructions; %d of %d sharp turns said plainly\n", checked,
              sharp_back, sharp_turns);
  EXPECT_GT(checked, 30);
  EXPECT_GT(sharp_turns, 10);
  EXPECT_GE(sharp_back, 1);
}

// A house's episodes are seeded by its scan name: generated alone, the val_unseen house gets
// the same paths, dialogs and words as among the three (adding train houses to a set used to
// change every episode of the houses after them).
TEST(TasksGeneration, AHousesEpisodesDoNotDependOnTheOtherHouses) {
  const World& w = world();
  const GeneratedTasks alone = generateTasks({w.houses[1]}, fixtureConfig());
  const auto& a = alone.splits.at("val_unseen");
  const auto& b = w.tasks.splits.at("val_unseen");
  ASSERT_EQ(a.r2r.size(), b.r2r.size());
  ASSERT_GT(a.r2r.size(), 0u);
  for (std::size_t i = 0; i < a.r2r.size(); ++i) {
    EXPECT_EQ(a.r2r[i].path, b.r2r[i].path);
    EXPECT_EQ(a.r2r[i].heading, b.r2r[i].heading);
    EXPECT_EQ(a.r2r[i].instructions, b.r2r[i].instructions);
  }
  ASSERT_EQ(a.ndh.size(), b.ndh.size());
  ASSERT_GT(a.ndh.size(), 0u);
  for (std::size_t i = 0; i < a.ndh.size(); ++i) {
    EXPECT_EQ(a.ndh[i].planner_path, b.ndh[i].planner_path);
    EXPECT_EQ(a.ndh[i].player_path, b.ndh[i].player_path);
    EXPECT_EQ(a.ndh[i].dialog_history.back().message, b.ndh[i].dialog_history.back().message);
  }
}

// The terse oracle (`--terse-oracle`) says only the steps the navigator heeds. The games are
// the same (the words have their own random generator), and the answers are shorter.
TEST(TasksGeneration, TerseOracleKeepsTheGamesAndShortensTheAnswers) {
  const World& w = world();
  TaskGenConfig cfg = fixtureConfig();
  cfg.dialog.terse_oracle = true;
  const GeneratedTasks terse = generateTasks(w.houses, cfg);
  int shorter = 0, longer = 0;
  std::size_t chars_terse = 0, chars = 0;
  for (const char* split : {"train", "val_seen", "val_unseen", "test"}) {
    const auto& a = terse.splits.at(split).ndh;
    const auto& b = w.tasks.splits.at(split).ndh;
    ASSERT_EQ(a.size(), b.size()) << split;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].planner_path, b[i].planner_path);
      EXPECT_EQ(a[i].player_path, b[i].player_path);
      const std::size_t ta = a[i].dialog_history.back().message.size(), tb = b[i].dialog_history.back().message.size();
      shorter += ta < tb;
      longer += ta > tb;
      chars_terse += ta, chars += tb;
    }
  }
  std::printf("terse oracle: %d answers shorter, %d longer, %zu characters of %zu\n", shorter, longer, chars_terse,
              chars);
  // Most answers shorter (a terse answer can come out longer: its words are drawn apart), and
  // the answers as a whole clearly so.
  EXPECT_GT(shorter, 5);
  EXPECT_GT(shorter, 3 * longer);
  EXPECT_LT(double(chars_terse), 0.85 * double(chars));
}

TEST(TasksGeneration, BaselinesOnGeneratedValUnseen) {
  const World& w = world();
  const auto& vu = w.tasks.splits.at("val_unseen");
  const auto vln = tasksFromR2R(vu.r2r);
  const auto ndh = tasksFromNdh(vu.ndh);
  ASSERT_FALSE(vln.empty());
  ASSERT_FALSE(ndh.empty());
  auto score = [&](Baseline b, const std::vector<Task>& t) {
    return evaluatePredictions(t, w.graphs, runBaseline(b, t, w.graphs), "baseline").mean;
  };
  const MetricsSummary sv = score(Baseline::kShortest, vln), xv = score(Baseline::kStop, vln),
                       rv = score(Baseline::kRandom, vln);
  EXPECT_DOUBLE_EQ(sv.sr, 1.0);
  EXPECT_NEAR(sv.spl, 1.0, 1e-6);
  EXPECT_DOUBLE_EQ(xv.sr, 0.0);  // every path is >= 5 m long
  EXPECT_LT(rv.sr, 0.8);
  const MetricsSummary sn = score(Baseline::kShortest, ndh), xn = score(Baseline::kStop, ndh);
  EXPECT_GT(sn.progress, 3.0);
  EXPECT_NEAR(xn.progress, 0.0, 1e-9);
  // The reference agent walks each episode's own path: VLN's are shortest paths; NDH's is the
  // oracle's planner path, at most 5 edges, so it ends where that path ends and makes less
  // progress than the shortest agent where the goal lies further.
  EXPECT_DOUBLE_EQ(score(Baseline::kReference, vln).sr, 1.0);
  const auto ref = runBaseline(Baseline::kReference, ndh, w.graphs);
  for (std::size_t i = 0; i < ndh.size(); ++i) ASSERT_EQ(ref[i].trajectory.back().viewpoint, ndh[i].path.back());
  const MetricsSummary fn = score(Baseline::kReference, ndh);
  EXPECT_GT(fn.progress, 0.5 * sn.progress);
  EXPECT_LT(fn.progress, sn.progress) << "the planner path stops short of some goals";
  std::printf("val_unseen VLN: shortest SR %.3f SPL %.3f | stop SR %.3f | random SR %.3f SPL %.3f\n", sv.sr, sv.spl,
              xv.sr, rv.sr, rv.spl);
  std::printf("val_unseen NDH progress: shortest %.2f m, stop %.2f m, random %.2f m\n", sn.progress, xn.progress,
              score(Baseline::kRandom, ndh).progress);
}

TEST(TasksGeneration, FilesRoundTripAndVocabulary) {
  const World& w = world();
  const fs::path dir = fs::temp_directory_path() / ("emnav_tasks_gen_" + std::to_string(::getpid()));
  writeGeneratedTasks(w.tasks, dir);
  for (const char* split : {"train", "val_seen", "val_unseen", "test"}) {
    const TaskFile r = loadTaskFile(dir / (std::string("R2R_") + split + ".json"));
    EXPECT_EQ(r.r2r.size(), w.tasks.splits.at(split).r2r.size());
    EXPECT_NO_THROW(validateTaskFile(r, w.graphs));
    const TaskFile n = loadTaskFile(dir / (std::string("NDH_") + split + ".json"));
    EXPECT_EQ(n.kind, TaskKind::kNDH);
    EXPECT_EQ(n.ndh.size(), w.tasks.splits.at(split).ndh.size());
  }
  const auto joint = readVocab(dir / "vocab_joint.txt");
  EXPECT_EQ(joint, w.tasks.vocab_joint);
  EXPECT_EQ(joint.front(), "<PAD>");
  // Joint = union: every VLN and NDH word is in it.
  const std::set<std::string> js(joint.begin(), joint.end());
  for (const auto& t : w.tasks.vocab_vln) EXPECT_TRUE(js.count(t)) << t;
  for (const auto& t : w.tasks.vocab_ndh) EXPECT_TRUE(js.count(t)) << t;
  EXPECT_TRUE(js.count("<ORA>"));
  fs::remove_all(dir);
}

// The episode statistics and the agent keep the rules they were built with (tokenizer.h).
TEST(TasksVocab, TheTwoRuleSetsDifferOnlyInJoinersAndSeparators) {
  const std::string text = "Don't pass the night_stand <ORA> <x1> <> <LONGTAG>.";
  EXPECT_EQ(tokenize(text, kEpisodeTokens),
            (std::vector<std::string>{"don", "'", "t", "pass", "the", "night_stand", "<ORA>", "<x1>", "<>", "<",
                                      "longtag", ">", "."}));
  EXPECT_EQ(tokenize(text, kAgentTokens),
            (std::vector<std::string>{"don't", "pass", "the", "night", "_", "stand", "<ORA>", "<", "x1", ">", "<", ">",
                                      "<LONGTAG>", "."}));
}

TEST(TasksVocab, TokenizeAsR2R) {
  EXPECT_EQ(tokenize("Walk past the green sofa, then STOP.", kEpisodeTokens),
            (std::vector<std::string>{"walk", "past", "the", "green", "sofa", ",", "then", "stop", "."}));
  EXPECT_EQ(tokenize("<TAR> plant <NAV> where?", kEpisodeTokens),
            (std::vector<std::string>{"<TAR>", "plant", "<NAV>", "where", "?"}));
  EXPECT_EQ(countWords("Turn left, then stop."), 4);
  Vocab v;
  for (int i = 0; i < 5; ++i) v.add("go left");
  v.add("go right");
  EXPECT_EQ(v.words(5), (std::vector<std::string>{"<PAD>", "<UNK>", "<EOS>", "<BOS>", "go", "left"}));
}

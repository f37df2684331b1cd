// Training runs on disk (agent/run/training_run.h, `emnav train`): on 4 generated houses (2 train,
// 1 val_unseen, 1 test) with synthetic but informative features, a tiny run drives the loss down and
// beats the random agent on its training paths; a killed and resumed run equals an
// uninterrupted one; the --ndh-inputs variants read the expected tokens; the fixed-size
// mixture picks the asked counts; bad inputs throw naming the file; the CLI exits 1 with one
// line and leaves no run folder.
#include "agent/formats/config.h"
#include "agent/formats/feature_file.h"
#include "agent/formats/task_episodes.h"
#include "agent/formats/view_images.h"
#include "agent/formats/vocabulary.h"
#include "agent/model/vision_net.h"
#include "agent/run/run_baselines.h"
#include "agent/run/run_dir.h"
#include "agent/run/run_evaluation.h"
#include "agent/run/training_run.h"
#include "agent/train/checkpoint.h"
#include "agent/vision/vision_features.h"
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "sim/nav/connectivity.h"
#include "sim/nav/nav_graph.h"
#include "sim/tasks/task.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <set>

using namespace emnav;
using namespace emnav::agent;
namespace fs = std::filesystem;

namespace {

std::uint64_t fnv(const std::string& s, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

constexpr int kRoomDims = 16;

// Per view: a one-hot of the room type seen in that direction (the room of the neighbour the
// view looks at, else the viewpoint's own room) plus deterministic noise per (scan, viewpoint,
// view). Honest: nothing but what a camera there could see; informative: instructions name rooms.
void writeSyntheticFeatures(const fs::path& graphs_dir, const fs::path& out, int dim,
                            const std::string& skip_viewpoint = "") {
  std::vector<std::pair<std::string, std::string>> keys;
  std::vector<float> data;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(graphs_dir))
    if (e.path().string().size() > 18 && e.path().string().rfind("_connectivity.json") != std::string::npos)
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    sim::GraphSidecar sc;
    const sim::NavGraph g = sim::readConnectivity(f, &sc);
    auto label = [&](int node) {
      for (const auto& r : sc.rooms)
        if (r.index == g.node(node).room) return r.label;
      return std::string("none");
    };
    for (int v = 0; v < g.size(); ++v) {
      if (g.node(v).id == skip_viewpoint) continue;
      keys.emplace_back(g.scan(), g.node(v).id);
      std::mt19937_64 rng(fnv(g.scan() + "/" + g.node(v).id));
      std::normal_distribution<float> noise(0.0f, 0.3f);
      for (int k = 0; k < 36; ++k) {
        int seen = v;
        float best = 1e9f;
        for (const auto& n : g.neighbors(v)) {
          const float dh = std::fabs(sim::wrapAngle(g.heading(v, n.node) - float(k % 12) * float(M_PI / 6)));
          if (k / 12 == 1 && dh <= float(M_PI / 12) + 1e-4f && g.distance(v, n.node) < best)
            best = g.distance(v, n.node), seen = n.node;
        }
        std::vector<float> x(std::size_t(dim), 0.0f);
        x[fnv(label(seen)) % kRoomDims] = 1.0f;
        for (int d = kRoomDims; d < dim; ++d) x[d] = noise(rng);
        data.insert(data.end(), x.begin(), x.end());
      }
    }
  }
  writeFeatureFile(out, dim, keys, data, {{"producer", "test_agent_run synthetic"}});
}

int run(const std::string& args, std::string* err = nullptr) {
  const fs::path e = fs::temp_directory_path() / ("emnav_agent_run_err_" + std::to_string(::getpid()));
  const int rc = std::system((std::string(EMNAV_BINARY) + " " + args + " > /dev/null 2> " + e.string()).c_str());
  if (err) *err = readFile(e);
  fs::remove(e);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// Houses, tasks and features shared by the tests of this binary (made once).
struct World {
  fs::path root, houses, tasks, features;
};

const World& world() {
  static const World w = [] {
    World x;
    x.root = fs::temp_directory_path() / ("emnav_agent_run_" + std::to_string(::getpid()));
    fs::remove_all(x.root);
    fs::create_directories(x.root);
    x.houses = x.root / "houses", x.tasks = x.root / "tasks", x.features = x.root / "features.bin";
    if (run("gen-houses --count 4 --min-rooms 4 --max-rooms 5 --val-fraction 0.25 --test-fraction 0.25 --threads 2 "
            "--seed 3 --out " +
            x.houses.string()) != 0 ||
        run("gen-tasks --vln-per-house 8 --ndh-per-house 2 --threads 2 --houses " + x.houses.string() + " --out " +
            x.tasks.string()) != 0)
      throw std::runtime_error("could not generate the houses and tasks");
    writeSyntheticFeatures(x.tasks / "graphs", x.features, 32);
    return x;
  }();
  return w;
}

// Removes the shared folder when the binary ends.
struct RemoveWorld : ::testing::Environment {
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(fs::temp_directory_path() / ("emnav_agent_run_" + std::to_string(::getpid())), ec);
  }
};
const auto* const kRemoveWorld = ::testing::AddGlobalTestEnvironment(new RemoveWorld);

RunSpec tinySpec() {
  const World& w = world();
  RunSpec s;
  s.houses = w.houses, s.tasks = w.tasks, s.features = w.features;
  auto& m = s.train.model;
  m.embedding_dim = 32, m.encoder_hidden = 32, m.decoder_hidden = 64, m.attention_dim = 32;
  s.train.learner.learning_rate = 3e-3;
  s.train.batch_size = 16;
  s.train.max_steps = 10;
  s.train.seed = 5;
  s.train.threads = 1;  // tiny matrices: a second OpenMP thread only adds barriers
  s.vocab_min_count = 2;
  s.progress = false;
  return s;
}

fs::path freshDir(const std::string& name) {
  const fs::path d = world().root / name;
  fs::remove_all(d);
  return d;
}

std::vector<std::pair<std::string, std::vector<float>>> checkpointParameters(const fs::path& run_dir,
                                                                             const fs::path& file) {
  const RunSpec spec = readRunSpec(run_dir);
  RcmModel model(spec.train.model);
  loadCheckpointParameters(file, model);
  std::vector<std::pair<std::string, std::vector<float>>> out;
  for (const auto& p : model->named_parameters()) {
    auto t = p.value().detach().contiguous();
    out.emplace_back(p.key(), std::vector<float>(t.data_ptr<float>(), t.data_ptr<float>() + t.numel()));
  }
  return out;
}

std::vector<nlohmann::json> jsonLines(const fs::path& f) {
  std::vector<nlohmann::json> out;
  std::istringstream is(readFile(f));
  for (std::string line; std::getline(is, line);)
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  return out;
}

template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no emnav::Error)";
}

}  // namespace

TEST(AgentRun, NdhInputsSelectTheExpectedDialogParts) {
  sim::Task t;
  t.kind = sim::TaskKind::kNDH;
  t.target = "Sofa";
  t.dialog = {{0, "navigator", "Where now?"},
              {0, "oracle", "Go left."},
              {1, "navigator", "Upstairs?"},
              {1, "oracle", "No, the kitchen."}};
  using V = std::vector<std::string>;
  EXPECT_EQ(taskTokens(t, {sim::parseNdhInputs("t0"), 0}), (V{"<TAR>", "sofa"}));
  EXPECT_EQ(taskTokens(t, {sim::parseNdhInputs("t0,ai"), 0}),
            (V{"<TAR>", "sofa", "<ORA>", "no", ",", "the", "kitchen", "."}));
  EXPECT_EQ(taskTokens(t, {sim::parseNdhInputs("t0,ai,qi"), 0}),
            (V{"<TAR>", "sofa", "<NAV>", "upstairs", "?", "<ORA>", "no", ",", "the", "kitchen", "."}));
  EXPECT_EQ(taskTokens(t, {sim::parseNdhInputs("all"), 0}),
            (V{"<TAR>", "sofa", "<NAV>", "where", "now", "?", "<ORA>", "go", "left", ".", "<NAV>", "upstairs", "?",
               "<ORA>", "no", ",", "the", "kitchen", "."}));
  // The cap keeps the target and the newest tokens.
  EXPECT_EQ(taskTokens(t, {sim::parseNdhInputs("all"), 6}), (V{"<TAR>", "sofa", ",", "the", "kitchen", "."}));
  EXPECT_EQ(taskTokens(t, {sim::parseNdhInputs("all"), 1}), (V{"<TAR>"}));
  // Newest first: the latest answer right after the target; a cap drops the oldest turns.
  EXPECT_EQ(taskTokens(t, {sim::parseNdhInputs("all"), 0, true}),
            (V{"<TAR>", "sofa", "<ORA>", "no", ",", "the", "kitchen", ".", "<NAV>", "upstairs", "?", "<ORA>", "go",
               "left", ".", "<NAV>", "where", "now", "?"}));
  EXPECT_EQ(taskTokens(t, {sim::parseNdhInputs("all"), 8, true}),
            (V{"<TAR>", "sofa", "<ORA>", "no", ",", "the", "kitchen", "."}));
  EXPECT_EQ(taskTokens(t, {sim::parseNdhInputs("t0,ai,qi"), 0, true}),
            (V{"<TAR>", "sofa", "<ORA>", "no", ",", "the", "kitchen", ".", "<NAV>", "upstairs", "?"}));
  // VLN ignores the NDH inputs and keeps the first tokens.
  sim::Task v;
  v.instruction = "Walk past the sofa. Stop.";
  EXPECT_EQ(taskTokens(v, {sim::parseNdhInputs("t0"), 4}), (V{"walk", "past", "the", "sofa"}));
  EXPECT_NE(errorOf([] { sim::parseNdhInputs("qi"); }).find("--ndh-inputs"), std::string::npos);
}

TEST(AgentRun, VocabularyIsTheUnionOfPerTaskCounts) {
  // "a" is frequent only in VLN, "b" only in NDH, "c" in neither task alone but in both together.
  const std::vector<std::vector<std::string>> vln = {{"a", "a", "c"}, {"a"}};
  const std::vector<std::vector<std::string>> ndh = {{"b", "b", "b", "c"}};
  const Vocabulary v = buildRunVocabulary(vln, ndh, 3);
  EXPECT_EQ(v.words(), (std::vector<std::string>{"<pad>", "<unk>", "a", "b"}));
}

TEST(AgentRun, MixturePicksTheAskedCounts) {
  EXPECT_EQ(mixtureCounts(0.25, 8).vln, 2);
  EXPECT_EQ(mixtureCounts(0.25, 8).ndh, 6);
  EXPECT_EQ(mixtureCounts(1.0, 5).ndh, 0);
  const auto idx = sampleWithoutReplacement(10, 4, 7, "x");
  ASSERT_EQ(idx.size(), 4u);
  EXPECT_TRUE(std::is_sorted(idx.begin(), idx.end()));
  EXPECT_EQ(std::set<std::size_t>(idx.begin(), idx.end()).size(), 4u);
  EXPECT_EQ(idx, sampleWithoutReplacement(10, 4, 7, "x"));
  EXPECT_NE(errorOf([] { sampleWithoutReplacement(3, 4, 7, "R2R_train.json"); }).find("R2R_train.json"),
            std::string::npos);

  RunSpec s = tinySpec();
  s.iterations = 1, s.eval_every = 0, s.total_paths = 8, s.vln_fraction = 0.25;
  const fs::path dir = freshDir("mixture");
  trainRun(s, dir);
  const auto info = readJson(dir / "run_info.json");
  EXPECT_EQ(info["training_pool"]["vln"], 2);
  EXPECT_EQ(info["training_pool"]["ndh"], 6);
  s.total_paths = 100000;
  EXPECT_NE(errorOf([&] { trainRun(s, freshDir("mixture_too_many")); }).find("R2R_train.json"), std::string::npos);
  EXPECT_FALSE(fs::exists(world().root / "mixture_too_many"));
}

TEST(AgentRun, TinyRunLearnsItsTrainingPathsAndWritesTheRun) {
  RunSpec s = tinySpec();
  s.task_names = {"vln"};
  s.iterations = 60, s.eval_every = 30, s.checkpoint_every = 20, s.log_every = 1;
  const fs::path dir = freshDir("tiny");
  const RunSummary sum = trainRun(s, dir);
  EXPECT_EQ(sum.iterations, 60);

  const auto train = jsonLines(dir / "train.jsonl");
  ASSERT_EQ(train.size(), 60u);
  double first = 0, last = 0;
  for (int i = 0; i < 10; ++i)
    first += train[i]["bc_loss"].get<double>(), last += train[50 + i]["bc_loss"].get<double>();
  EXPECT_LT(last, 0.7 * first) << "behaviour cloning loss: first 10 " << first / 10 << ", last 10 " << last / 10;

  // Evaluations at 30 and 60 on val_seen and val_unseen; best_vln.pt by val_unseen SPL.
  const auto metrics = jsonLines(dir / "metrics.jsonl");
  ASSERT_EQ(metrics.size(), 4u);
  EXPECT_EQ(metrics[0]["iteration"], 30);
  EXPECT_EQ(metrics[1]["split"], "val_unseen");
  EXPECT_TRUE(fs::exists(metrics[3]["predictions"].get<std::string>()));
  EXPECT_TRUE(fs::exists(dir / "checkpoints/best_vln.pt"));
  EXPECT_TRUE(fs::exists(dir / "checkpoints/last.pt"));
  EXPECT_EQ(sum.best.at("vln"), dir / "checkpoints/best_vln.pt");
  const RunSpec stored = readRunSpec(dir);
  EXPECT_EQ(stored.train.model.feature_dim, 32 + 4);
  EXPECT_EQ(stored.train.model.num_houses, 2);

  // On its own training paths the agent beats R2R's random agent.
  const RunEvaluation ev = evaluateRun(dir, "train", "last", false);
  const auto base = evaluateBaselines(stored, "train");
  const double agent_sr = ev.reports.at("vln").mean.sr, random_sr = base.at("vln").at("random").mean.sr;
  EXPECT_GT(agent_sr, random_sr + 0.15) << "agent SR " << agent_sr << ", random SR " << random_sr;
  EXPECT_TRUE(fs::exists(dir / "eval/train_last/vln_predictions.json"));
  const auto m = readJson(dir / "eval/train_last/metrics.json");
  EXPECT_DOUBLE_EQ(m["vln"]["metrics"]["sr"].get<double>(), agent_sr);
}

TEST(AgentRun, ResumedRunEqualsUninterruptedRun) {
  RunSpec s = tinySpec();
  s.train.batch_size = 8;
  s.train.model.dropout = 0.1;  // the torch RNG state matters too
  s.eval_every = 1, s.checkpoint_every = 2, s.log_every = 1;
  s.iterations = 6;
  const fs::path a = freshDir("straight"), b = freshDir("resumed");
  trainRun(s, a);

  // A run killed during iteration 4: last.pt holds iteration 2, the logs go up to 3.
  RunSpec part = s;
  part.iterations = 2;
  trainRun(part, b);
  fs::copy_file(b / "checkpoints/last.pt", world().root / "last_at_2.pt", fs::copy_options::overwrite_existing);
  part.iterations = 3;
  trainRun(part, b, true);
  fs::copy_file(world().root / "last_at_2.pt", b / "checkpoints/last.pt", fs::copy_options::overwrite_existing);
  trainRun(s, b, true);

  const auto pa = checkpointParameters(a, a / "checkpoints/last.pt");
  const auto pb = checkpointParameters(b, b / "checkpoints/last.pt");
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) EXPECT_EQ(pa[i].second, pb[i].second) << pa[i].first;
  // The logs hold each iteration once, with the same values.
  const auto ma = jsonLines(a / "metrics.jsonl"), mb = jsonLines(b / "metrics.jsonl");
  ASSERT_EQ(ma.size(), mb.size());
  for (std::size_t i = 0; i < ma.size(); ++i) {
    EXPECT_EQ(ma[i]["iteration"], mb[i]["iteration"]);
    EXPECT_EQ(ma[i]["metrics"], mb[i]["metrics"]);
  }
  const auto ta = jsonLines(a / "train.jsonl"), tb = jsonLines(b / "train.jsonl");
  ASSERT_EQ(ta.size(), tb.size());
  for (std::size_t i = 0; i < ta.size(); ++i) EXPECT_EQ(ta[i]["loss"], tb[i]["loss"]) << "iteration " << i + 1;

  // Resuming with another configuration is refused, naming the run's config.json.
  RunSpec other = s;
  other.train.learner.learning_rate = 1e-2;
  const std::string e = errorOf([&] { trainRun(other, b, true); });
  EXPECT_NE(e.find((b / "config.json").string()), std::string::npos) << e;
  EXPECT_NE(e.find("learning_rate"), std::string::npos) << e;
  // A second run into the same folder without --resume is refused too.
  EXPECT_NE(errorOf([&] { trainRun(s, b); }).find("--resume"), std::string::npos);
}

TEST(AgentRun, BadInputsNameTheFileAndWriteNothing) {
  const World& w = world();
  // A task folder without NDH_train.json.
  const fs::path tasks = world().root / "tasks_without_ndh";
  fs::remove_all(tasks);
  fs::copy(w.tasks, tasks, fs::copy_options::recursive);
  fs::remove(tasks / "NDH_train.json");
  RunSpec s = tinySpec();
  s.iterations = 1;
  s.tasks = tasks;
  const fs::path dir = freshDir("bad");
  std::string e = errorOf([&] { trainRun(s, dir); });
  EXPECT_NE(e.find((tasks / "NDH_train.json").string()), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(dir));

  // Features without one viewpoint of a graph.
  const sim::NavGraph g = sim::readConnectivity(sim::connectivityPath(w.tasks / "graphs", "train_000"));
  const std::string missing = g.node(g.size() / 2).id;
  const fs::path features = world().root / "features_missing.bin";
  writeSyntheticFeatures(w.tasks / "graphs", features, 32, missing);
  s = tinySpec();
  s.iterations = 1;
  s.features = features;
  e = errorOf([&] { trainRun(s, dir); });
  EXPECT_NE(e.find(features.string()), std::string::npos) << e;
  EXPECT_NE(e.find(missing), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(dir));

  // evaluate on something that is not a run.
  e = errorOf([&] { evaluateRun(dir, "val_unseen"); });
  EXPECT_NE(e.find((dir / "config.json").string()), std::string::npos) << e;
}

TEST(AgentRun, CliTrainsAndEvaluatesAndBadInputExitsOneWithOneLine) {
  const World& w = world();
  const fs::path dir = freshDir("cli");
  const std::string common = "train --houses " + w.houses.string() + " --tasks " + w.tasks.string() + " --out " +
                             dir.string() + " --iterations 2 --batch-size 4 --eval-every 2 --threads 1";
  std::string err;
  EXPECT_EQ(run(common + " --features " + (world().root / "nope.bin").string(), &err), 1);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("nope.bin"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_EQ(run("train --houses x --tasks y --features z"), 2);  // no --out: usage error

  ASSERT_EQ(run(common + " --features " + w.features.string() + " --task ndh --ndh-inputs t0,ai", &err), 0) << err;
  const RunSpec spec = readRunSpec(dir);
  EXPECT_EQ(spec.task_names, std::vector<std::string>{"ndh"});
  EXPECT_EQ(spec.ndh_inputs, "t0,ai");
  EXPECT_EQ(spec.iterations, 2);
  EXPECT_TRUE(fs::exists(dir / "checkpoints/best_ndh.pt"));
  ASSERT_EQ(run("evaluate --run " + dir.string() + " --split val_seen", &err), 0) << err;
  const auto m = readJson(dir / "eval/val_seen_best/metrics.json");
  EXPECT_TRUE(m["ndh"]["metrics"].contains("progress"));
  const auto b = readJson(dir / "eval/val_seen_best/baselines.json");
  EXPECT_TRUE(b["ndh"].contains("random"));
  EXPECT_TRUE(b["ndh"].contains("shortest"));
  // The run as a rollout policy: its greedy trajectories, replayed and scored.
  const fs::path roll = world().root / "cli_rollout";
  ASSERT_EQ(
      run("rollout --houses " + w.houses.string() + " --tasks " + (w.tasks / "NDH_val_seen.json").string() + " --run " +
              dir.string() + " --episodes 8 --size 32x24 --map-size 64 --no-gif --threads 1 --out " + roll.string(),
          &err),
      0)
      << err;
  const auto rm = readJson(roll / "metrics.json");
  const auto ev = readJson(dir / "eval/val_seen_best/metrics.json");
  ASSERT_GE(rm["per_episode"].size(), 2u);
  for (int i = 0; i < 2; ++i)  // the same decoding as `emnav evaluate`
    EXPECT_DOUBLE_EQ(rm["per_episode"][i]["pl"].get<double>(),
                     ev["ndh"]["metrics"]["per_episode"][i]["pl"].get<double>());
  // Every step logs the policy's distribution over stop and the candidates in the log's order:
  // it sums to 1, and each move the greedy agent made is the most probable one, as is a stop
  // at the first step (a stop later may be the step limit's, not the agent's).
  int moves = 0, stops = 0;
  for (const auto& e : fs::directory_iterator(roll / "episodes")) {
    const auto ep = readJson(e.path() / "episode.json");
    for (const auto& st : ep["steps"]) {
      ASSERT_TRUE(st.contains("probabilities")) << e.path();
      const auto p = st["probabilities"].get<std::vector<float>>();
      ASSERT_EQ(p.size(), st["candidates"].size() + 1) << e.path();
      double sum = 0;
      for (float x : p) sum += x;
      EXPECT_NEAR(sum, 1.0, 1e-4) << e.path();
      if (st["action"] == "forward") {
        const int chosen = st["chosen"].get<int>();
        ASSERT_GE(chosen, 1);
        EXPECT_EQ(std::max_element(p.begin(), p.end()) - p.begin(), chosen) << e.path() << " step " << st["step"];
        ++moves;
      } else if (st["action"] == "stop" && st["step"] == 0) {
        EXPECT_EQ(std::max_element(p.begin(), p.end()) - p.begin(), 0) << e.path();
        ++stops;
      }
    }
  }
  std::printf("rollout: %d greedy moves and %d first-step stops are the argmax\n", moves, stops);
  EXPECT_GT(moves + stops, 0);
  EXPECT_EQ(run("evaluate --run " + (world().root / "nothing").string(), &err), 1);
  EXPECT_NE(err.find("config.json"), std::string::npos) << err;
}

TEST(AgentRun, CliFlagsOverrideTheConfigFileAndKeepTheirRules) {
  const World& w = world();
  const std::string inputs =
      "train --houses " + w.houses.string() + " --tasks " + w.tasks.string() + " --features " + w.features.string();
  const fs::path a = freshDir("cli_flags_a"), b = freshDir("cli_flags_b"), c = freshDir("cli_flags_c");
  std::string err;
  // Without --config: the RunSpec defaults but 1 thread; --lr-final decays over --iterations.
  ASSERT_EQ(run(inputs + " --out " + a.string() +
                    " --iterations 2 --batch-size 4 --eval-every 0 --lr-final 0.5 --task vln --eval-splits val_seen"
                    " --env-loss aware --candidate-context --orientation-repeat 2",
                &err),
            0)
      << err;
  const RunSpec sa = readRunSpec(a);
  EXPECT_EQ(sa.train.threads, 1);
  EXPECT_DOUBLE_EQ(sa.train.learner.lr_final_fraction, 0.5);
  EXPECT_EQ(sa.train.learner.lr_decay_iterations, 2);
  EXPECT_EQ(sa.task_names, std::vector<std::string>{"vln"});
  EXPECT_EQ(sa.eval_splits, std::vector<std::string>{"val_seen"});
  EXPECT_EQ(sa.train.model.env_loss, EnvLoss::kAware);
  EXPECT_TRUE(sa.train.model.candidate_context);
  EXPECT_EQ(sa.train.model.orientation_repeat, 2);
  EXPECT_EQ(sa.iterations, 2);
  EXPECT_EQ(sa.train.batch_size, 4);
  EXPECT_EQ(sa.ndh_inputs, "all");  // not given: the default

  // With --config: what the file says, except the flags given; the file's threads stay.
  RunSpec threaded = sa;
  threaded.train.threads = 2;
  writeJsonAtomic(world().root / "cli_flags.json", toJson(threaded));
  ASSERT_EQ(run("train --config " + (world().root / "cli_flags.json").string() + " --out " + b.string() +
                    " --iterations 1 --lr 0.002 --lr-decay-iterations 7",
                &err),
            0)
      << err;
  const RunSpec sb = readRunSpec(b);
  EXPECT_EQ(sb.train.threads, 2);
  EXPECT_EQ(sb.iterations, 1);
  EXPECT_DOUBLE_EQ(sb.train.learner.learning_rate, 0.002);
  EXPECT_EQ(sb.train.learner.lr_decay_iterations, 7);
  EXPECT_DOUBLE_EQ(sb.train.learner.lr_final_fraction, 0.5);
  EXPECT_EQ(sb.train.model.env_loss, EnvLoss::kAware);
  EXPECT_EQ(sb.task_names, std::vector<std::string>{"vln"});

  // --preset brings its sizes over the file's; the file's other model settings stay.
  RunSpec sized = sa;
  sized.train.model.embedding_dim = 16;
  writeJsonAtomic(world().root / "cli_flags_sized.json", toJson(sized));
  ASSERT_EQ(run("train --config " + (world().root / "cli_flags_sized.json").string() + " --out " + c.string() +
                    " --iterations 0 --preset small",
                &err),
            0)
      << err;
  const RunSpec sc = readRunSpec(c);
  EXPECT_EQ(sc.train.model.embedding_dim, ModelConfig{}.embedding_dim);
  EXPECT_EQ(sc.train.model.orientation_repeat, 2);
  EXPECT_TRUE(sc.train.model.candidate_context);

  // A bad choice is a usage error (exit 2) naming the flag.
  EXPECT_EQ(run(inputs + " --out " + freshDir("cli_flags_bad").string() + " --env-loss sometimes", &err), 2);
  EXPECT_NE(err.find("--env-loss"), std::string::npos) << err;
}

TEST(AgentRun, FinetuneVisionTrainsTheCnnThroughTheRun) {
  const World& w = world();
  // A small CNN, random views for every viewpoint and the CNN's own features of them.
  const auto base = FeatureFile::open(w.features);
  const auto keys = base->index();
  VisionNetConfig vc;
  vc.width = 16, vc.height = 16, vc.feature_dim = 16;
  torch::manual_seed(3);
  VisionNet net(vc);
  const fs::path dir = freshDir("finetune_inputs");
  fs::create_directories(dir);
  saveVisionNet(net, dir / "vision.pt");
  std::mt19937 rng(4);
  std::vector<std::uint8_t> images(keys.size() * 36 * std::size_t(vc.height * vc.width * 3));
  for (auto& b : images) b = std::uint8_t(rng());
  std::vector<float> features(keys.size() * 36 * std::size_t(vc.feature_dim));
  {
    torch::NoGradGuard no_grad;
    net->eval();
    auto bytes =
        torch::from_blob(images.data(), {std::int64_t(keys.size()) * 36, vc.height, vc.width, 3}, torch::kUInt8);
    auto f = net->features(VisionNetImpl::toInput(bytes)).contiguous();
    std::memcpy(features.data(), f.data_ptr<float>(), features.size() * sizeof(float));
  }
  writeFeatureFile(dir / "features.bin", vc.feature_dim, keys, features);
  writeViewImages(dir / "views.bin", vc.width, vc.height, keys, images);

  RunSpec s = tinySpec();
  s.features = dir / "features.bin";
  s.finetune_vision = true;
  s.vision_model = dir / "vision.pt";
  s.view_images = dir / "views.bin";
  s.train.batch_size = 4, s.train.max_steps = 4;
  s.iterations = 2, s.eval_every = 0;
  const fs::path run_dir = freshDir("finetune");
  trainRun(s, run_dir);
  const RunSpec stored = readRunSpec(run_dir);
  EXPECT_TRUE(stored.train.model.finetune_vision);
  std::map<std::string, std::vector<float>> before;
  for (const auto& p : net->named_parameters()) {
    auto t = p.value().detach().contiguous();
    before["vision." + p.key()] = std::vector<float>(t.data_ptr<float>(), t.data_ptr<float>() + t.numel());
  }
  int vision = 0, changed = 0;
  for (const auto& [name, values] : checkpointParameters(run_dir, run_dir / "checkpoints/last.pt")) {
    auto b = before.find(name);
    if (b == before.end()) continue;
    ++vision;
    changed += b->second != values;
  }
  EXPECT_GT(vision, 0) << "no vision.* parameters in the checkpoint";
  EXPECT_GT(changed, 0) << "the CNN did not learn";

  // Images missing: named.
  s.view_images = dir / "nope.bin";
  EXPECT_NE(errorOf([&] { trainRun(s, freshDir("finetune_bad")); }).find("nope.bin"), std::string::npos);
}

// `emnav evaluate --tasks --features --out`: another task folder (here the run's test house
// alone, copied with its own graph and features, as `emnav gen-tasks` and `emnav features
// --vision` would give them for imported houses) decodes as the run's own episodes do; words
// the run never saw read as <unk>; the run folder is left alone.
TEST(AgentRun, EvaluatesAnotherTaskFolderLikeItsOwnWithUnknownWordsAsUnk) {
  const World& w = world();
  RunSpec s = tinySpec();
  s.iterations = 4, s.eval_every = 2;
  const fs::path dir = freshDir("foreign_run");
  trainRun(s, dir);

  const fs::path foreign = freshDir("foreign_tasks");
  fs::create_directories(foreign / "graphs");
  std::set<std::string> scans;
  for (const char* f : {"R2R_test.json", "NDH_test.json"}) {
    fs::copy_file(w.tasks / f, foreign / f);
    for (const auto& e : readJson(w.tasks / f)) scans.insert(e["scan"].get<std::string>());
  }
  ASSERT_EQ(scans.size(), 1u);
  const std::string scan = *scans.begin();
  for (const char* suffix : {"_connectivity.json", "_graph.json"})
    fs::copy_file(w.tasks / "graphs" / (scan + suffix), foreign / "graphs" / (scan + suffix));
  writeSyntheticFeatures(foreign / "graphs", foreign / "features.bin", 32);
  const std::string args = "evaluate --run " + dir.string() + " --split test --tasks " + foreign.string() +
                           " --features " + (foreign / "features.bin").string() + " --out ";

  std::string err;
  const fs::path out = world().root / "foreign_eval";
  ASSERT_EQ(run(args + out.string(), &err), 0) << err;
  EXPECT_FALSE(fs::exists(dir / "eval"));  // nothing written into the run
  const auto own = evaluateRun(dir, "test", "best", false);
  const auto m = readJson(out / "metrics.json");
  for (const char* task : {"vln", "ndh"}) {
    const auto& a = m[task]["metrics"];
    const auto& b = own.reports.at(task);
    ASSERT_EQ(a["episodes"].get<int>(), b.mean.episodes) << task;
    EXPECT_GT(b.mean.episodes, 0) << task;
    EXPECT_DOUBLE_EQ(a["pl"].get<double>(), b.mean.pl) << task;
    EXPECT_DOUBLE_EQ(a["ne"].get<double>(), b.mean.ne) << task;
    EXPECT_EQ(m[task]["checkpoint"], (dir / ("checkpoints/best_" + std::string(task) + ".pt")).string());
  }
  EXPECT_DOUBLE_EQ(m["ndh"]["metrics"]["progress"].get<double>(), own.reports.at("ndh").mean.progress);
  const auto base = readJson(out / "baselines.json");
  EXPECT_DOUBLE_EQ(base["vln"]["shortest"]["sr"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(base["vln"]["shortest"]["ne"].get<double>(), 0.0);
  const std::string table = readFile(out / "table.md");
  EXPECT_NE(table.find("| test | vln | agent (best_vln.pt @"), std::string::npos) << table;
  EXPECT_NE(table.find("| test | ndh | shortest |"), std::string::npos) << table;
  EXPECT_NE(table.find("| test | ndh | reference |"), std::string::npos) << table;
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 2 + 8) << table;  // header, rule, 2 tasks x 4 agents

  // Two instructions of words the run's vocabulary lacks: both read as three <unk>, so the
  // agent walks the same path for each.
  const Vocabulary vocab = Vocabulary::fromJson(readJson(dir / "vocab.json"), "vocab.json");
  for (const char* word : {"zyzzyva", "frobnicate", "quux", "blorp", "snark", "wibble"})
    ASSERT_EQ(vocab.id(word), Vocabulary::kUnk) << word;
  nlohmann::json r2r = readJson(foreign / "R2R_test.json");
  r2r[0]["instructions"] = {"Zyzzyva frobnicate quux", "blorp snark wibble"};
  writeJsonAtomic(foreign / "R2R_test.json", r2r);
  ASSERT_EQ(run(args + out.string(), &err), 0) << err;
  const auto preds = readJson(out / "vln_predictions.json");
  const std::string id = std::to_string(r2r[0]["path_id"].get<long long>());
  nlohmann::json first, second;
  for (const auto& p : preds) {
    if (p["instr_id"] == id + "_0") first = p["trajectory"];
    if (p["instr_id"] == id + "_1") second = p["trajectory"];
  }
  ASSERT_FALSE(first.is_null());
  EXPECT_EQ(first, second);
  // As the agent reads them: the run's vocabulary turns both into <unk> <unk> <unk>.
  const auto tasks = sim::loadTaskFile(foreign / "R2R_test.json", sim::NdhPath::kPlanner).tasks;
  const auto episodes = makeEpisodes({tasks[0], tasks[1]}, 0, vocab, {}, {}, 0);
  EXPECT_EQ(episodes[0].tokens, std::vector<int>(3, Vocabulary::kUnk));
  EXPECT_EQ(episodes[1].tokens, episodes[0].tokens);
  std::printf("unknown-word episodes: %zu steps each\n", first.size());
}

// Foreign inputs that do not fit: one line naming the file, exit 1, no output folder.
TEST(AgentRun, ForeignInputsThatDoNotFitNameTheFileAndWriteNothing) {
  const World& w = world();
  RunSpec s = tinySpec();
  s.iterations = 2, s.eval_every = 2;
  const fs::path dir = freshDir("foreign_bad_run");
  trainRun(s, dir);
  const fs::path foreign = freshDir("foreign_bad");
  fs::copy(w.tasks, foreign, fs::copy_options::recursive);
  const std::string scan = readJson(w.tasks / "R2R_test.json")[0]["scan"].get<std::string>();
  const sim::NavGraph g = sim::readConnectivity(sim::connectivityPath(w.tasks / "graphs", scan));
  const std::string missing = g.node(g.size() / 2).id;
  const fs::path features = foreign / "features_missing.bin";
  writeSyntheticFeatures(w.tasks / "graphs", features, 32, missing);
  const fs::path out = world().root / "foreign_bad_out";
  const std::string args = "evaluate --run " + dir.string() + " --split test --tasks " + foreign.string() + " --out " +
                           out.string() + " --features ";
  std::string err;
  EXPECT_EQ(run(args + features.string(), &err), 1);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find(features.string()), std::string::npos) << err;
  EXPECT_NE(err.find(missing), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));

  // A graph the episodes need is missing.
  fs::remove(sim::connectivityPath(foreign / "graphs", scan));
  EXPECT_EQ(run(args + w.features.string(), &err), 1);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find(scan + "_connectivity.json"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  // Features of another CNN than the run's (the run's features folder holds its vision.pt).
  const fs::path cnn_dir = world().root / "foreign_cnn";
  fs::remove_all(cnn_dir);
  fs::create_directories(cnn_dir);
  fs::copy_file(w.features, cnn_dir / "features.bin");
  writeFileAtomic(cnn_dir / "vision.pt", "the run's CNN");
  s.features = cnn_dir / "features.bin";
  const fs::path cnn_run = freshDir("foreign_cnn_run");
  trainRun(s, cnn_run);
  fs::copy(w.tasks, foreign, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  auto withVision = [&](const std::string& hash, const fs::path& file) {
    const auto ff = FeatureFile::open(w.features);
    std::vector<float> data;
    for (const auto& [scan, vp] : ff->index()) {
      const float* row = ff->find(scan, vp);
      data.insert(data.end(), row, row + 36 * ff->dim());
    }
    writeFeatureFile(file, ff->dim(), ff->index(), data,
                     {{"vision", {{"file", "/elsewhere/vision.pt"}, {"fnv1a64", hash}}}});
  };
  const std::string cnn_args = "evaluate --run " + cnn_run.string() + " --split test --tasks " + foreign.string() +
                               " --out " + out.string() + " --features ";
  withVision("0123456789abcdef", foreign / "other_cnn.bin");
  EXPECT_EQ(run(cnn_args + (foreign / "other_cnn.bin").string(), &err), 1);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("other_cnn.bin"), std::string::npos) << err;
  EXPECT_NE(err.find((cnn_dir / "vision.pt").string()), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  withVision(fileHash(cnn_dir / "vision.pt"), foreign / "same_cnn.bin");
  EXPECT_EQ(run(cnn_args + (foreign / "same_cnn.bin").string(), &err), 0) << err;
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
  fs::remove_all(out);

  // --tasks without --out (or without --features) is a usage error.
  EXPECT_EQ(
      run("evaluate --run " + dir.string() + " --tasks " + foreign.string() + " --features " + w.features.string()), 2);
  EXPECT_EQ(run("evaluate --run " + dir.string() + " --tasks " + foreign.string() + " --out " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out));
}

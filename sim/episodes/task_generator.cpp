#include "sim/episodes/task_generator.h"

#include "assets/core/atomic_file.h"
#include "sim/episodes/instruction_generator.h"
#include "sim/eval/metrics.h"
#include "sim/tasks/ndh_text.h"
#include "sim/tasks/task.h"
#include "sim/tasks/vocab.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

namespace emnav::sim {

namespace {

std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
  std::uint64_t z = a * 0x9E3779B97F4A7C15ull + b + 0x7F4A7C159E3779B9ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// FNV-1a: a hash of the scan name that is the same with every standard library.
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

double round3(double v) { return std::round(v * 1000.0) / 1000.0; }

nlohmann::json landmarksJson(const TaskHouse& h, const std::vector<NamedLandmark>& ls) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& l : ls)
    j.push_back({{"object", l.object},
                 {"category", h.category(l.object)},
                 {"color", h.color(l.object)},
                 {"phrase", l.phrase},
                 {"viewpoint", h.graph->node(l.node).id}});
  return j;
}

// Samples up to `count` paths not in `used` (start-goal pairs), appending R2R entries.
void samplePaths(const TaskHouse& h, const InstructionGrammar& grammar, const TaskGenConfig& cfg, int count,
                 std::mt19937_64& rng, std::mt19937_64& words, std::set<std::pair<int, int>>& used,
                 long long& next_path_id, std::vector<R2REntry>& out) {
  const NavGraph& g = *h.graph;
  if (g.size() < 2) return;
  std::uniform_int_distribution<int> node(0, g.size() - 1);
  int made = 0;
  for (int attempt = 0; attempt < 400 * count && made < count; ++attempt) {
    const int s = node(rng), t = node(rng);
    if (s == t || used.count({s, t})) continue;
    const float d = g.distance(s, t);
    if (d == kUnreachable || d < cfg.min_length || d > cfg.max_length) continue;
    const std::vector<int> p = g.shortestPath(s, t);
    const int edges = int(p.size()) - 1;
    if (edges < cfg.min_edges || edges > cfg.max_edges) continue;
    used.insert({s, t});
    R2REntry e;
    e.scan = h.scan;
    e.path_id = next_path_id++;
    for (int v : p) e.path.push_back(g.node(v).id);
    e.distance = std::round(geodesicPathLength(g, p) * 100.0) / 100.0;
    e.heading = round3(std::uniform_real_distribution<double>(0.0, 2.0 * M_PI)(rng));
    nlohmann::json lm = nlohmann::json::array();
    std::set<std::string> seen;
    for (int style = 0; style < 3; ++style) {
      GeneratedText txt;
      for (int tries = 0; tries < 5; ++tries) {
        txt = grammar.instruction(p, e.heading, style, words);
        if (!seen.count(txt.text)) break;
      }
      seen.insert(txt.text);
      e.instructions.push_back(txt.text);
      lm.push_back(landmarksJson(h, txt.landmarks));
    }
    e.extra["landmarks"] = lm;
    out.push_back(std::move(e));
    ++made;
  }
}

void sampleDialogs(const TaskHouse& h, const InstructionGrammar& grammar, const TaskGenConfig& cfg, int count,
                   std::mt19937_64& rng, std::mt19937_64& words, long long& next_game, long long& next_inst,
                   SplitTasks& out) {
  for (int attempt = 0, made = 0; attempt < 5 * count && made < count; ++attempt) {
    GeneratedDialog d;
    if (!generateDialog(h, grammar, cfg.dialog, rng, words, next_game, next_inst, d)) continue;
    for (std::size_t i = 0; i < d.instances.size(); ++i) {
      d.instances[i].extra["landmarks"] = landmarksJson(h, d.landmarks[i]);
      out.ndh.push_back(std::move(d.instances[i]));
    }
    next_inst += static_cast<long long>(d.landmarks.size());
    ++next_game;
    ++made;
    ++out.dialogs;
  }
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / double(v.size());
}

}  // namespace

nlohmann::json TaskGenConfig::toJson() const {
  return {{"vln_per_house", vln_per_house},
          {"ndh_per_house", ndh_per_house},
          {"val_seen_fraction", val_seen_fraction},
          {"seed", seed},
          {"min_edges", min_edges},
          {"max_edges", max_edges},
          {"min_length", min_length},
          {"max_length", max_length},
          {"min_vocab_count", min_vocab_count},
          {"planner_steps", dialog.planner_steps},
          {"max_turns", dialog.max_turns},
          {"wander", dialog.wander},
          {"min_start_distance", dialog.min_start_distance},
          {"terse_oracle", dialog.terse_oracle}};
}

GeneratedTasks generateTasks(const std::vector<TaskHouse>& houses, const TaskGenConfig& cfg) {
  GeneratedTasks out;
  for (const char* s : {"train", "val_seen", "val_unseen", "test"}) out.splits[s];
  long long path_id = 0, game = 0, inst = 0;
  const int val_seen_vln = int(std::ceil(cfg.val_seen_fraction * cfg.vln_per_house));
  const int val_seen_ndh = int(std::ceil(cfg.val_seen_fraction * cfg.ndh_per_house));
  std::map<std::string, NavGraphPtr> graphs;
  for (std::size_t i = 0; i < houses.size(); ++i) {
    const TaskHouse& h = houses[i];
    graphs[h.scan] = h.graph;
    // Seeded by the scan's name, not its place in the list, so that adding houses leaves the
    // others' episodes as they were; paths and games draw from `rng`, their words from `words`.
    const std::uint64_t house_seed = mix(cfg.seed, fnv1a(h.scan));
    std::mt19937_64 rng(house_seed), words(mix(house_seed, 1));
    const InstructionGrammar grammar(h);
    std::set<std::pair<int, int>> used;
    const std::string split = h.split == "train" || h.split == "val_unseen" || h.split == "test" ? h.split : "train";
    SplitTasks& main = out.splits[split];
    samplePaths(h, grammar, cfg, cfg.vln_per_house, rng, words, used, path_id, main.r2r);
    sampleDialogs(h, grammar, cfg, cfg.ndh_per_house, rng, words, game, inst, main);
    if (split == "train") {
      SplitTasks& vs = out.splits["val_seen"];
      samplePaths(h, grammar, cfg, val_seen_vln, rng, words, used, path_id, vs.r2r);
      sampleDialogs(h, grammar, cfg, val_seen_ndh, rng, words, game, inst, vs);
    }
  }
  // Vocabularies from the training text.
  Vocab vln, ndh;
  for (const auto& e : out.splits["train"].r2r)
    for (const auto& s : e.instructions) vln.add(s);
  for (const auto& e : out.splits["train"].ndh) ndh.add(ndhInstructionText(e.target, e.dialog_history));
  out.vocab_vln = vln.words(cfg.min_vocab_count);
  out.vocab_ndh = ndh.words(cfg.min_vocab_count);
  out.vocab_joint = unionVocab({out.vocab_vln, out.vocab_ndh});
  // Statistics.
  nlohmann::json st;
  for (const auto& [name, s] : out.splits) st["splits"][name] = splitStats(s, graphs);
  std::map<std::string, int> houses_per_split;
  for (const auto& h : houses) houses_per_split[h.split]++;
  st["houses"] = houses_per_split;
  // Houses whose rooms have no type (segmented by `emnav import`): their instructions and
  // dialogs use turns, doors and objects, never room names.
  nlohmann::json unlabelled = nlohmann::json::array();
  for (const auto& h : houses)
    if (h.roomsUnlabelled()) unlabelled.push_back(h.scan);
  st["rooms"] = {{"labelled_houses", houses.size() - unlabelled.size()}, {"unlabelled_houses", unlabelled}};
  Vocab all_vln;
  for (const auto& [name, s] : out.splits)
    for (const auto& e : s.r2r)
      for (const auto& i : e.instructions) all_vln.add(i);
  st["vocab"] = {{"vln", out.vocab_vln.size()},
                 {"ndh", out.vocab_ndh.size()},
                 {"joint", out.vocab_joint.size()},
                 {"vln_distinct_tokens_all_splits", all_vln.counts().size()},
                 {"min_count", cfg.min_vocab_count}};
  st["config"] = cfg.toJson();
  out.stats = st;
  return out;
}

nlohmann::json splitStats(const SplitTasks& s, const std::map<std::string, NavGraphPtr>& graphs) {
  std::vector<double> words, lengths, edges;
  for (const auto& e : s.r2r) {
    for (const auto& i : e.instructions) words.push_back(countWords(i));
    edges.push_back(double(e.path.size()) - 1);
    if (e.distance) lengths.push_back(*e.distance);
  }
  nlohmann::json j = {{"vln_paths", s.r2r.size()},
                      {"vln_instructions", words.size()},
                      {"vln_words_per_instruction", mean(words)},
                      {"vln_path_length_m", mean(lengths)},
                      {"vln_path_edges", mean(edges)}};
  // NDH: per instance, and per whole dialog (the last instance of each game).
  std::map<long long, const NdhEntry*> last_of_game;
  std::vector<double> inst_words, planner_m, player_m;
  for (const auto& e : s.ndh) {
    double w = 0;
    for (const auto& d : e.dialog_history) w += countWords(d.message);
    inst_words.push_back(w);
    const long long game = e.extra.value("game_idx", -1LL);
    auto& slot = last_of_game[game];
    if (!slot || slot->dialog_history.size() < e.dialog_history.size()) slot = &e;
    auto git = graphs.find(e.scan);
    if (git != graphs.end()) {
      const NavGraph& g = *git->second;
      auto len = [&](const std::vector<std::string>& p) {
        std::vector<int> idx;
        for (const auto& v : p) idx.push_back(g.index(v));
        return geodesicPathLength(g, idx);
      };
      planner_m.push_back(len(e.planner_path));
      player_m.push_back(len(e.player_path));
    }
  }
  std::vector<double> dialog_words, dialog_turns, game_path_m;
  for (const auto& [game, e] : last_of_game) {
    double w = 0;
    for (const auto& d : e->dialog_history) w += countWords(d.message);
    dialog_words.push_back(w);
    dialog_turns.push_back(double(e->dialog_history.size()) / 2.0);
    auto git = graphs.find(e->scan);
    if (git != graphs.end()) {
      const NavGraph& g = *git->second;
      std::vector<int> idx;
      for (const auto& v : e->nav_history) idx.push_back(g.index(v));
      for (std::size_t k = 1; k < e->player_path.size(); ++k) idx.push_back(g.index(e->player_path[k]));
      game_path_m.push_back(geodesicPathLength(g, idx));
    }
  }
  j["ndh_dialogs"] = last_of_game.size();
  j["ndh_instances"] = s.ndh.size();
  j["ndh_words_per_instance"] = mean(inst_words);
  j["ndh_words_per_dialog"] = mean(dialog_words);
  j["ndh_turns_per_dialog"] = mean(dialog_turns);
  j["ndh_planner_path_m"] = mean(planner_m);
  j["ndh_player_path_m"] = mean(player_m);
  j["ndh_dialog_path_m"] = mean(game_path_m);
  return j;
}

void writeGeneratedTasks(const GeneratedTasks& t, const std::filesystem::path& out) {
  for (const auto& [name, s] : t.splits) {
    writeR2R(out / ("R2R_" + name + ".json"), s.r2r);
    writeNdh(out / ("NDH_" + name + ".json"), s.ndh);
  }
  writeVocab(out / "vocab_vln.txt", t.vocab_vln);
  writeVocab(out / "vocab_ndh.txt", t.vocab_ndh);
  writeVocab(out / "vocab_joint.txt", t.vocab_joint);
  writeJsonAtomic(out / "stats.json", t.stats);
}

}  // namespace emnav::sim

#include "agent/formats/task_episodes.h"

#include "assets/core/error.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>

namespace emnav::agent {

std::vector<std::string> taskTokens(const sim::Task& task, const TextOptions& text) {
  const int max_tokens = text.max_tokens;
  if (task.kind == sim::TaskKind::kVLN) {
    auto t = tokenize(task.instruction);
    if (max_tokens > 0 && int(t.size()) > max_tokens) t.resize(max_tokens);
    return t;
  }
  auto target = tokenize(sim::ndhInstructionText(task.target, {}));
  auto all = tokenize(sim::ndhReadText(task.target, task.dialog, text.ndh_inputs, text.newest_first));
  if (max_tokens <= 0 || int(all.size()) <= max_tokens) return all;
  if (text.newest_first) {
    all.resize(std::size_t(max_tokens));
    return all;
  }
  if (int(target.size()) >= max_tokens) {
    target.resize(max_tokens);
    return target;
  }
  // all = target tokens + dialog tokens: keep the target and the newest dialog tokens.
  std::vector<std::string> out = target;
  out.insert(out.end(), all.end() - (max_tokens - int(target.size())), all.end());
  return out;
}

Vocabulary buildRunVocabulary(const std::vector<std::vector<std::string>>& vln_texts,
                              const std::vector<std::vector<std::string>>& ndh_texts, int min_count) {
  std::vector<std::string> words;
  std::set<std::string> seen;
  for (const auto* texts : {&vln_texts, &ndh_texts}) {
    const Vocabulary v = Vocabulary::build(*texts, min_count);
    for (int i = 2; i < v.size(); ++i)
      if (seen.insert(v.word(i)).second) words.push_back(v.word(i));
  }
  return Vocabulary(words);
}

MixtureCounts mixtureCounts(double vln_fraction, int total) {
  if (!(vln_fraction >= 0 && vln_fraction <= 1))
    throw Error("--vln-fraction", "expected a fraction in [0, 1], got " + std::to_string(vln_fraction));
  if (total <= 0) throw Error("--total-paths", "expected a positive count, got " + std::to_string(total));
  MixtureCounts c;
  c.vln = int(std::lround(vln_fraction * total));
  c.ndh = total - c.vln;
  return c;
}

std::vector<std::size_t> sampleWithoutReplacement(std::size_t available, int count, std::uint64_t seed,
                                                  const std::string& what) {
  if (count < 0 || std::size_t(count) > available)
    throw Error(what, "the mixture asks for " + std::to_string(count) + " training episodes but only " +
                          std::to_string(available) + " exist");
  std::vector<std::size_t> idx(available);
  std::iota(idx.begin(), idx.end(), std::size_t(0));
  std::mt19937_64 rng(seed);
  std::shuffle(idx.begin(), idx.end(), rng);
  idx.resize(std::size_t(count));
  std::sort(idx.begin(), idx.end());
  return idx;
}

std::vector<Episode> makeEpisodes(const std::vector<sim::Task>& tasks, std::int64_t key_offset, const Vocabulary& vocab,
                                  const std::map<std::string, int>& house_ids, const TextOptions& text,
                                  int unknown_house) {
  std::vector<Episode> out;
  out.reserve(tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const auto& t = tasks[i];
    Episode e;
    e.id = t.id;
    e.task = t.kind == sim::TaskKind::kVLN ? Task::kVln : Task::kNdh;
    auto h = house_ids.find(t.scan);
    if (h != house_ids.end())
      e.house = h->second;
    else if (unknown_house >= 0)
      e.house = unknown_house;
    else
      throw Error("task " + t.id, "scan '" + t.scan + "' is not a training house");
    e.key = key_offset + std::int64_t(i);
    e.tokens = vocab.encode(taskTokens(t, text));
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace emnav::agent

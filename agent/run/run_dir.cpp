#include "agent/run/run_dir.h"

#include "assets/core/atomic_file.h"
#include "assets/core/error.h"

#include <sstream>

namespace fs = std::filesystem;

namespace emnav::agent {

namespace {

std::vector<nlohmann::json> readJsonLines(const fs::path& file) {
  std::vector<nlohmann::json> out;
  std::error_code ec;
  if (!fs::exists(file, ec)) return out;
  std::istringstream is(readFile(file));
  std::string line;
  for (int n = 1; std::getline(is, line); ++n) {
    if (line.empty()) continue;
    try {
      out.push_back(nlohmann::json::parse(line));
    } catch (const nlohmann::json::exception& e) {
      throw Error(file.string(), "line " + std::to_string(n) + ": " + e.what());
    }
  }
  return out;
}

void writeJsonLines(const fs::path& file, const std::vector<nlohmann::json>& lines) {
  std::string text;
  for (const auto& l : lines) text += l.dump() + "\n";
  writeFileAtomic(file, text);
}

// The settings a resumed run must share with its stored RunSpec: all but those that do not
// affect the parameters.
nlohmann::json resumeComparable(const RunSpec& s) {
  nlohmann::json j = toJson(s);
  for (const char* k : {"iterations", "eval_every", "checkpoint_every", "log_every", "progress"}) j.erase(k);
  j["train"].erase("threads");
  return j.flatten();
}

}  // namespace

fs::path RunDir::predictionFile(const std::string& split, const std::string& task, std::int64_t iteration) const {
  return root_ / "predictions" / (split + "_" + task + "_" + std::to_string(iteration) + ".json");
}

void RunDir::checkStart(bool resume) const {
  std::error_code ec;
  if (resume) {
    // A run killed before its first checkpoint resumes from iteration 0 (nothing to lose).
    if (!fs::is_regular_file(configFile(), ec))
      throw Error(configFile().string(), "--resume: not a training run (no config.json)");
  } else if (fs::exists(configFile(), ec)) {
    throw Error(root_.string(),
                "already holds a training run (config.json): pass --resume to continue it, or "
                "choose another --out");
  }
}

void RunDir::checkResumable(const RunSpec& spec, const Vocabulary& vocab) const {
  const fs::path config_file = configFile();
  const RunSpec stored = runSpecFromJson(readJson(config_file), config_file.string());
  const auto a = resumeComparable(stored), b = resumeComparable(spec);
  for (auto it = b.begin(); it != b.end(); ++it) {
    auto o = a.find(it.key());
    if (o == a.end() || *o != it.value())
      throw Error(config_file.string(), "--resume: '" + it.key() + "' is " + (o == a.end() ? "absent" : o->dump()) +
                                            " in the run but " + it.value().dump() + " now");
  }
  for (auto it = a.begin(); it != a.end(); ++it)
    if (!b.contains(it.key())) throw Error(config_file.string(), "--resume: '" + it.key() + "' is absent now");
  const fs::path vocab_file = vocabFile();
  const Vocabulary saved = Vocabulary::fromJson(readJson(vocab_file), vocab_file.string());
  if (saved.words() != vocab.words())
    throw Error(vocab_file.string(), "--resume: the training text gives a different vocabulary (" +
                                         std::to_string(vocab.size()) + " tokens vs " + std::to_string(saved.size()) +
                                         " saved): the task files changed");
}

void RunDir::keepLogsUpTo(std::int64_t iteration) {
  auto keep = [&](const fs::path& f) {
    std::vector<nlohmann::json> out;
    for (auto& l : readJsonLines(f))
      if (l.value("iteration", std::int64_t(0)) <= iteration) out.push_back(std::move(l));
    return out;
  };
  metrics_ = keep(root_ / "metrics.jsonl");
  train_ = keep(root_ / "train.jsonl");
}

void RunDir::write(const RunSpec& spec, const Vocabulary& vocab, const nlohmann::json& run_info) const {
  fs::create_directories(checkpointDir());
  fs::create_directories(root_ / "predictions");
  writeJsonAtomic(vocabFile(), vocab.toJson());
  writeJsonAtomic(root_ / "run_info.json", run_info);
  writeJsonLines(root_ / "metrics.jsonl", metrics_);
  writeJsonLines(root_ / "train.jsonl", train_);
  writeJsonAtomic(configFile(), toJson(spec));  // last: config.json marks a run, --resume reads the rest
}

void RunDir::appendMetrics(const std::vector<nlohmann::json>& lines) {
  metrics_.insert(metrics_.end(), lines.begin(), lines.end());
  writeJsonLines(root_ / "metrics.jsonl", metrics_);
}

void RunDir::appendTrain(nlohmann::json line) {
  train_.push_back(std::move(line));
  writeJsonLines(root_ / "train.jsonl", train_);
}

RunSpec readRunSpec(const fs::path& run_dir) {
  const fs::path config_file = RunDir(run_dir).configFile();
  std::error_code ec;
  if (!fs::is_regular_file(config_file, ec)) throw Error(config_file.string(), "not a training run (no config.json)");
  return runSpecFromJson(readJson(config_file), config_file.string());
}

}  // namespace emnav::agent

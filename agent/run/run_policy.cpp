#include "agent/run/run_policy.h"

#include "agent/run/run_evaluation.h"
#include "assets/core/error.h"

#include <map>

namespace emnav::agent {
namespace {

class RunPolicy : public sim::RolloutPolicy {
 public:
  RunPolicy(std::string name, std::vector<sim::PolicyEpisode> decoded) : name_(std::move(name)) {
    for (auto& e : decoded) by_id_[e.prediction.instr_id] = std::move(e);
  }
  std::string name() const override { return name_; }
  sim::PolicyEpisode act(const sim::Task& task, const sim::NavGraph&, std::size_t) const override {
    auto it = by_id_.find(task.id);
    if (it == by_id_.end()) throw Error(name_, "no decoded episode '" + task.id + "'");
    return it->second;
  }
  bool covers(const sim::Task& task) const override { return by_id_.count(task.id) > 0; }

 private:
  std::string name_;
  std::map<std::string, sim::PolicyEpisode> by_id_;
};

}  // namespace

std::unique_ptr<sim::RolloutPolicy> makeRunPolicy(const std::filesystem::path& run_dir,
                                                  const std::filesystem::path& task_file,
                                                  const std::string& checkpoint) {
  auto decoded = decodeTaskFile(run_dir, task_file, checkpoint);
  const auto name = run_dir.filename().empty() ? run_dir.parent_path().filename() : run_dir.filename();
  return std::make_unique<RunPolicy>("agent " + name.string() + " (" + checkpoint + ")", std::move(decoded));
}

}  // namespace emnav::agent

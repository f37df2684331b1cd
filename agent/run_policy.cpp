#include "agent/run_policy.h"

#include "agent/training_run.h"
#include "assets/error.h"

#include <map>

namespace emnav::agent {
namespace {

class RunPolicy : public sim::RolloutPolicy {
 public:
  RunPolicy(std::string name, const std::vector<sim::Prediction>& preds) : name_(std::move(name)) {
    for (const auto& p : preds) by_id_[p.instr_id] = p;
  }
  std::string name() const override { return name_; }
  sim::PolicyEpisode act(const sim::Task& task, const sim::NavGraph&, std::size_t) const override {
    auto it = by_id_.find(task.id);
    if (it == by_id_.end()) throw Error(name_, "no decoded episode '" + task.id + "'");
    sim::PolicyEpisode e;
    e.prediction = it->second;
    return e;
  }
  bool covers(const sim::Task& task) const override { return by_id_.count(task.id) > 0; }

 private:
  std::string name_;
  std::map<std::string, sim::Prediction> by_id_;
};

}  // namespace

std::unique_ptr<sim::RolloutPolicy> makeRunPolicy(const std::filesystem::path& run_dir,
                                                  const std::filesystem::path& task_file,
                                                  const std::string& checkpoint) {
  const auto preds = decodeTaskFile(run_dir, task_file, checkpoint);
  const auto name = run_dir.filename().empty() ? run_dir.parent_path().filename() : run_dir.filename();
  return std::make_unique<RunPolicy>("agent " + name.string() + " (" + checkpoint + ")", preds);
}

}  // namespace emnav::agent

// `emnav.load_tasks` and `emnav.evaluate`: the task readers and metrics `emnav eval` runs, so a
// Python caller gets the same numbers (PL, NE, SR, SPL, CLS, nDTW, NDH goal progress, ...).
#include "assets/core/error.h"
#include "sim/eval/baseline.h"
#include "sim/eval/metrics_eval.h"
#include "sim/nav/connectivity.h"
#include "sim/tasks/task.h"
#include "sim/tasks/task_predictions.h"
#include "tools/python/emnav_bindings.h"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>
#include <set>

namespace py = pybind11;

namespace emnav::python {
namespace {

// nlohmann::json to Python objects, through Python's json module (reports are small).
py::object toPython(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

}  // namespace

void bindEval(py::module_& m) {
  m.def(
      "load_tasks",
      [](const std::filesystem::path& file, const std::string& ndh_path) {
        sim::TaskFile tf;
        {
          py::gil_scoped_release free;
          tf = sim::loadTaskFile(file, sim::parseNdhPath(ndh_path));
        }
        py::list out;
        for (const auto& t : tf.tasks)
          out.append(py::dict(py::arg("id") = t.id, py::arg("kind") = sim::taskKindName(t.kind),
                              py::arg("scan") = t.scan, py::arg("start") = t.start, py::arg("heading") = t.heading,
                              py::arg("instruction") = t.instruction, py::arg("path") = t.path,
                              py::arg("goal_region") = t.goal_region));
        return out;
      },
      py::arg("file"), py::arg("ndh_path") = "planner",
      "an R2R or NDH (CVDN) task file as a list of episodes (NDH: ndh_path planner, player or trusted)");

  m.def(
      "evaluate",
      [](const std::filesystem::path& tasks, const std::filesystem::path& graphs,
         const std::optional<std::filesystem::path>& predictions, const std::optional<std::string>& baseline,
         std::uint64_t seed, double success_distance, const std::string& ndh_path, bool allow_missing,
         bool per_episode) {
        if (predictions.has_value() == baseline.has_value())
          throw Error("evaluate", "give exactly one of predictions=FILE or baseline=NAME");
        nlohmann::json j;
        {
          py::gil_scoped_release free;
          const sim::TaskFile tf = sim::loadTaskFile(tasks, sim::parseNdhPath(ndh_path));
          std::set<std::string> scans;
          for (const auto& t : tf.tasks) scans.insert(t.scan);
          const auto loaded = sim::loadGraphs(graphs, {scans.begin(), scans.end()});
          const sim::GraphMap map(loaded.begin(), loaded.end());
          sim::validateTaskFile(tf, map);
          std::vector<sim::Prediction> preds;
          std::string source;
          if (baseline) {
            sim::BaselineConfig bc;
            bc.seed = seed;
            preds = sim::runBaseline(sim::parseBaseline(*baseline), tf.tasks, map, bc);
            source = "baseline " + *baseline;
          } else {
            preds = sim::readPredictions(*predictions);
            source = predictions->string();
          }
          sim::MetricsConfig mc;
          mc.success_distance = success_distance;
          j = sim::reportToJson(sim::evaluatePredictions(tf.tasks, map, preds, source, mc, allow_missing), per_episode);
        }
        return toPython(j);
      },
      py::arg("tasks"), py::arg("graphs"), py::arg("predictions") = std::nullopt, py::arg("baseline") = std::nullopt,
      py::arg("seed") = 1u, py::arg("success_distance") = 3.0, py::arg("ndh_path") = "planner",
      py::arg("allow_missing") = false, py::arg("per_episode") = false,
      "the report `emnav eval --out` writes, as a dict: a predictions file (R2R / NDH format) or a baseline "
      "(stop, shortest, random) scored on a task file against the graphs in a folder");
}

}  // namespace emnav::python

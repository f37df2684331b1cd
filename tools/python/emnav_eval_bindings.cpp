// `emnav.load_features`, `emnav.load_tasks` and `emnav.evaluate`: the task readers and metrics `emnav eval` runs, so a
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

#include <fstream>
#include <optional>
#include <set>

namespace py = pybind11;

namespace emnav::python {
namespace {

// emnav's feature file (agent/formats/feature_file.h) as numpy reads it: the header's shape and offset
// for a read-only memmap, and the (scan, viewpoint) of each row.
py::tuple loadFeatures(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string(), "cannot open");
  std::uint64_t n = 0;
  in.read(reinterpret_cast<char*>(&n), 8);
  const auto size = std::filesystem::file_size(path);
  if (!in || n == 0 || n > size) throw Error(path.string(), "not an emnav feature file (no header)");
  std::string text(n, '\0');
  in.read(text.data(), std::streamsize(n));
  nlohmann::json h;
  try {
    h = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    throw Error(path.string(), "not an emnav feature file (its header is not JSON)");
  }
  if (h.value("format", "") != "emnav-features" || h.value("dtype", "") != "float32" || !h.contains("shape") ||
      h["shape"].size() != 3 || !h.contains("offset") || !h.contains("index"))
    throw Error(path.string(), "not an emnav feature file (format, dtype, shape, offset or index missing)");
  const auto shape = h["shape"].get<std::vector<std::uint64_t>>();
  const auto offset = h["offset"].get<std::uint64_t>();
  if (offset + shape[0] * shape[1] * shape[2] * 4 != size || h["index"].size() != shape[0])
    throw Error(path.string(), "truncated or inconsistent: the header's shape does not match the file's size");
  const py::object memmap = py::module_::import("numpy").attr("memmap")(
      path.string(), py::arg("dtype") = "<f4", py::arg("mode") = "r", py::arg("offset") = offset,
      py::arg("shape") = py::make_tuple(shape[0], shape[1], shape[2]));
  return py::make_tuple(memmap, h["index"].get<std::vector<std::pair<std::string, std::string>>>());
}

}  // namespace

void bindEval(py::module_& m) {
  m.def("load_features", &loadFeatures, py::arg("path"),
        "an `emnav features` file as (numpy memmap N x 36 x D float32, read-only; [(scan, viewpoint)] of each "
        "row)");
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

// The `emnav_agent` Python module: a trained run's policy, greedy decoding of a whole task
// file in batches (the code `emnav rollout --run` and `emnav evaluate` decode with), inference
// only. A module of its own because it loads LibTorch, which `import emnav` and `import
// MatterSim` must not. emnav's bad-input errors (one line) become ValueError.
#include "agent/run/run_evaluation.h"
#include "assets/core/error.h"
#include "tools/python/emnav_bindings.h"

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

namespace py = pybind11;

PYBIND11_MODULE(emnav_agent, m) {
  m.doc() = "emnav_agent: a trained run's policy, greedy decoding (inference; loads LibTorch)";
  emnav::python::translateErrors();
  m.def(
      "decode",
      [](const std::filesystem::path& run, const std::filesystem::path& tasks, const std::string& checkpoint) {
        std::vector<emnav::sim::PolicyEpisode> episodes;
        {
          py::gil_scoped_release free;
          episodes = emnav::agent::decodeTaskFile(run, tasks, checkpoint);
        }
        py::list out;
        for (const auto& e : episodes) {
          py::list trajectory, probabilities;
          for (const auto& s : e.prediction.trajectory)
            trajectory.append(py::make_tuple(s.viewpoint, s.heading, s.elevation));
          for (const auto& p : e.probabilities)
            probabilities.append(py::dict(py::arg("stop") = p.stop, py::arg("moves") = p.moves));
          out.append(py::dict(py::arg("instr_id") = e.prediction.instr_id, py::arg("trajectory") = trajectory,
                              py::arg("probabilities") = probabilities));
        }
        return out;
      },
      py::arg("run"), py::arg("tasks"), py::arg("checkpoint") = "selected",
      "greedy decoding of an R2R or NDH task file by a training run's checkpoint (selected = best.pt, best = "
      "best_<task>.pt, last, or a file): per episode instr_id, trajectory [(viewpoint, heading, elevation)] and "
      "the policy's probabilities at each step ({stop, moves: {viewpoint: p}})");
}

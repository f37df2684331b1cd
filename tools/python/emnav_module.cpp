// The `emnav` Python module: nav graphs in the Matterport connectivity format, their shortest
// paths and geodesic distances (the C++ NavGraph's, so the numbers equal the ones `emnav eval`
// uses); scenes, rendering and graph extraction (emnav_scene_bindings.cpp); the batch
// simulator (emnav_simulator_bindings.cpp); continuous motion
// (emnav_motion_bindings.cpp); feature files, task files and metrics (emnav_eval_bindings.cpp). Like `MatterSim`, it
// links no LibTorch. emnav's bad-input errors (emnav::Error, one line) become ValueError.
#include "assets/core/error.h"
#include "sim/nav/connectivity.h"
#include "sim/nav/nav_graph.h"
#include "tools/python/emnav_bindings.h"

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <map>

namespace py = pybind11;
using emnav::python::GraphPtr;
using emnav::sim::NavGraph;

namespace {

py::object distanceOrNone(float d) { return std::isfinite(d) ? py::object(py::float_(d)) : py::none(); }

}  // namespace

PYBIND11_MODULE(emnav, m) {
  m.doc() = "emnav: scenes, rendering, nav graphs, shortest paths, task files and metrics";
  emnav::python::translateErrors();

  py::class_<NavGraph, GraphPtr>(m, "NavGraph")
      .def_property_readonly("scan", &NavGraph::scan)
      .def("__len__", &NavGraph::size)
      .def_property_readonly("ids",
                             [](const NavGraph& g) {
                               std::vector<std::string> ids;
                               for (const auto& n : g.nodes()) ids.push_back(n.id);
                               return ids;
                             })
      .def("__contains__", &NavGraph::contains)
      .def(
          "position",
          [](const NavGraph& g, const std::string& id) {
            const auto& p = g.node(g.index(id)).position;
            return py::make_tuple(p.x(), p.y(), p.z());
          },
          "camera position (x, y, z) in metres")
      .def(
          "neighbors",
          [](const NavGraph& g, const std::string& id) {
            std::vector<std::string> out;
            for (const auto& nb : g.neighbors(g.index(id))) out.push_back(g.node(nb.node).id);
            return out;
          },
          "ids of the viewpoints joined to `id`")
      .def(
          "distance",
          [](const NavGraph& g, const std::string& a, const std::string& b) {
            return distanceOrNone(g.distance(a, b));
          },
          "geodesic distance in metres; None when unreachable")
      .def(
          "shortest_path",
          [](const NavGraph& g, const std::string& a, const std::string& b) { return g.shortestPath(a, b); },
          "viewpoint ids a..b inclusive; [] when unreachable")
      .def(
          "path_length",
          [](const NavGraph& g, const std::vector<std::string>& ids) {
            std::vector<int> path;
            for (const auto& id : ids) path.push_back(g.index(id));
            return g.pathLength(path);
          },
          "sum of euclidean steps along the ids");

  m.def(
      "load_graph",
      [](const std::filesystem::path& file) { return std::make_shared<NavGraph>(emnav::sim::readConnectivity(file)); },
      py::arg("file"), "reads a <scan>_connectivity.json", py::call_guard<py::gil_scoped_release>());
  m.def(
      "load_graphs",
      [](const std::filesystem::path& dir, const std::vector<std::string>& scans) {
        std::map<std::string, GraphPtr> out;
        for (auto& [scan, g] : emnav::sim::loadGraphs(dir, scans)) out[scan] = std::const_pointer_cast<NavGraph>(g);
        return out;
      },
      py::arg("dir"), py::arg("scans") = std::vector<std::string>{},
      "every <scan>_connectivity.json in dir (or only `scans`), by scan", py::call_guard<py::gil_scoped_release>());
  emnav::python::bindScenes(m);
  emnav::python::bindSimulator(m);
  emnav::python::bindMotion(m);
  emnav::python::bindEval(m);
}

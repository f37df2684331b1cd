// `emnav.Simulator`: the C++ batch simulator (sim/nav/simulator.h) with emnav's own objects
// (graphs and scenes loaded in Python) rather than MatterSim's folders and setters; the same
// stepping semantics as `MatterSim` (navigable[0] is the current viewpoint, discretized turns
// of 30 degrees, viewIndex = 12 * elevationIndex + headingIndex). Images are numpy views over
// a copy of the frame the state holds.
#include "assets/core/error.h"
#include "render/renderer.h"
#include "sim/nav/simulator.h"
#include "tools/python/emnav_bindings.h"

#include <pybind11/stl.h>

#include <cmath>
#include <memory>

namespace py = pybind11;

namespace emnav::python {
namespace {

py::dict location(const sim::NavigableLocation& l) {
  return py::dict(py::arg("viewpoint") = l.viewpointId,
                  py::arg("position") = py::make_tuple(l.point.x(), l.point.y(), l.point.z()),
                  py::arg("rel_heading") = l.rel_heading, py::arg("rel_elevation") = l.rel_elevation,
                  py::arg("rel_distance") = l.rel_distance);
}

py::dict stateDict(const sim::SimState& s, bool render) {
  py::list nav;
  for (const auto& l : s.navigableLocations) nav.append(location(l));
  py::dict d(py::arg("scan") = s.scanId, py::arg("step") = s.step, py::arg("location") = location(s.location),
             py::arg("heading") = s.heading, py::arg("elevation") = s.elevation, py::arg("view_index") = s.viewIndex,
             py::arg("navigable") = nav);
  if (render)
    for (auto [k, v] : frameArrays(std::make_shared<render::Frame>(s.view), render::kRGB | render::kDepth)) d[k] = v;
  return d;
}

}  // namespace

void bindSimulator(py::module_& m) {
  py::class_<sim::Simulator>(m, "Simulator")
      .def(py::init([](int batch_size, bool discretized, bool navigable_in_view_only, int width, int height,
                       float vfov_deg, bool render) {
             if (batch_size < 1) throw Error("Simulator", "batch_size must be >= 1");
             sim::SimulatorConfig c;
             c.batch_size = batch_size, c.discretized = discretized, c.navigable_in_view_only = navigable_in_view_only;
             c.camera = {width, height, float(vfov_deg * M_PI / 180.0)};
             c.render = render;
             c.render_options.outputs = render::kRGB | render::kDepth;
             return std::make_unique<sim::Simulator>(c);
           }),
           py::arg("batch_size") = 1, py::arg("discretized") = true, py::arg("navigable_in_view_only") = true,
           py::arg("width") = 640, py::arg("height") = 480, py::arg("vfov") = 60.0f, py::arg("render") = false,
           "the batch simulator; render=True fills each state's rgb (HxWx3 uint8 RGB) and depth (HxW float32 m)")
      .def(
          "add_scan",
          [](sim::Simulator& s, GraphPtr graph, std::shared_ptr<assets::Scene> scene) {
            std::shared_ptr<const render::Renderer> r;
            if (scene) r = render::makeRenderer(scene);
            s.addScan(graph, r);
          },
          py::arg("graph"), py::arg("scene") = nullptr, "registers a graph (and the scene it renders, if any)",
          py::call_guard<py::gil_scoped_release>())
      .def("new_episode", &sim::Simulator::newEpisode, py::arg("scans"), py::arg("viewpoints"), py::arg("headings"),
           py::arg("elevations"), py::call_guard<py::gil_scoped_release>())
      .def("make_action", &sim::Simulator::makeAction, py::arg("indices"), py::arg("headings"), py::arg("elevations"),
           "indices into each state's navigable (0 = stay), then turns", py::call_guard<py::gil_scoped_release>())
      .def(
          "get_state",
          [](sim::Simulator& s) {
            const std::vector<sim::SimState>* states = nullptr;
            {
              py::gil_scoped_release free;
              states = &s.getState();
            }
            py::list out;
            for (const auto& st : *states) out.append(stateDict(st, s.config().render));
            return out;
          },
          "per episode {scan, step, location, heading, elevation, view_index, navigable[, rgb, depth]}")
      .def(
          "candidates",
          [](const sim::Simulator& s, int i) {
            py::list out;
            for (const auto& c : s.candidates(i))
              out.append(py::dict(py::arg("viewpoint") = c.viewpointId, py::arg("point_id") = c.pointId,
                                  py::arg("heading") = c.heading, py::arg("elevation") = c.elevation,
                                  py::arg("distance") = c.distance));
            return out;
          },
          py::arg("i"), "episode i's panoramic candidates: every neighbour with its nearest of the 36 views");
}

}  // namespace emnav::python

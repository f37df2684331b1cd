// The `MatterSim` Python module: MatterSim's Python API (Anderson et al. 2018) over emnav's
// simulator, so existing VLN code runs unchanged. Links only emnav's sim and render
// libraries: importing it does not load LibTorch. Bad ids and sizes raise ValueError,
// calls out of order RuntimeError, each with a one-line message.
#include "tools/python/mattersim_simulator.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>

namespace py = pybind11;
using emnav::python::MatterSimulator;
using emnav::sim::NavigableLocation;
using emnav::sim::SimState;

namespace {

// MatterSim's images: H x W x 3 uint8 in BGR order (OpenCV's), a fresh array per access.
py::array_t<std::uint8_t> bgr(const SimState& s) {
  const auto& im = s.view.rgb;
  py::array_t<std::uint8_t> out({std::max(im.height, 0), std::max(im.width, 0), 3});
  std::uint8_t* o = out.mutable_data();
  for (std::size_t p = 0; p + 2 < im.data.size(); p += 3)
    o[p] = im.data[p + 2], o[p + 1] = im.data[p + 1], o[p + 2] = im.data[p];
  return out;
}

// MatterSim's depth: H x W x 1 uint16 in units of 0.25 mm (0 = no hit or too far).
py::array_t<std::uint16_t> depth(const SimState& s) {
  const auto& im = s.view.depth;
  py::array_t<std::uint16_t> out({std::max(im.height, 0), std::max(im.width, 0), 1});
  std::uint16_t* o = out.mutable_data();
  for (std::size_t p = 0; p < im.data.size(); ++p) {
    const float q = im.data[p] * 4000.0f;
    o[p] = std::isfinite(q) && q > 0 && q < 65535.0f ? std::uint16_t(std::lround(q)) : 0;
  }
  return out;
}

}  // namespace

PYBIND11_MODULE(MatterSim, m) {
  m.doc() = "MatterSim's Python API over emnav's simulator";

  py::class_<NavigableLocation>(m, "ViewPoint")
      .def_readonly("viewpointId", &NavigableLocation::viewpointId)
      .def_readonly("ix", &NavigableLocation::node)
      .def_property_readonly("x", [](const NavigableLocation& l) { return double(l.point.x()); })
      .def_property_readonly("y", [](const NavigableLocation& l) { return double(l.point.y()); })
      .def_property_readonly("z", [](const NavigableLocation& l) { return double(l.point.z()); })
      .def_readonly("rel_heading", &NavigableLocation::rel_heading)
      .def_readonly("rel_elevation", &NavigableLocation::rel_elevation)
      .def_readonly("rel_distance", &NavigableLocation::rel_distance)
      .def("__repr__", [](const NavigableLocation& l) { return "<MatterSim.ViewPoint " + l.viewpointId + ">"; });

  py::class_<SimState>(m, "SimState")
      .def_readonly("scanId", &SimState::scanId)
      .def_readonly("step", &SimState::step)
      .def_readonly("location", &SimState::location)
      .def_readonly("heading", &SimState::heading)
      .def_readonly("elevation", &SimState::elevation)
      .def_readonly("viewIndex", &SimState::viewIndex)
      .def_readonly("navigableLocations", &SimState::navigableLocations)
      .def_property_readonly("rgb", &bgr)
      .def_property_readonly("depth", &depth);

  py::class_<MatterSimulator>(m, "Simulator")
      .def(py::init<>())
      .def("setDatasetPath", &MatterSimulator::setDatasetPath)
      .def("setNavGraphPath", &MatterSimulator::setNavGraphPath)
      .def("setCameraResolution", &MatterSimulator::setCameraResolution)
      .def("setCameraVFOV", &MatterSimulator::setCameraVFOV)
      .def("setElevationLimits", &MatterSimulator::setElevationLimits)
      .def("setDiscretizedViewingAngles", &MatterSimulator::setDiscretizedViewingAngles)
      .def("setRenderingEnabled", &MatterSimulator::setRenderingEnabled)
      .def("setDepthEnabled", &MatterSimulator::setDepthEnabled)
      .def("setRestrictedNavigation", &MatterSimulator::setRestrictedNavigation)
      .def("setPreloadingEnabled", &MatterSimulator::setPreloadingEnabled)
      .def("setBatchSize", &MatterSimulator::setBatchSize)
      .def("setCacheSize", &MatterSimulator::setCacheSize)
      .def("initialize", &MatterSimulator::initialize)
      .def("init", &MatterSimulator::initialize)  // MatterSim before v0.2
      .def("close", &MatterSimulator::close)
      .def("newEpisode", &MatterSimulator::newEpisode, py::arg("scanIds"), py::arg("viewpointIds"), py::arg("headings"),
           py::arg("elevations"), py::call_guard<py::gil_scoped_release>())
      // MatterSim before v0.2: one episode, plain values.
      .def(
          "newEpisode",
          [](MatterSimulator& s, const std::string& scan, const std::string& vp, double h, double e) {
            s.newEpisode({scan}, {vp}, {h}, {e});
          },
          py::call_guard<py::gil_scoped_release>())
      .def("makeAction", &MatterSimulator::makeAction, py::arg("indices"), py::arg("headings"), py::arg("elevations"),
           py::call_guard<py::gil_scoped_release>())
      .def(
          "makeAction", [](MatterSimulator& s, int index, double h, double e) { s.makeAction({index}, {h}, {e}); },
          py::call_guard<py::gil_scoped_release>())
      .def(
          "getState", [](MatterSimulator& s) { return s.copyStates(); }, py::call_guard<py::gil_scoped_release>())
      // Not MatterSim's: tools/python/bench_mattersim.py's loop in C++, its baseline.
      .def("_benchmarkLoop", &MatterSimulator::benchmarkLoop, py::arg("seconds"), py::arg("seed") = 1u,
           py::call_guard<py::gil_scoped_release>());
}

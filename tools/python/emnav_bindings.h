// The parts of the `emnav` Python module, each binding one area (emnav_module.cpp calls them
// after registering NavGraph, which several return).
#pragma once

#include "assets/core/error.h"
#include "render/renderer.h"
#include "sim/nav/nav_graph.h"

#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

#include <memory>

namespace emnav::python {

// pybind11 holders are non-const; the module never mutates a graph.
using GraphPtr = std::shared_ptr<sim::NavGraph>;

// emnav's bad-input errors (emnav::Error, one line) become ValueError, for every module.
inline void translateErrors() {
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
}

// nlohmann::json to Python objects and back, through Python's json module (settings and
// reports are small). fromPython: a value json.dumps cannot write is a ValueError.
inline pybind11::object toPython(const nlohmann::json& j) {
  return pybind11::module_::import("json").attr("loads")(j.dump());
}
inline nlohmann::json fromPython(const pybind11::handle& v, const std::string& where) {
  try {
    return nlohmann::json::parse(pybind11::module_::import("json").attr("dumps")(v).cast<std::string>());
  } catch (const pybind11::error_already_set& e) {
    throw Error(where, std::string("not a JSON value: ") + e.what());
  }
}

// A frame's images as numpy arrays over its own buffers (no copy; each array keeps the frame
// alive): rgb H x W x 3 uint8 (RGB order), depth H x W float32 metres, object / category /
// region H x W int32, the outputs asked for (render::Output bits).
pybind11::dict frameArrays(std::shared_ptr<render::Frame> f, unsigned outputs);

// Scenes (load_scene), rendering into numpy arrays (Renderer.render / panorama, the GIL
// released), graph extraction (build_graph) and writing (save_graph).
void bindScenes(pybind11::module_& m);
// The batch simulator (Simulator).
void bindSimulator(pybind11::module_& m);
// Continuous motion (ContinuousAgent).
void bindMotion(pybind11::module_& m);
// Task files and metrics: evaluate(), the numbers of `emnav eval --out`.
void bindEval(pybind11::module_& m);

}  // namespace emnav::python

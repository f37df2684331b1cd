// The parts of the `emnav` Python module, each binding one area (emnav_module.cpp calls them
// after registering NavGraph, which several return).
#pragma once

#include "sim/nav/nav_graph.h"

#include <pybind11/pybind11.h>

#include <memory>

namespace emnav::python {

// pybind11 holders are non-const; the module never mutates a graph.
using GraphPtr = std::shared_ptr<sim::NavGraph>;

// Scenes (load_scene), rendering into numpy arrays (Renderer.render / panorama, the GIL
// released), graph extraction (build_graph) and writing (save_graph).
void bindScenes(pybind11::module_& m);
// Continuous motion (ContinuousAgent).
void bindMotion(pybind11::module_& m);
// Task files and metrics: evaluate(), the numbers of `emnav eval --out`.
void bindEval(pybind11::module_& m);

}  // namespace emnav::python

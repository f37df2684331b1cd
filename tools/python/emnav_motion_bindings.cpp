// `emnav.ContinuousAgent`: continuous motion in a scene (sim/nav/continuous_agent.h, as
// VLN-CE): a capsule that walks under Bullet collision, slides along walls, follows the floor
// and climbs stairs. One agent per Python thread (its physics world is not thread-safe).
#include "sim/nav/continuous_agent.h"
#include "tools/python/emnav_bindings.h"

#include <pybind11/stl.h>

#include <memory>

namespace py = pybind11;

namespace emnav::python {
namespace {

// The agent with the physics world it walks in.
struct PyAgent {
  explicit PyAgent(const assets::Scene& scene)
      : world(std::make_shared<const sim::CollisionMesh>(scene)), agent(world) {}
  sim::PhysicsWorld world;
  sim::ContinuousAgent agent;
};

py::tuple tuple3(const sim::Vec3& v) { return py::make_tuple(v.x(), v.y(), v.z()); }

}  // namespace

void bindMotion(py::module_& m) {
  py::class_<PyAgent>(m, "ContinuousAgent")
      .def(py::init([](std::shared_ptr<assets::Scene> scene) {
             py::gil_scoped_release free;
             return std::make_unique<PyAgent>(*scene);
           }),
           py::arg("scene"), "an agent capsule (emnav's default body) in the scene; place it with reset()")
      .def(
          "reset",
          [](PyAgent& a, const std::array<float, 3>& p, float heading) {
            a.agent.reset(sim::Vec3(p[0], p[1], p[2]), heading);
          },
          py::arg("position"), py::arg("heading") = 0.0f,
          "stands on the floor under position (x, y, z); ValueError when there is none or the agent does not fit")
      .def(
          "move_forward",
          [](PyAgent& a, float metres) {
            sim::MoveResult r;
            {
              py::gil_scoped_release free;
              r = a.agent.moveForward(metres);
            }
            return py::dict(py::arg("moved") = r.moved, py::arg("collided") = r.collided,
                            py::arg("blocked") = r.blocked);
          },
          py::arg("metres"), "walks along the heading (negative: backwards): {moved, collided, blocked}")
      .def(
          "turn", [](PyAgent& a, float radians) { a.agent.turn(radians); }, py::arg("radians"),
          "turns clockwise (MatterSim's heading convention)")
      .def_property_readonly("floor_point", [](const PyAgent& a) { return tuple3(a.agent.floorPoint()); })
      .def_property_readonly("camera", [](const PyAgent& a) { return tuple3(a.agent.camera()); })
      .def_property_readonly("heading", [](const PyAgent& a) { return a.agent.heading(); })
      .def(
          "snap",
          [](const PyAgent& a, const sim::NavGraph& g) -> py::object {
            const int n = a.agent.snap(g);
            return n < 0 ? py::object(py::none()) : py::object(py::str(g.node(n).id));
          },
          py::arg("graph"), "the id of the nearest node on the agent's floor, or None");
}

}  // namespace emnav::python

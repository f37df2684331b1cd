// `emnav.load_scene`, `emnav.Renderer`, `emnav.build_graph`, `emnav.save_graph`. Rendered
// images are numpy arrays over the C++ frame's own buffers (no copy): each array keeps the
// frame alive through a capsule.
#include "assets/core/error.h"
#include "assets/importer.h"
#include "render/output_list.h"
#include "render/panorama.h"
#include "render/renderer.h"
#include "sim/nav/connectivity.h"
#include "sim/nav/graph_builder.h"
#include "tools/python/emnav_bindings.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <memory>
#include <string>

namespace py = pybind11;

namespace emnav::python {
namespace {

using assets::ScenePtr;

// A numpy view of `data` (shape `shape`) that owns `owner`.
template <class T>
py::array view(const std::shared_ptr<render::Frame>& owner, const T* data, std::vector<py::ssize_t> shape) {
  auto* keep = new std::shared_ptr<render::Frame>(owner);
  py::capsule base(keep, [](void* p) { delete static_cast<std::shared_ptr<render::Frame>*>(p); });
  return py::array_t<T>(shape, data, base);
}

}  // namespace

py::dict frameArrays(std::shared_ptr<render::Frame> f, unsigned outputs) {
  py::dict d;
  if (outputs & render::kRGB) d["rgb"] = view(f, f->rgb.data.data(), {f->rgb.height, f->rgb.width, 3});
  if (outputs & render::kDepth) d["depth"] = view(f, f->depth.data.data(), {f->depth.height, f->depth.width});
  if (outputs & render::kSemantic) {
    d["object"] = view(f, f->object.data.data(), {f->object.height, f->object.width});
    d["category"] = view(f, f->category.data.data(), {f->category.height, f->category.width});
    d["region"] = view(f, f->region.data.data(), {f->region.height, f->region.width});
  }
  return d;
}

namespace {

class PyRenderer {
 public:
  PyRenderer(ScenePtr scene, const std::string& backend, int threads)
      : scene_(std::move(scene)), r_(render::makeRenderer(scene_, {backend, threads})) {}
  std::string backend() const { return r_->name(); }

  py::dict render(const std::array<float, 3>& position, float heading, float elevation, int width, int height,
                  float vfov_deg, const std::string& outputs) const {
    const unsigned o = render::parseOutputs(outputs, "outputs");
    const render::Intrinsics k = intrinsics(width, height, vfov_deg);
    auto f = std::make_shared<render::Frame>();
    {
      py::gil_scoped_release free;
      r_->render({render::Vec3(position[0], position[1], position[2]), heading, elevation}, k, {o, true}, *f);
    }
    return frameArrays(f, o);
  }

  // The 36 R2R views (viewIndex = 12 * elevationIndex + headingIndex), each a dict as render().
  py::list panorama(const std::array<float, 3>& position, int width, int height, float vfov_deg,
                    const std::string& outputs) const {
    const unsigned o = render::parseOutputs(outputs, "outputs");
    render::Panorama p;
    {
      py::gil_scoped_release free;
      p = render::renderPanorama(*r_, render::Vec3(position[0], position[1], position[2]),
                                 intrinsics(width, height, vfov_deg), {o, true});
    }
    py::list views;
    for (auto& v : p.views) views.append(frameArrays(std::make_shared<render::Frame>(std::move(v)), o));
    return views;
  }

 private:
  static render::Intrinsics intrinsics(int width, int height, float vfov_deg) {
    if (width < 1 || height < 1 || width > 8192 || height > 8192)
      throw Error("render",
                  "image size " + std::to_string(width) + "x" + std::to_string(height) + " out of range (1..8192)");
    if (!(vfov_deg > 1 && vfov_deg < 179)) throw Error("render", "vfov must be in (1, 179) degrees");
    return {width, height, float(vfov_deg * M_PI / 180.0)};
  }
  ScenePtr scene_;
  std::unique_ptr<render::Renderer> r_;
};

}  // namespace

void bindScenes(py::module_& m) {
  // The scene is immutable once loaded; the holder is non-const for pybind11.
  py::class_<assets::Scene, std::shared_ptr<assets::Scene>>(m, "Scene")
      .def_property_readonly("triangles", &assets::Scene::triangleCount)
      .def_property_readonly("bounds",
                             [](const assets::Scene& s) {
                               const auto b = s.bounds();
                               return py::make_tuple(py::make_tuple(b.min.x(), b.min.y(), b.min.z()),
                                                     py::make_tuple(b.max.x(), b.max.y(), b.max.z()));
                             })
      .def_property_readonly("categories", [](const assets::Scene& s) { return s.categories; })
      .def_property_readonly("objects",
                             [](const assets::Scene& s) {
                               py::list out;
                               for (const auto& o : s.objects)
                                 out.append(py::dict(py::arg("id") = o.id, py::arg("name") = o.name,
                                                     py::arg("category") = s.categories[std::size_t(o.category)]));
                               return out;
                             })
      .def_property_readonly("regions", [](const assets::Scene& s) {
        py::list out;
        for (const auto& r : s.regions)
          out.append(py::dict(py::arg("id") = r.id, py::arg("name") = r.name, py::arg("label") = r.label,
                              py::arg("level") = r.level, py::arg("floor_z") = r.floor_z, py::arg("area") = r.area()));
        return out;
      });

  m.def(
      "load_scene",
      [](const std::filesystem::path& path, const std::string& up, float scale) {
        assets::ImportOptions o;
        o.up = up, o.scale = scale;
        return std::make_shared<assets::Scene>(assets::loadScene(path, o));
      },
      py::arg("path"), py::arg("up") = "auto", py::arg("scale") = 1.0f,
      "a mesh any format assimp reads (an emnav house.glb with its semantics sidecar too); z up, metres",
      py::call_guard<py::gil_scoped_release>());

  py::class_<PyRenderer>(m, "Renderer")
      .def(py::init([](std::shared_ptr<assets::Scene> scene, const std::string& backend, int threads) {
             return std::make_unique<PyRenderer>(std::move(scene), backend, threads);
           }),
           py::arg("scene"), py::arg("backend") = "embree", py::arg("threads") = 0,
           "backend: embree (ray casting) or osmesa; threads: 0 = all cores")
      .def_property_readonly("backend", &PyRenderer::backend)
      .def("render", &PyRenderer::render, py::arg("position"), py::arg("heading") = 0.0f, py::arg("elevation") = 0.0f,
           py::arg("width") = 640, py::arg("height") = 480, py::arg("vfov") = 60.0f,
           py::arg("outputs") = "rgb,depth,semantic",
           "one view from a camera position (x, y, z); heading radians clockwise from +y, elevation "
           "radians up; returns {rgb: HxWx3 uint8, depth: HxW float32 m, object/category/region: HxW int32}")
      .def("panorama", &PyRenderer::panorama, py::arg("position"), py::arg("width") = 640, py::arg("height") = 480,
           py::arg("vfov") = 60.0f, py::arg("outputs") = "rgb,depth,semantic",
           "the 36 R2R views (viewIndex = 12 * elevationIndex + headingIndex), each a dict as render()");

  m.def(
      "build_graph",
      [](std::shared_ptr<assets::Scene> scene, const std::string& scan, const py::kwargs& settings) {
        // The settings are GraphBuilderConfig's field list (its JSON keys, ranges and choices),
        // as `emnav graph` and house.json's graph_settings take them.
        sim::GraphBuilderConfig cfg;
        readFields(fromPython(settings, "build_graph"), "build_graph", cfg);
        cfg.scan = scan;
        py::gil_scoped_release release;
        return std::make_shared<sim::NavGraph>(sim::buildNavGraph(*scene, cfg));
      },
      py::arg("scene"), py::arg("scan"),
      "the nav graph `emnav graph` extracts (same settings, same graph); settings as keywords, e.g. "
      "spacing=2.0, cover_ratio=0.44, agent={'radius': 0.2} (emnav.graph_settings() lists them)");
  m.def(
      "graph_settings", [] { return toPython(sim::GraphBuilderConfig{}.toJson()); },
      "the graph builder's settings and their defaults, as build_graph and house.json's graph_settings take them");
  m.def(
      "save_graph", [](const sim::NavGraph& g, const std::filesystem::path& dir) { sim::writeGraph(g, dir); },
      py::arg("graph"), py::arg("dir"), "writes DIR/<scan>_connectivity.json (and emnav's sidecar)",
      py::call_guard<py::gil_scoped_release>());
}

}  // namespace emnav::python

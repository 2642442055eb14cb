// embed(): the smooth surface of every component, its report as JSON text, evaluate() at mesh
// points and the tessellation.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>

#include "bindings.h"
#include "convert.h"
#include "manifold_uv/embed/component_embedding.h"
#include "manifold_uv/embed/embed_report.h"
#include "manifold_uv/embed/tessellation.h"
#include "manifold_uv/error.h"

namespace py = pybind11;

namespace manifold_uv::python {
namespace {

py::array_t<double> vectors(const std::vector<Eigen::Vector3d>& v) {
  py::array_t<double> out({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}});
  double* d = out.mutable_data();
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 3; ++k) d[3 * i + k] = v[i][k];
  return out;
}

py::dict evaluate(const ComponentEmbedding& e, const Indices& triangles, const Positions& bary) {
  if (triangles.ndim() != 1 || bary.ndim() != 2 || bary.shape(1) != 3 ||
      bary.shape(0) != triangles.shape(0))
    throw std::invalid_argument("evaluate needs triangles (K,) and bary (K, 3)");
  const py::ssize_t K = triangles.shape(0);
  std::vector<SurfacePoint> points(K);
  {
    py::gil_scoped_release release;
    const int* t = triangles.data();
    const double* b = bary.data();
    for (py::ssize_t k = 0; k < K; ++k)
      points[k] = e.evaluate(t[k], {b[3 * k], b[3 * k + 1], b[3 * k + 2]});
  }
  std::vector<Eigen::Vector3d> position(K), normal(K), d1(K), d2(K);
  py::array_t<double> gaussian(K), mean(K), k1(K), k2(K), area_element(K);
  for (py::ssize_t k = 0; k < K; ++k) {
    position[k] = points[k].position;
    normal[k] = points[k].normal;
    d1[k] = points[k].d1;
    d2[k] = points[k].d2;
    gaussian.mutable_data()[k] = points[k].gaussian;
    mean.mutable_data()[k] = points[k].mean;
    k1.mutable_data()[k] = points[k].k1;
    k2.mutable_data()[k] = points[k].k2;
    area_element.mutable_data()[k] = points[k].area_element;
  }
  py::dict out;
  out["position"] = vectors(position);
  out["normal"] = vectors(normal);
  out["gaussian"] = gaussian;
  out["mean"] = mean;
  out["k1"] = k1;
  out["k2"] = k2;
  out["d1"] = vectors(d1);
  out["d2"] = vectors(d2);
  out["area_element"] = area_element;
  return out;
}

}  // namespace

void bind_embed(py::module_& m) {
  py::class_<ComponentEmbedding, std::shared_ptr<ComponentEmbedding>>(m, "ComponentEmbedding")
      .def_property_readonly("report_json",
                             [](const ComponentEmbedding& e) { return to_json(e).dump(); })
      .def_property_readonly("triangle_count",
                             [](const ComponentEmbedding& e) { return e.map.triangles.size(); })
      .def_property_readonly("has_surface",
                             [](const ComponentEmbedding& e) { return e.surface != nullptr; })
      .def_property_readonly(
          "triangles",
          [](const ComponentEmbedding& e) {
            py::array_t<int> out(
                {static_cast<py::ssize_t>(e.map.triangles.size()), py::ssize_t{3}});
            for (std::size_t t = 0; t < e.map.triangles.size(); ++t)
              for (int k = 0; k < 3; ++k) out.mutable_data()[3 * t + k] = e.map.triangles[t][k];
            return out;
          })
      .def("evaluate", &evaluate, py::arg("triangles"), py::arg("bary"))
      .def(
          "tessellate",
          [](const ComponentEmbedding& e, int k) {
            if (!e.surface) throw InputError("the component has no smooth surface: " + e.failure);
            Tessellation t;
            {
              py::gil_scoped_release release;
              t = tessellate(*e.surface, e.map, k, e.refinement.get());
            }
            py::array_t<int> tris({static_cast<py::ssize_t>(t.triangles.size()), py::ssize_t{3}});
            for (std::size_t i = 0; i < t.triangles.size(); ++i)
              for (int q = 0; q < 3; ++q) tris.mutable_data()[3 * i + q] = t.triangles[i][q];
            return py::make_tuple(vectors(t.positions), vectors(t.normals), tris);
          },
          py::arg("k"));

  m.def(
      "embed",
      [](const Positions& V, const Indices& loop_vertices, const Indices& face_sizes,
         const std::string& method, const std::string& cap_holes, int refine_levels) {
        if (refine_levels < 0)
          throw InputError("refine_levels must be 0 or more, got " + std::to_string(refine_levels));
        EmbedOptions options;
        options.refine_max_levels = refine_levels;
        options.method = embed_method_from_string(method);
        options.map.cap_holes = cap_holes_from_string(cap_holes);
        const PolygonMesh mesh = to_polygon_mesh(V, loop_vertices, face_sizes);
        MeshEmbedding result;
        {
          py::gil_scoped_release release;
          result = embed(mesh, options);
        }
        py::list components;
        for (auto& c : result.components)
          components.append(std::make_shared<ComponentEmbedding>(std::move(c)));
        result.components.clear();
        return py::make_tuple(to_json(result).dump(), components);
      },
      py::arg("V"), py::arg("loop_vertices"), py::arg("face_sizes"), py::arg("method") = "spline",
      py::arg("cap_holes") = "auto", py::arg("refine_levels") = EmbedOptions{}.refine_max_levels,
      "Smooth surface of every component: (report json text without components, "
      "[ComponentEmbedding]).");
}

}  // namespace manifold_uv::python

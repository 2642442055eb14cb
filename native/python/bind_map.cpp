// parameterize(): the map of every component, its report as JSON text and its arrays.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>

#include "bindings.h"
#include "convert.h"
#include "manifold_uv/map/parameterization.h"
#include "manifold_uv/report/map_report.h"

namespace py = pybind11;

namespace manifold_uv::python {
namespace {

// A (rows, cols...) float64 array from packed doubles.
py::array_t<double> doubles(const double* data, std::vector<py::ssize_t> shape) {
  py::array_t<double> out(shape);
  std::copy(data, data + out.size(), out.mutable_data());
  return out;
}

template <typename Vec>
py::array_t<double> rows(const std::vector<Vec>& v, std::vector<py::ssize_t> shape) {
  static_assert(sizeof(Vec) % sizeof(double) == 0, "rows of doubles");
  shape.insert(shape.begin(), static_cast<py::ssize_t>(v.size()));
  return doubles(reinterpret_cast<const double*>(v.data()), shape);
}

template <std::size_t N>
py::array_t<int> int_rows(const std::vector<std::array<int, N>>& v) {
  py::array_t<int> out({static_cast<py::ssize_t>(v.size()), static_cast<py::ssize_t>(N)});
  std::copy(v.data()->data(), v.data()->data() + v.size() * N, out.mutable_data());
  return out;
}

}  // namespace

void bind_map(py::module_& m) {
  py::class_<ComponentMap, std::shared_ptr<ComponentMap>>(m, "ComponentMap")
      .def_property_readonly("report_json", [](const ComponentMap& c) { return to_json(c).dump(); })
      .def_property_readonly("triangles", [](const ComponentMap& c) { return int_rows(c.triangles); })
      .def_property_readonly("triangle_face", [](const ComponentMap& c) { return to_numpy(c.triangle_face); })
      .def_property_readonly("triangle_corner", [](const ComponentMap& c) { return int_rows(c.triangle_corner); })
      .def_property_readonly("triangle_chart", [](const ComponentMap& c) { return to_numpy(c.triangle_chart); })
      .def_property_readonly("corner_st", [](const ComponentMap& c) { return rows(c.corner_st, {3, 2}); })
      .def_property_readonly("chart_st", [](const ComponentMap& c) {
        return doubles(c.chart_st.data(), {static_cast<py::ssize_t>(c.triangles.size()), 3, c.charts, 2});
      })
      .def_property_readonly("corner_canonical", [](const ComponentMap& c) { return rows(c.corner_canonical, {3, 3}); })
      .def_property_readonly("vertex_ids", [](const ComponentMap& c) { return to_numpy(c.vertex_ids); })
      .def_property_readonly("vertex_canonical", [](const ComponentMap& c) { return rows(c.vertex_canonical, {3}); })
      .def_property_readonly("area_ratio", [](const ComponentMap& c) { return rows(c.distortion.area_ratio, {}); })
      .def_property_readonly("conformal", [](const ComponentMap& c) { return rows(c.distortion.conformal, {}); })
      .def("locate", [](const ComponentMap& c, const Positions& P) {
        if (P.ndim() != 2 || P.shape(1) != 3) throw std::invalid_argument("P should be a (K, 3) array");
        const py::ssize_t K = P.shape(0);
        py::array_t<int> tri(K);
        py::array_t<double> bary({K, py::ssize_t{3}});
        auto p = P.unchecked<2>();
        for (py::ssize_t k = 0; k < K; ++k) {
          const auto [t, b] = c.inverse ? c.inverse->locate({p(k, 0), p(k, 1), p(k, 2)})
                                        : std::pair<int, Eigen::Vector3d>{-1, Eigen::Vector3d::Constant(NAN)};
          tri.mutable_data()[k] = t;
          for (int i = 0; i < 3; ++i) bary.mutable_data()[3 * k + i] = b[i];
        }
        return py::make_tuple(tri, bary);
      });

  m.def(
      "parameterize",
      [](const Positions& V, const Indices& loop_vertices, const Indices& face_sizes, const std::string& cap_holes,
         int texture_size, int padding) {
        MapOptions options;
        options.cap_holes = cap_holes_from_string(cap_holes);
        options.pack = {texture_size, padding};
        const PolygonMesh mesh = to_polygon_mesh(V, loop_vertices, face_sizes);
        Parameterization p;
        {
          py::gil_scoped_release release;
          p = parameterize(mesh, options);
        }
        py::list components;
        for (auto& c : p.components) components.append(std::make_shared<ComponentMap>(std::move(c)));
        py::dict arrays;
        arrays["corner_atlas_uv"] = rows(p.corner_atlas_uv, {2});
        arrays["face_component"] = to_numpy(p.face_component);
        arrays["face_partition"] = to_numpy(p.face_partition);
        p.components.clear();
        return py::make_tuple(to_json(p).dump(), components, arrays);
      },
      py::arg("V"), py::arg("loop_vertices"), py::arg("face_sizes"), py::arg("cap_holes") = "auto",
      py::arg("texture_size") = 1024, py::arg("padding") = 4,
      "Map of every component: (report json text without components, [ComponentMap], arrays).");
}

}  // namespace manifold_uv::python

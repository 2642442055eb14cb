// The input mesh's OpenSubdiv limit surface: its scheme and closest points on it, for the
// add-on's per-point distance to the limit (Compare with OpenSubdiv Limit).
#include <pybind11/numpy.h>

#include <memory>

#include "bindings.h"
#include "convert.h"
#include "manifold_uv/embed/limit_surface.h"

namespace py = pybind11;

namespace manifold_uv::python {

void bind_limit(py::module_& m) {
  py::class_<LimitSurface>(m, "LimitSurface")
      .def(py::init([](const Positions& V, const Indices& loop_vertices, const Indices& face_sizes) {
             return std::make_unique<LimitSurface>(to_polygon_mesh(V, loop_vertices, face_sizes));
           }),
           py::arg("V"), py::arg("loop_vertices"), py::arg("face_sizes"))
      .def_property_readonly("scheme", &LimitSurface::scheme)
      .def_property_readonly("face_count", &LimitSurface::face_count)
      .def(
          "closest_points",
          [](const LimitSurface& limit, const Positions& P) {
            if (P.ndim() != 2 || P.shape(1) != 3) throw std::invalid_argument("P should be a (K, 3) array");
            const py::ssize_t K = P.shape(0);
            std::vector<Eigen::Vector3d> points(K);
            const double* p = P.data();
            for (py::ssize_t k = 0; k < K; ++k) points[k] = {p[3 * k], p[3 * k + 1], p[3 * k + 2]};
            // The surface caches patches and is not thread-safe: the GIL stays held.
            const std::vector<ClosestPoint> feet = limit.closest_points(points);
            py::array_t<double> distance(K), uv({K, py::ssize_t{2}});
            py::array_t<int> face(K);
            for (py::ssize_t k = 0; k < K; ++k) {
              distance.mutable_data()[k] = feet[k].distance;
              face.mutable_data()[k] = feet[k].face;
              uv.mutable_data()[2 * k] = feet[k].u;
              uv.mutable_data()[2 * k + 1] = feet[k].v;
            }
            return py::make_tuple(distance, face, uv);
          },
          py::arg("P"), "(distance (K,) in mesh units, face (K,), uv (K,2)) of the foot points of P (K,3).");

}

}  // namespace manifold_uv::python

// The atlas stage for Python: numpy arrays in and out, one loop per call. Conversion only; the
// Python front validates shapes and indices, but a bad chart index still raises (InputError
// from the C++) instead of reading out of range.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <limits>
#include <string>

#include "bindings.h"
#include "manifold_uv/atlas/atlas.h"
#include "manifold_uv/atlas/blend.h"
#include "manifold_uv/error.h"

namespace py = pybind11;

namespace manifold_uv::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The row count of an (N, columns) array; throws InputError for any other shape.
py::ssize_t rows(const Array& a, py::ssize_t columns, const char* name) {
  if (a.ndim() != 2 || a.shape(1) != columns) {
    throw InputError(std::string(name) + " should be an (N, " + std::to_string(columns) +
                     ") array of float64");
  }
  return a.shape(0);
}

Array chart_to_canonical(const Atlas& atlas, int c, const Array& st) {
  atlas.require_chart(c);
  const py::ssize_t n = rows(st, 2, "st");
  Array out({n, py::ssize_t{3}});
  auto in = st.unchecked<2>();
  auto result = out.mutable_unchecked<2>();
  for (py::ssize_t r = 0; r < n; ++r) {
    const Eigen::Vector2d x(in(r, 0), in(r, 1));
    const Eigen::Vector3d P = atlas.in_chart(c, x) ? atlas.chart_to_canonical(c, x).value
                                                   : Eigen::Vector3d::Constant(kNaN);
    for (int k = 0; k < 3; ++k) result(r, k) = P(k);
  }
  return out;
}

Array canonical_to_charts(const Atlas& atlas, const Array& P) {
  const py::ssize_t n = rows(P, 3, "P");
  const py::ssize_t C = atlas.chart_count();
  Array out({n, C, py::ssize_t{2}});
  auto in = P.unchecked<2>();
  auto result = out.mutable_unchecked<3>();
  for (py::ssize_t r = 0; r < n; ++r) {
    const Eigen::Vector3d x(in(r, 0), in(r, 1), in(r, 2));
    for (int c = 0; c < C; ++c) {
      const auto st = atlas.canonical_to_chart(c, x);
      result(r, c, 0) = st ? st->value.x() : kNaN;
      result(r, c, 1) = st ? st->value.y() : kNaN;
    }
  }
  return out;
}

Array transition(const Atlas& atlas, int i, int j, const Array& st) {
  atlas.require_chart(i);
  atlas.require_chart(j);
  const py::ssize_t n = rows(st, 2, "st");
  Array out({n, py::ssize_t{2}});
  auto in = st.unchecked<2>();
  auto result = out.mutable_unchecked<2>();
  for (py::ssize_t r = 0; r < n; ++r) {
    const auto psi = atlas.transition(i, j, Eigen::Vector2d(in(r, 0), in(r, 1)));
    result(r, 0) = psi ? psi->value.x() : kNaN;
    result(r, 1) = psi ? psi->value.y() : kNaN;
  }
  return out;
}

py::array_t<std::int64_t> partition_chart(const Atlas& atlas, const Array& P) {
  const py::ssize_t n = rows(P, 3, "P");
  py::array_t<std::int64_t> out(n);
  auto in = P.unchecked<2>();
  auto result = out.mutable_unchecked<1>();
  for (py::ssize_t r = 0; r < n; ++r) {
    result(r) = atlas.partition_chart(Eigen::Vector3d(in(r, 0), in(r, 1), in(r, 2)));
  }
  return out;
}

Array blend_weights(const Atlas& atlas, const Array& P) {
  const py::ssize_t n = rows(P, 3, "P");
  const py::ssize_t C = atlas.chart_count();
  Array out({n, C});
  auto in = P.unchecked<2>();
  auto result = out.mutable_unchecked<2>();
  for (py::ssize_t r = 0; r < n; ++r) {
    const std::vector<double> B = blend(atlas, Eigen::Vector3d(in(r, 0), in(r, 1), in(r, 2)));
    for (py::ssize_t c = 0; c < C; ++c) result(r, c) = B[c];
  }
  return out;
}

}  // namespace

void bind_atlas(py::module_& m) {
  py::class_<Atlas>(m, "Atlas",
                    "The atlas of one canonical manifold (charts, transitions, "
                    "partition, blends); see docs/atlases.md.")
      .def(py::init([](const std::string& kind, int genus) {
             return make_atlas(manifold_kind_from_string(kind), genus);
           }),
           py::arg("kind"), py::arg("genus") = 0)
      .def_property_readonly("chart_count", &Atlas::chart_count)
      .def_property_readonly("kind", [](const Atlas& a) { return to_string(a.kind()); })
      .def_property_readonly("genus", &Atlas::genus)
      .def(
          "chart_shape",
          [](const Atlas& a, int c) {
            return a.chart_shape(c) == ChartShape::square ? "square" : "disk";
          },
          py::arg("c"))
      .def("chart_to_canonical", &chart_to_canonical, py::arg("c"), py::arg("st"))
      .def("canonical_to_charts", &canonical_to_charts, py::arg("P"))
      .def("transition", &transition, py::arg("i"), py::arg("j"), py::arg("st"))
      .def("partition_chart", &partition_chart, py::arg("P"))
      .def("blend", &blend_weights, py::arg("P"))
      .def("adjacent", &Atlas::adjacent, py::arg("i"), py::arg("j"));
}

}  // namespace manifold_uv::python

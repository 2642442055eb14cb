#pragma once
// numpy <-> native conversions shared by the bindings. Shapes are checked by the Python front
// (manifold_uv.core); these checks only keep a direct caller from crashing the process.
#include <pybind11/numpy.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "manifold_uv/mesh/polygon_mesh.h"

namespace manifold_uv::python {

using Positions = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;
using Indices = pybind11::array_t<int, pybind11::array::c_style | pybind11::array::forcecast>;

inline PolygonMesh to_polygon_mesh(const Positions& V, const Indices& loop_vertices,
                                   const Indices& face_sizes) {
  if (V.ndim() != 2 || V.shape(1) != 3)
    throw std::invalid_argument("V should be an (N, 3) array");
  if (loop_vertices.ndim() != 1 || face_sizes.ndim() != 1)
    throw std::invalid_argument("loop_vertices and face_sizes should be 1-d arrays");
  std::vector<Eigen::Vector3d> positions(V.shape(0));
  auto v = V.unchecked<2>();
  for (pybind11::ssize_t i = 0; i < V.shape(0); ++i) positions[i] = {v(i, 0), v(i, 1), v(i, 2)};
  std::vector<int> loops(loop_vertices.data(), loop_vertices.data() + loop_vertices.size());
  std::vector<int> sizes(face_sizes.data(), face_sizes.data() + face_sizes.size());
  return PolygonMesh::from_loops(std::move(positions), std::move(loops), sizes);
}

inline pybind11::array_t<int> to_numpy(const std::vector<int>& values) {
  pybind11::array_t<int> out(static_cast<pybind11::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

}  // namespace manifold_uv::python

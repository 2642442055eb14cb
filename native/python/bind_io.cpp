// Mesh files <-> numpy arrays in Blender's layout (loop vertices and face sizes), and the
// translation of InputError into ValueError (registered in module.cpp).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <climits>
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "manifold_uv/error.h"
#include "manifold_uv/io/mesh_io.h"

namespace py = pybind11;

namespace manifold_uv::python {
namespace {

using RealArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<long long, py::array::c_style | py::array::forcecast>;

std::string shape_of(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::vector<int> to_ints(const IndexArray& a, const char* name) {
  if (a.ndim() != 1)
    throw InputError(std::string(name) + " should be a 1d integer array, got shape " + shape_of(a));
  std::vector<int> out(static_cast<std::size_t>(a.shape(0)));
  const long long* data = a.data();
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (data[i] < INT_MIN || data[i] > INT_MAX)
      throw InputError(std::string(name) + "[" + std::to_string(i) +
                       "] = " + std::to_string(data[i]) + " does not fit a 32-bit index");
    out[i] = static_cast<int>(data[i]);
  }
  return out;
}

std::vector<Eigen::Vector3d> to_positions(const RealArray& V) {
  if (V.ndim() != 2 || V.shape(1) != 3)
    throw InputError("V should be an (N, 3) array of positions, got shape " + shape_of(V));
  std::vector<Eigen::Vector3d> out(static_cast<std::size_t>(V.shape(0)));
  const double* data = V.data();
  for (std::size_t v = 0; v < out.size(); ++v)
    out[v] = Eigen::Vector3d(data[3 * v], data[3 * v + 1], data[3 * v + 2]);
  return out;
}

py::tuple to_arrays(const PolygonMesh& mesh) {
  py::array_t<double> V({static_cast<py::ssize_t>(mesh.vertex_count()), py::ssize_t{3}});
  double* v = V.mutable_data();
  for (int i = 0; i < mesh.vertex_count(); ++i)
    for (int k = 0; k < 3; ++k) v[3 * i + k] = mesh.positions[i][k];
  py::array_t<std::int32_t> loops(static_cast<py::ssize_t>(mesh.corner_count()));
  std::copy(mesh.corner_vertex.begin(), mesh.corner_vertex.end(), loops.mutable_data());
  py::array_t<std::int32_t> sizes(static_cast<py::ssize_t>(mesh.face_count()));
  for (int f = 0; f < mesh.face_count(); ++f) sizes.mutable_data()[f] = mesh.face_size(f);
  return py::make_tuple(V, loops, sizes);
}

}  // namespace

void bind_io(py::module_& m) {
  m.def(
      "read_mesh",
      [](const std::string& path) {
        PolygonMesh mesh;
        {
          py::gil_scoped_release unlocked;
          mesh = read_mesh(path);
        }
        return to_arrays(mesh);
      },
      py::arg("path"),
      "Reads an OBJ, OFF or PLY file (by extension) without triangulating it.\n"
      "Returns (V (N,3) float64, loop_vertices (L,) int32, face_sizes (F,) int32).\n"
      "Raises ValueError naming the file and the line or element on bad input.");

  m.def(
      "write_obj",
      [](const std::string& path, const RealArray& V, const IndexArray& loop_vertices,
         const IndexArray& face_sizes, const std::optional<RealArray>& corner_uv) {
        const PolygonMesh mesh =
            PolygonMesh::from_loops(to_positions(V), to_ints(loop_vertices, "loop_vertices"),
                                    to_ints(face_sizes, "face_sizes"));
        std::vector<Eigen::Vector2d> uv;
        if (corner_uv) {
          const RealArray& a = *corner_uv;
          if (a.ndim() != 2 || a.shape(1) != 2)
            throw InputError("corner_uv should be an (L, 2) array, got shape " + shape_of(a));
          for (py::ssize_t k = 0; k < a.shape(0); ++k) uv.emplace_back(a.at(k, 0), a.at(k, 1));
        }
        py::gil_scoped_release unlocked;
        write_obj(path, mesh, corner_uv ? &uv : nullptr);
      },
      py::arg("path"), py::arg("V"), py::arg("loop_vertices"), py::arg("face_sizes"),
      py::arg("corner_uv") = py::none(),
      "Writes polygons as OBJ: V (N,3), loop_vertices (L,), face_sizes (F,), and optionally\n"
      "corner_uv (L,2), one texture coordinate per loop (faces then 'f v/vt ...').\n"
      "The file is the same byte for byte on every run; positions read back bit-exactly.");
}

}  // namespace manifold_uv::python

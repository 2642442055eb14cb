// The §7 algorithms on a whole mesh: points, regions, lines, segment. Each returns its report
// as JSON text (the CLI's summary) and plain arrays.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "convert.h"
#include "manifold_uv/surface/mesh_algorithms.h"

namespace py = pybind11;

namespace manifold_uv::python {
namespace {

py::array_t<double> positions(const std::vector<Eigen::Vector3d>& v) {
  py::array_t<double> out({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}});
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 3; ++k) out.mutable_data()[3 * i + k] = v[i][k];
  return out;
}

py::array_t<double> values(const std::vector<double>& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

MeshEmbedding embedding_of(const PolygonMesh& mesh, const std::string& method,
                           const std::string& cap_holes) {
  EmbedOptions options;
  options.method = embed_method_from_string(method);
  options.map.cap_holes = cap_holes_from_string(cap_holes);
  options.compare_limit = false;
  return embed(mesh, options);
}

}  // namespace

void bind_surface(py::module_& m) {
  m.def(
      "points",
      [](const Positions& V, const Indices& loops, const Indices& sizes, double spacing,
         const std::string& method, const std::string& cap_holes) {
        const PolygonMesh mesh = to_polygon_mesh(V, loops, sizes);
        MeshPoints p;
        {
          py::gil_scoped_release release;
          PointOptions o;
          o.spacing = spacing;
          p = mesh_points(mesh, embedding_of(mesh, method, cap_holes), o);
        }
        return py::make_tuple(to_json(p).dump(), positions(p.positions), to_numpy(p.component),
                              positions(p.normals), values(p.gaussian), values(p.mean));
      },
      py::arg("V"), py::arg("loop_vertices"), py::arg("face_sizes"), py::arg("spacing"),
      py::arg("method") = "spline", py::arg("cap_holes") = "auto",
      "§7.2 points: (report json text, positions (N,3), component (N,), normals (N,3), "
      "gaussian (N,), mean (N,)).");
  m.def(
      "regions",
      [](const Positions& V, const Indices& loops, const Indices& sizes, double spacing,
         const std::string& method, const std::string& cap_holes) {
        const PolygonMesh mesh = to_polygon_mesh(V, loops, sizes);
        MeshRegions r;
        {
          py::gil_scoped_release release;
          RegionOptions o;
          o.spacing = spacing;
          r = mesh_regions(mesh, embedding_of(mesh, method, cap_holes), o);
        }
        return py::make_tuple(to_json(r).dump(), to_numpy(r.face_region), values(r.area));
      },
      py::arg("V"), py::arg("loop_vertices"), py::arg("face_sizes"), py::arg("spacing"),
      py::arg("method") = "spline", py::arg("cap_holes") = "auto",
      "§7.3 regions: (report json text, face_region (F,), region area (R,)).");
  m.def(
      "lines",
      [](const Positions& V, const Indices& loops, const Indices& sizes, double spacing,
         const std::string& method, const std::string& cap_holes) {
        const PolygonMesh mesh = to_polygon_mesh(V, loops, sizes);
        MeshLines l;
        {
          py::gil_scoped_release release;
          LineOptions o;
          o.spacing = spacing;
          l = mesh_lines(mesh, embedding_of(mesh, method, cap_holes), o);
        }
        py::list polylines;
        for (const auto& p : l.polylines) polylines.append(positions(p));
        std::vector<int> closed(l.closed.begin(), l.closed.end());
        return py::make_tuple(to_json(l).dump(), polylines, to_numpy(l.family), to_numpy(closed));
      },
      py::arg("V"), py::arg("loop_vertices"), py::arg("face_sizes"), py::arg("spacing"),
      py::arg("method") = "spline", py::arg("cap_holes") = "auto",
      "§7.4 lines: (report json text, [polyline (K,3)], family (L,), closed (L,)).");
  m.def(
      "segment",
      [](const Positions& V, const Indices& loops, const Indices& sizes, int classes,
         double min_area, const std::string& method, const std::string& cap_holes) {
        const PolygonMesh mesh = to_polygon_mesh(V, loops, sizes);
        MeshSegmentation s;
        {
          py::gil_scoped_release release;
          SegmentOptions o;
          o.classes = classes;
          o.min_area_fraction = min_area;
          s = mesh_segmentation(mesh, embedding_of(mesh, method, cap_holes), o);
        }
        return py::make_tuple(to_json(s).dump(), to_numpy(s.segmentation.face_segment),
                              values(s.face_gaussian));
      },
      py::arg("V"), py::arg("loop_vertices"), py::arg("face_sizes"), py::arg("classes") = 4,
      py::arg("min_area") = 0.01, py::arg("method") = "spline", py::arg("cap_holes") = "auto",
      "Segmentation by Gaussian curvature: (report json text, face_segment (F,), face_gaussian "
      "(F,)).");
}

}  // namespace manifold_uv::python

// Floater's mean-value parameterization of a disk by CGAL, for bench/compare_map.py.
//
//   cgal_floater DISK.off OUT.obj [square|circle]
//
// Reads a triangulated disk into a CGAL::Surface_mesh, maps its longest border to a square
// (default) or circle and solves CGAL's Mean_value_coordinates_parameterizer_3 with its default
// solver (Eigen BiCGSTAB with an incomplete-LUT preconditioner). Writes OUT.obj with one `vt`
// per vertex (faces `f v/v`) and prints one JSON line: parameterization seconds, total seconds
// (reading included, writing excluded), vertex and face counts and CGAL's status.
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Square_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point2 = Kernel::Point_2;
using Point3 = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point3>;
using VertexIndex = boost::graph_traits<Mesh>::vertex_descriptor;
using HalfedgeIndex = boost::graph_traits<Mesh>::halfedge_descriptor;
using Clock = std::chrono::steady_clock;
namespace SMP = CGAL::Surface_mesh_parameterization;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

template <class Border>
SMP::Error_code Parameterize(Mesh& mesh, HalfedgeIndex border,
                             Mesh::Property_map<VertexIndex, Point2> uv) {
  using Parameterizer = SMP::Mean_value_coordinates_parameterizer_3<Mesh, Border>;
  return SMP::parameterize(mesh, Parameterizer(), border, uv);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::cerr << "usage: cgal_floater DISK.off OUT.obj [square|circle]\n";
    return 1;
  }
  const std::string border_kind = argc == 4 ? argv[3] : "square";
  if (border_kind != "square" && border_kind != "circle") {
    std::cerr << "error: border must be 'square' or 'circle', not '" << border_kind << "'\n";
    return 2;
  }
  const Clock::time_point start = Clock::now();
  Mesh mesh;
  std::ifstream in(argv[1]);
  if (!in || !(in >> mesh) || mesh.is_empty() || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "error: " << argv[1] << " is not a readable triangle mesh (OFF)\n";
    return 2;
  }
  const double read_seconds = SecondsSince(start);

  // The longest border is the disk's boundary (there is exactly one for a disk).
  const HalfedgeIndex border = CGAL::Polygon_mesh_processing::longest_border(mesh).first;
  if (border == HalfedgeIndex()) {
    std::cerr << "error: " << argv[1] << " has no border; a disk is expected\n";
    return 2;
  }
  Mesh::Property_map<VertexIndex, Point2> uv =
      mesh.add_property_map<VertexIndex, Point2>("v:uv").first;

  const Clock::time_point param_start = Clock::now();
  const SMP::Error_code status =
      border_kind == "square"
          ? Parameterize<SMP::Square_border_arc_length_parameterizer_3<Mesh>>(mesh, border, uv)
          : Parameterize<SMP::Circular_border_arc_length_parameterizer_3<Mesh>>(mesh, border, uv);
  const double param_seconds = SecondsSince(param_start);
  const double total_seconds = SecondsSince(start);

  if (status != SMP::OK) {
    std::cerr << "error: CGAL parameterization failed: " << SMP::get_error_message(status) << "\n";
    return 3;
  }

  // Vertices are written in index order; a freshly read Surface_mesh has no removed elements.
  std::ofstream out(argv[2]);
  out.precision(17);
  for (VertexIndex v : mesh.vertices()) {
    const Point3& p = mesh.point(v);
    out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
  for (VertexIndex v : mesh.vertices()) out << "vt " << uv[v].x() << ' ' << uv[v].y() << '\n';
  for (auto f : mesh.faces()) {
    out << 'f';
    for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      const std::size_t i = static_cast<std::size_t>(v) + 1;
      out << ' ' << i << '/' << i;
    }
    out << '\n';
  }
  if (!out) {
    std::cerr << "error: could not write " << argv[2] << "\n";
    return 1;
  }
  std::printf(
      "{\"read_seconds\": %.6f, \"seconds\": %.6f, \"total_seconds\": %.6f, \"vertices\": %zu, "
      "\"faces\": %zu, \"border\": \"%s\", \"status\": \"%s\"}\n",
      read_seconds, param_seconds, total_seconds,
      static_cast<std::size_t>(mesh.number_of_vertices()),
      static_cast<std::size_t>(mesh.number_of_faces()), border_kind.c_str(),
      SMP::get_error_message(status));
  return 0;
}

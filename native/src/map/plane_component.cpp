#include "component_builders.h"
#include "manifold_uv/map/disk_mesh.h"
#include "manifold_uv/map/plane_builder.h"
#include "manifold_uv/map/repair.h"
#include "manifold_uv/map/stretch_relax.h"
#include "manifold_uv/map/validity.h"

namespace manifold_uv::detail {

// The disk onto the unit square (§5.4.1), checked on the split disk, repaired where the check
// fails, then relaxed; the outputs stay on the input triangles, whose corners are input
// vertices.
ComponentImage build_plane(const PolygonMesh& mesh, const Topology& topo, int component,
                           const Triangulation& triangulation, const LocalSurface& s,
                           const MapOptions& options) {
  ComponentImage b;
  // Multigrid, not the LU: 4x faster on the 442k-triangle disk, never slower on CGAL's disks,
  // the same map within 2e-11 (README "Speed notes").
  // The local surface's capped triangles are the ones make_disk(mesh, topo, ...) would cap
  // again; that overload is kept for the components that are no disk, for its message.
  const ComponentTopology& comp = topo.components[component];
  const bool disk =
      comp.orientable && comp.genus == 0 && comp.boundary_loops == 1 && comp.holes_capped == 0;
  PlaneMap plane = build_plane_map(disk ? make_disk(mesh.positions, s.capped.triangles)
                                        : make_disk(mesh, topo, component, triangulation),
                                   LinearSolver::multigrid);
  PlanarValidity validity = check_unit_square_map(plane.disk, plane.uv);
  if (!validity.bijective && validity.flipped_faces > 0) {
    // The square's loop runs counter-clockwise, so a valid map is positive.
    b.repaired = validity.flipped_faces;
    repair_planar_map(plane.disk.triangles, plane.disk.positions, 1.0, plane.uv);
    validity = check_unit_square_map(plane.disk, plane.uv);
  }
  const int resolves =
      plane.disk.triangle_count() <= options.relax_max_triangles ? options.relax_resolves : 0;
  if (validity.bijective && (resolves > 0 || options.relax_sweeps > 0)) {
    Eigen::MatrixX2d uv = plane.uv;
    stretch_relax(plane.disk, plane.weights, {resolves, options.relax_sweeps}, uv,
                  LinearSolver::multigrid);
    // Valid by construction; the check has the last word.
    if (check_unit_square_map(plane.disk, uv).bijective) plane.uv = std::move(uv);
  }
  std::vector<int> disk_of_input(mesh.vertex_count(), -1);
  for (int d = 0; d < plane.disk.vertex_count(); ++d)
    if (plane.disk.vertex_input[d] >= 0) disk_of_input[plane.disk.vertex_input[d]] = d;
  b.vertex.resize(s.mesh.vertex_count());
  for (int v = 0; v < s.mesh.vertex_count(); ++v) {
    const int d = disk_of_input[s.input_vertex[v]];
    b.vertex[v] = {plane.uv(d, 0), plane.uv(d, 1), 0};
  }
  // Reserved: grown by doubling, the corners (72 bytes a triangle) pass glibc's 32 MB mmap
  // threshold at 442k triangles, and every doubling maps and zeroes fresh pages.
  b.corners.reserve(s.mesh.face_count());
  b.corner_st.reserve(s.mesh.face_count());
  for (int f = 0; f < s.mesh.face_count(); ++f) {
    std::array<Eigen::Vector3d, 3> p;
    for (int k = 0; k < 3; ++k) p[k] = b.vertex[s.mesh.corner_vertex[3 * f + k]];
    b.corners.push_back(p);
  }
  b.triangle_chart.assign(b.corners.size(), 0);
  for (const auto& p : b.corners) b.corner_st.push_back({p[0].head<2>(), p[1].head<2>(), p[2].head<2>()});
  b.valid = validity.bijective;
  if (!b.valid)
    b.failure = std::to_string(validity.flipped_faces) + " faces flipped in the square, area error " +
                std::to_string(validity.area_error) +
                (b.repaired > 0 ? " (after the repair)" : "");
  return b;
}

}  // namespace manifold_uv::detail

#include "manifold_uv/map/repair.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "manifold_uv/error.h"
#include "manifold_uv/map/disk_mesh.h"
#include "manifold_uv/map/floater_weights.h"
#include "manifold_uv/map/grow_disk.h"
#include "manifold_uv/map/project.h"

namespace manifold_uv {
namespace {

// The region as a disk of its own (local vertices in ascending global order, see make_disk).
struct LocalRegion {
  DiskMesh disk;
  std::vector<int> global;  // local vertex -> mesh vertex
};

LocalRegion local_region(const std::vector<std::array<int, 3>>& triangles,
                         const std::vector<Eigen::Vector3d>& positions,
                         const std::vector<int>& region) {
  std::vector<std::array<int, 3>> tris;
  tris.reserve(region.size());
  for (int t : region) {
    if (t < 0 || t >= static_cast<int>(triangles.size()))
      throw InputError("the region names triangle " + std::to_string(t) + ", expected 0 to " +
                       std::to_string(triangles.size() - 1));
    tris.push_back(triangles[t]);
  }
  LocalRegion out;
  out.disk = make_disk(positions, tris);
  out.global = out.disk.vertex_input;
  return out;
}

// Solves the region's interior in the plane coordinates `plane` (#local by 2); true if every
// triangle then has orientation `sign`.
RegionProjection solve_region(const DiskMesh& disk, double sign, Eigen::MatrixX2d& plane) {
  RegionProjection out;
  const FloaterWeights weights = floater_weights(disk);
  std::vector<char> free(disk.vertex_count(), 1);
  for (int v : disk.boundary) free[v] = 0;
  for (int v = 0; v < disk.vertex_count(); ++v) out.solved += free[v];
  if (out.solved > 0) solve_free(disk, weights, free, plane);
  for (const auto& t : disk.triangles)
    if (!(sign * signed_area2(plane.row(t[0]), plane.row(t[1]), plane.row(t[2])) > 0))
      ++out.flipped;
  out.accepted = out.flipped == 0 && plane.allFinite();
  return out;
}

void check_sign(double sign) {
  if (sign != 1.0 && sign != -1.0)
    throw InputError("the map's orientation sign must be +1 or -1, got " + std::to_string(sign));
}

// Triangles of the wrong orientation, ascending.
template <typename Wrong>
std::vector<int> wrong_triangles(int count, Wrong wrong) {
  std::vector<int> out;
  for (int t = 0; t < count; ++t)
    if (wrong(t)) out.push_back(t);
  return out;
}

// Grows regions round each wrong triangle until a re-projection is accepted.
template <typename Wrong, typename Reproject>
RepairStats repair(const std::vector<std::array<int, 3>>& triangles,
                   const std::vector<Eigen::Vector3d>& positions, int max_faces, Wrong wrong,
                   Reproject reproject) {
  RepairStats stats;
  const int nt = static_cast<int>(triangles.size());
  const std::vector<int> before = wrong_triangles(nt, wrong);
  stats.flipped_before = static_cast<int>(before.size());
  if (before.empty()) return stats;
  const HalfedgeMesh mesh = triangle_halfedges(triangles, static_cast<int>(positions.size()));
  for (int t : before) {
    if (!wrong(t)) continue;  // fixed with an earlier region
    std::size_t last = 0;
    for (int faces = 8; faces <= std::max(8, max_faces); faces *= 4) {
      GrowDiskOptions options;
      options.target_faces = std::min(faces, nt);
      const GrownDisk grown = grow_disk(mesh, positions, t, options);
      if (grown.faces.size() <= last) break;  // no room left to grow
      last = grown.faces.size();
      ++stats.attempts;
      if (reproject(grown.faces).accepted) {
        ++stats.regions;
        break;
      }
    }
  }
  stats.flipped_after = static_cast<int>(wrong_triangles(nt, wrong).size());
  return stats;
}

}  // namespace

double sphere_orientation(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                          const Eigen::Vector3d& p2) {
  return p0.dot((p1 - p0).cross(p2 - p0));
}

HalfedgeMesh triangle_halfedges(const std::vector<std::array<int, 3>>& triangles, int vertices) {
  PolygonMesh mesh;
  mesh.positions.assign(vertices, Eigen::Vector3d::Zero());
  mesh.corner_vertex.reserve(3 * triangles.size());
  mesh.face_start.reserve(triangles.size() + 1);
  for (const auto& t : triangles) {
    mesh.corner_vertex.insert(mesh.corner_vertex.end(), t.begin(), t.end());
    mesh.face_start.push_back(static_cast<int>(mesh.corner_vertex.size()));
  }
  return HalfedgeMesh(mesh, std::vector<char>(triangles.size(), 0));
}

RegionProjection reproject_region(const std::vector<std::array<int, 3>>& triangles,
                                  const std::vector<Eigen::Vector3d>& positions,
                                  const std::vector<int>& region, double sign,
                                  Eigen::MatrixX2d& uv) {
  check_sign(sign);
  if (uv.rows() != static_cast<int>(positions.size()))
    throw InputError("uv has " + std::to_string(uv.rows()) + " rows for " +
                     std::to_string(positions.size()) + " vertices");
  const LocalRegion local = local_region(triangles, positions, region);
  Eigen::MatrixX2d plane(local.disk.vertex_count(), 2);
  for (int v = 0; v < local.disk.vertex_count(); ++v) plane.row(v) = uv.row(local.global[v]);
  const RegionProjection out = solve_region(local.disk, sign, plane);
  if (out.accepted)
    for (int v = 0; v < local.disk.vertex_count(); ++v) uv.row(local.global[v]) = plane.row(v);
  return out;
}

RegionProjection reproject_sphere_region(const std::vector<std::array<int, 3>>& triangles,
                                         const std::vector<Eigen::Vector3d>& positions,
                                         const std::vector<int>& region,
                                         std::vector<Eigen::Vector3d>& sphere) {
  if (sphere.size() != positions.size())
    throw InputError("the sphere map has " + std::to_string(sphere.size()) + " points for " +
                     std::to_string(positions.size()) + " vertices");
  const LocalRegion local = local_region(triangles, positions, region);
  const int n = local.disk.vertex_count();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int g : local.global) mean += sphere[g];
  RegionProjection out;
  if (!(mean.norm() > 0)) return out;
  const Eigen::Vector3d axis = mean.normalized();
  // Gnomonic plane: e1 × e2 = axis, so planar orientation is spherical orientation.
  const Eigen::Vector3d e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  Eigen::MatrixX2d plane(n, 2);
  for (int v = 0; v < n; ++v) {
    const Eigen::Vector3d& p = sphere[local.global[v]];
    const double h = p.dot(axis);
    if (!(h > 0.05)) return out;  // too far round for one Gnomonic plane
    plane.row(v) << p.dot(e1) / h, p.dot(e2) / h;
  }
  out = solve_region(local.disk, 1.0, plane);
  if (!out.accepted) return out;
  std::vector<Eigen::Vector3d> back(n);
  for (int v = 0; v < n; ++v) back[v] = (axis + plane(v, 0) * e1 + plane(v, 1) * e2).normalized();
  // Planar and spherical orientation agree in exact arithmetic; confirm in doubles.
  for (const auto& t : local.disk.triangles)
    if (!(sphere_orientation(back[t[0]], back[t[1]], back[t[2]]) > 0)) ++out.flipped;
  out.accepted = out.flipped == 0;
  if (out.accepted)
    for (int v = 0; v < n; ++v) sphere[local.global[v]] = back[v];
  return out;
}

RepairStats repair_planar_map(const std::vector<std::array<int, 3>>& triangles,
                              const std::vector<Eigen::Vector3d>& positions, double sign,
                              Eigen::MatrixX2d& uv, int max_faces) {
  check_sign(sign);
  if (uv.rows() != static_cast<int>(positions.size()))
    throw InputError("uv has " + std::to_string(uv.rows()) + " rows for " +
                     std::to_string(positions.size()) + " vertices");
  auto wrong = [&](int t) {
    const auto& f = triangles[t];
    return !(sign * signed_area2(uv.row(f[0]), uv.row(f[1]), uv.row(f[2])) > 0);
  };
  return repair(triangles, positions, max_faces, wrong, [&](const std::vector<int>& region) {
    return reproject_region(triangles, positions, region, sign, uv);
  });
}

RepairStats repair_sphere_map(const std::vector<std::array<int, 3>>& triangles,
                              const std::vector<Eigen::Vector3d>& positions,
                              std::vector<Eigen::Vector3d>& sphere, int max_faces) {
  if (sphere.size() != positions.size())
    throw InputError("the sphere map has " + std::to_string(sphere.size()) + " points for " +
                     std::to_string(positions.size()) + " vertices");
  auto wrong = [&](int t) {
    const auto& f = triangles[t];
    return !(sphere_orientation(sphere[f[0]], sphere[f[1]], sphere[f[2]]) > 0);
  };
  return repair(triangles, positions, max_faces, wrong, [&](const std::vector<int>& region) {
    return reproject_sphere_region(triangles, positions, region, sphere);
  });
}

RepairStats repair_periodic_map(const HalfedgeMesh& mesh,
                                const std::vector<Eigen::Vector3d>& positions, PeriodicMap& map,
                                bool wrap_t, int max_faces) {
  const int nv = mesh.vertex_count(), nf = mesh.face_count();
  if (static_cast<int>(positions.size()) != nv || static_cast<int>(map.position.size()) != nv ||
      static_cast<int>(map.shift.size()) != mesh.halfedge_count())
    throw InputError("repair_periodic_map needs positions and map positions per vertex (" +
                     std::to_string(nv) + ") and a shift per halfedge (" +
                     std::to_string(mesh.halfedge_count()) + ")");
  std::vector<std::array<int, 3>> triangles(nf);
  for (int f = 0; f < nf; ++f) {
    const int h = mesh.face_halfedge(f);
    triangles[f] = {mesh.tail(h), mesh.head(h), mesh.head(mesh.next(h))};
  }
  auto wrong = [&](int f) {
    const auto c = cover_triangle(mesh, map, f);
    return !(signed_area2(c[0], c[1], c[2]) > 0);
  };
  auto edge = [&](int h) {  // the image of h in the cover
    return Eigen::Vector2d(map.position[mesh.head(h)] + map.shift[h].cast<double>() -
                           map.position[mesh.tail(h)]);
  };
  Eigen::MatrixX2d uv = Eigen::MatrixX2d::Zero(nv, 2);
  std::vector<char> known(nv, 0);
  auto reproject = [&](const std::vector<int>& region) {
    // Unwrap: the region is a disk, so walking its faces' edges from one corner lifts every
    // vertex to one copy, whatever the order.
    std::vector<char> in(nf, 0);
    for (int f : region) in[f] = 1;
    std::vector<int> vertices;
    const int s0 = triangles[region[0]][0];
    uv.row(s0) = map.position[s0].transpose();
    known[s0] = 1;
    vertices.push_back(s0);
    for (bool grew = true; grew;) {
      grew = false;
      for (int f : region)
        for (int h = mesh.face_halfedge(f), k = 0; k < 3; h = mesh.next(h), ++k) {
          const int a = mesh.tail(h), b = mesh.head(h);
          if (known[a] && !known[b]) {
            uv.row(b) = uv.row(a) + edge(h).transpose();
            known[b] = 1, vertices.push_back(b), grew = true;
          } else if (known[b] && !known[a]) {
            uv.row(a) = uv.row(b) - edge(h).transpose();
            known[a] = 1, vertices.push_back(a), grew = true;
          }
        }
    }
    const Eigen::MatrixX2d before = uv;
    const RegionProjection r = reproject_region(triangles, positions, region, 1.0, uv);
    if (r.accepted) {
      // Moved vertices (the region's interior) wrap back into [0,1) (the cylinder's t is not
      // periodic and stays); their edges' translations follow from the unwrapped copy.
      std::vector<int> moved;
      for (int v : vertices)
        if (uv.row(v) != before.row(v)) moved.push_back(v);
      for (int v : moved) {
        Eigen::Vector2d p = uv.row(v).transpose();
        p.x() -= std::floor(p.x());
        if (wrap_t) p.y() -= std::floor(p.y());
        map.position[v] = p;
      }
      for (int v : moved)
        for (int h = mesh.vertex_halfedge(v);;) {
          for (int g : {h, mesh.twin(h)}) {
            const Eigen::Vector2d want = uv.row(mesh.head(g)) - uv.row(mesh.tail(g));
            const Eigen::Vector2d have = map.position[mesh.head(g)] - map.position[mesh.tail(g)];
            map.shift[g] = (want - have).array().round().cast<int>().matrix();
          }
          h = mesh.rotate(h);
          if (h == mesh.vertex_halfedge(v)) break;
        }
    }
    for (int v : vertices) known[v] = 0;
    return r;
  };
  return repair(triangles, positions, max_faces, wrong, reproject);
}

}  // namespace manifold_uv

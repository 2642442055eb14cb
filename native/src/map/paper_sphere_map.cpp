#include "manifold_uv/map/paper_sphere_map.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "manifold_uv/error.h"
#include "manifold_uv/map/condition_split.h"
#include "manifold_uv/map/disk_mesh.h"
#include "manifold_uv/map/floater_weights.h"
#include "manifold_uv/map/grow_disk.h"
#include "manifold_uv/map/plane_builder.h"
#include "manifold_uv/map/project.h"
#include "manifold_uv/map/repair.h"
#include "manifold_uv/map/shortest_path.h"
#include "manifold_uv/map/validity.h"

namespace manifold_uv {
namespace {

using Vec2 = Eigen::Vector2d;

// Repair budget: folded faces worth repairing, and the largest region grown for one.
constexpr int kMaxRepairs = 16;
constexpr int kMaxRepairFaces = 1024;
using Vec3 = Eigen::Vector3d;

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// A quadrilateral of the rest's square with the cube points of its corners. Corners in
// counter-clockwise order; the bilinear parameter (α, β) runs from corner 0 toward corner 1
// and toward corner 3.
struct Quad {
  std::array<Vec2, 4> p;
  std::array<Vec3, 4> cube;

  Vec2 at(double a, double b) const {
    return (1 - b) * ((1 - a) * p[0] + a * p[1]) + b * ((1 - a) * p[3] + a * p[2]);
  }
  Vec3 cube_at(double a, double b) const {
    return (1 - b) * ((1 - a) * cube[0] + a * cube[1]) + b * ((1 - a) * cube[3] + a * cube[2]);
  }
  // Smallest signed distance-like margin of x inside (>= 0 inside a convex quad).
  double margin(const Vec2& x) const {
    double m = 1e300;
    for (int k = 0; k < 4; ++k) m = std::min(m, cross2(p[(k + 1) % 4] - p[k], x - p[k]));
    return m;
  }
  // The bilinear parameters of x, by Newton's method from the middle.
  Vec2 parameters(const Vec2& x) const {
    Vec2 ab(0.5, 0.5);
    for (int it = 0; it < 40; ++it) {
      const double a = ab.x(), b = ab.y();
      const Vec2 f = at(a, b) - x;
      if (f.norm() < 1e-15) break;
      Eigen::Matrix2d j;
      j.col(0) = (1 - b) * (p[1] - p[0]) + b * (p[2] - p[3]);
      j.col(1) = ((1 - a) * p[3] + a * p[2]) - ((1 - a) * p[0] + a * p[1]);
      ab -= j.inverse() * f;
    }
    return ab.cwiseMax(0.0).cwiseMin(1.0);
  }
};

// Outer corners of the rest's square and their cube points: the square's point (U, V) on its
// boundary is the top face's point (2U - 1, 1 - 2V, 1) (the cap's (u, v) mirrored in v).
Vec3 top_point(const Vec2& uv) { return {2 * uv.x() - 1, 1 - 2 * uv.y(), 1}; }

// The five quadrilaterals for the inner rectangle [l, 1 - r] x [b, 1 - t]: the inner one goes
// to the bottom face, the four around it to the side faces.
std::array<Quad, 5> layout(double l, double r, double b, double t) {
  const Vec2 o00(0, 0), o10(1, 0), o11(1, 1), o01(0, 1);
  const Vec2 i00(l, b), i10(1 - r, b), i11(1 - r, 1 - t), i01(l, 1 - t);
  auto below = [](const Vec2& outer) {
    Vec3 c = top_point(outer);
    c.z() = -1;
    return c;
  };
  std::array<Quad, 5> q;
  q[0] = {{i00, i10, i11, i01}, {below(o00), below(o10), below(o11), below(o01)}};
  q[1] = {{o00, o10, i10, i00}, {top_point(o00), top_point(o10), below(o10), below(o00)}};
  q[2] = {{o10, o11, i11, i10}, {top_point(o10), top_point(o11), below(o11), below(o10)}};
  q[3] = {{o11, o01, i01, i11}, {top_point(o11), top_point(o01), below(o01), below(o11)}};
  q[4] = {{o01, o00, i00, i01}, {top_point(o01), top_point(o00), below(o00), below(o01)}};
  return q;
}

int locate(const std::array<Quad, 5>& quads, const Vec2& x) {
  int best = 0;
  double margin = -1e300;
  for (int k = 0; k < 5; ++k) {
    const double m = quads[k].margin(x);
    if (m > margin) margin = m, best = k;
  }
  return best;
}

// The vertex at the middle of a double-sweep diameter: far from every end of the mesh.
int middle_vertex(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions) {
  auto farthest = [&](const VertexDistances& d) {
    int best = 0;
    for (int v = 0; v < mesh.vertex_count(); ++v)
      if (d.distance[v] != INFINITY && d.distance[v] > d.distance[best]) best = v;
    return best;
  };
  int start = 0;
  while (mesh.vertex_halfedge(start) < 0) ++start;
  const int a = farthest(vertex_distances(mesh, positions, {start}));
  const VertexDistances from_a = vertex_distances(mesh, positions, {a});
  const int b = farthest(from_a);
  int v = b;
  while (from_a.previous[v] >= 0 && from_a.distance[v] > from_a.distance[b] / 2)
    v = from_a.previous[v];
  return v;
}

// §5.4.4 "We run the re-project method along the seams (four edges and four corners)": a disk
// of 1/24 of the faces round the vertex nearest each cube corner and edge midpoint is
// re-projected in its Gnomonic plane, kept only where valid (fandisk: area_rms 1.14 -> 1.09,
// conformal_mean 1.89 -> 1.75, 14 of the 20 regions kept).
void reproject_seams(const HalfedgeMesh& mesh, const std::vector<std::array<int, 3>>& triangles,
                     const std::vector<Vec3>& positions, PaperSphereMap& out) {
  std::vector<Vec3> spots;
  for (int x : {-1, 1})
    for (int y : {-1, 1})
      for (int z : {-1, 1}) spots.push_back(Vec3(x, y, z).normalized());
  for (int axis = 0; axis < 3; ++axis)
    for (int a : {-1, 1})
      for (int b : {-1, 1}) {
        Vec3 p = Vec3::Zero();
        p[(axis + 1) % 3] = a;
        p[(axis + 2) % 3] = b;
        spots.push_back(p.normalized());
      }
  GrowDiskOptions grow;
  grow.target_faces = std::max(16, static_cast<int>(triangles.size()) / 24);
  for (const Vec3& spot : spots) {
    int nearest = 0;
    for (int v = 1; v < static_cast<int>(out.position.size()); ++v)
      if (out.position[v].dot(spot) > out.position[nearest].dot(spot)) nearest = v;
    if (mesh.vertex_halfedge(nearest) < 0) continue;
    const GrownDisk region =
        grow_disk(mesh, positions, mesh.face(mesh.vertex_halfedge(nearest)), grow);
    out.seam_regions +=
        reproject_sphere_region(triangles, positions, region.faces, out.position).accepted;
  }
}

}  // namespace

PaperSphereMap paper_sphere_map(const std::vector<std::array<int, 3>>& triangles,
                                const std::vector<Eigen::Vector3d>& positions) {
  PaperSphereMap out;
  const int nv = static_cast<int>(positions.size()), nt = static_cast<int>(triangles.size());
  const HalfedgeMesh mesh = triangle_halfedges(triangles, nv);
  for (int h = 0; h < mesh.halfedge_count(); ++h)
    if (mesh.is_boundary(h))
      throw InputError("the paper's sphere construction needs a closed mesh");

  std::vector<double> face_area(nt), vertex_area(nv, 0.0);
  double total = 0;
  for (int t = 0; t < nt; ++t) {
    const auto& f = triangles[t];
    total += face_area[t] =
        0.5 * (positions[f[1]] - positions[f[0]]).cross(positions[f[2]] - positions[f[0]]).norm();
    for (int v : f) vertex_area[v] += face_area[t] / 3;
  }
  if (!(total > 0)) {
    out.failure = "the mesh has no area to share out";
    return out;
  }

  // The cap: 1/6 of the area, grown from the middle of the mesh.
  const int seed = mesh.face(mesh.vertex_halfedge(middle_vertex(mesh, positions)));
  GrowDiskOptions grow;
  grow.target_area = total / 6;
  const GrownDisk cap = grow_disk(mesh, positions, seed, grow);
  out.cap_faces = static_cast<int>(cap.faces.size());
  out.cap_area_fraction = cap.area / total;
  std::vector<char> rest_faces(nt);
  for (int t = 0; t < nt; ++t) rest_faces[t] = !cap.in_disk[t];
  const RegionTopology rest_topology = region_topology(mesh, rest_faces);
  if (rest_topology.euler_characteristic != 1 || rest_topology.boundary_loops != 1 ||
      rest_topology.pinched_vertices != 0) {
    out.failure = "the rest of the mesh beside the grown cap is not a disk";
    return out;
  }
  std::vector<std::array<int, 3>> cap_tris, rest_tris;
  for (int t = 0; t < nt; ++t) (cap.in_disk[t] ? cap_tris : rest_tris).push_back(triangles[t]);

  // The cap onto the square of the top face (Gnomonic (x, y) = (2u - 1, 2v - 1)).
  // Arc length: the rest of the sphere takes the cap's boundary spacing, and the paper's
  // construction was measured with it.
  const PlaneMap cap_map = build_plane_map(make_disk(positions, cap_tris), LinearSolver::umfpack,
                                           BoundaryPlacement::arc_length);
  if (cap_map.boundary_splits > 0 || !check_unit_square_map(cap_map.disk, cap_map.uv).bijective) {
    out.failure = "the grown cap did not map onto its square";
    return out;
  }
  std::vector<Vec2> cap_uv(nv, Vec2(NAN, NAN));
  std::vector<char> on_cap(nv, 0);
  for (int d = 0; d < cap_map.disk.vertex_count(); ++d) {
    const int g = cap_map.disk.vertex_input[d];
    if (g < 0) continue;
    cap_uv[g] = cap_map.uv.row(d).transpose();
    on_cap[g] = 1;
  }
  std::vector<int> corner_vertex(4);
  for (int k = 0; k < 4; ++k)
    corner_vertex[k] = cap_map.disk.vertex_input[cap_map.disk.boundary[cap_map.corners[k]]];

  // The rest onto the square with the cap's boundary spacing, mirrored (the loop runs the
  // other way), its dividing edges split for Floater's conditions.
  const DiskMesh rest = make_disk(positions, rest_tris);
  std::vector<int> corners;
  for (std::size_t i = 0; i < rest.boundary.size(); ++i)
    if (std::find(corner_vertex.begin(), corner_vertex.end(),
                  rest.vertex_input[rest.boundary[i]]) != corner_vertex.end())
      corners.push_back(static_cast<int>(i));
  if (corners.size() != 4) {
    out.failure = "the rest's boundary is not the cap's";
    return out;
  }
  const ConditionSplit split = condition_split(rest, corners);
  const DiskMesh& rest_disk = split.disk;
  Eigen::MatrixX2d rest_boundary(rest_disk.boundary.size(), 2);
  for (std::size_t i = 0; i < rest_disk.boundary.size(); ++i) {
    const Vec2 uv = cap_uv[rest_disk.vertex_input[rest_disk.boundary[i]]];
    rest_boundary.row(i) << uv.x(), 1 - uv.y();
  }
  const Eigen::MatrixX2d rest_uv = project(rest_disk, floater_weights(rest_disk), rest_boundary);

  // Inner rectangle: each side quadrilateral should hold 1/6 of the area (vertex areas).
  std::vector<int> rest_vertices;
  for (int d = 0; d < rest_disk.vertex_count(); ++d)
    if (rest_disk.vertex_input[d] >= 0 && !on_cap[rest_disk.vertex_input[d]])
      rest_vertices.push_back(d);
  std::array<double, 4> side{0.25, 0.25, 0.25, 0.25};  // bottom, right, top, left margins
  auto quads_for = [&] { return layout(side[3], side[1], side[0], side[2]); };
  auto shares = [&] {
    const auto quads = quads_for();
    std::array<double, 5> area{};
    for (int d : rest_vertices)
      area[locate(quads, rest_uv.row(d).transpose())] += vertex_area[rest_disk.vertex_input[d]];
    return area;
  };
  // One margin for all four sides first: the inner rectangle's share falls as it grows.
  double lo = 0.02, hi = 0.48;
  for (int it = 0; it < 24; ++it) {
    side.fill(0.5 * (lo + hi));
    (shares()[0] > total / 6 ? lo : hi) = side[0];
  }
  // Then each side on its own, in small steps (the sides pull on each other's shares), keeping
  // the most even layout met.
  auto unevenness = [&](const std::array<double, 5>& area) {
    double worst = 0;
    for (double a : area) worst = std::max(worst, std::abs(a / total - 1.0 / 6));
    return worst;
  };
  std::array<double, 4> best = side;
  double best_unevenness = unevenness(shares());
  for (int it = 0; it < 12; ++it) {
    const auto area = shares();
    for (int k = 0; k < 4; ++k) {
      const double ratio = std::clamp(total / 6 / std::max(area[k + 1], 1e-300), 0.5, 2.0);
      side[k] = std::clamp(side[k] * std::pow(ratio, 0.25), 0.02, 0.47);
    }
    const double u = unevenness(shares());
    if (u < best_unevenness) best_unevenness = u, best = side;
  }
  side = best;

  const auto quads = quads_for();
  out.position.assign(nv, Vec3::Zero());
  for (int v = 0; v < nv; ++v)
    if (on_cap[v])
      out.position[v] = Vec3(2 * cap_uv[v].x() - 1, 2 * cap_uv[v].y() - 1, 1).normalized();
  for (int d : rest_vertices) {
    const Vec2 x = rest_uv.row(d).transpose();
    const Quad& q = quads[locate(quads, x)];
    const Vec2 ab = q.parameters(x);
    out.position[rest_disk.vertex_input[d]] = q.cube_at(ab.x(), ab.y()).normalized();
  }

  auto folded = [&] {
    int n = 0;
    for (const auto& f : triangles)
      n += !(sphere_orientation(out.position[f[0]], out.position[f[1]], out.position[f[2]]) > 0);
    return n;
  };
  out.folded_before_repair = folded();
  // Folds are local (seam triangles); many of them mean the construction is a poor fit, and
  // the convex construction is cheaper than repairing them all.
  if (out.folded_before_repair > 0 && out.folded_before_repair <= kMaxRepairs)
    repair_sphere_map(triangles, positions, out.position, kMaxRepairFaces);
  out.folded = folded();
  double solid = 0;
  for (const auto& f : triangles) {
    const Vec3 &a = out.position[f[0]], &b = out.position[f[1]], &c = out.position[f[2]];
    solid += 2 * std::atan2(a.dot(b.cross(c)), 1 + a.dot(b) + b.dot(c) + c.dot(a));
  }
  out.valid = out.folded == 0 && std::abs(solid - 4 * M_PI) < 1e-9;
  if (!out.valid) {
    out.failure = std::to_string(out.folded) + " faces fold across the cube's seams";
    return out;
  }
  reproject_seams(mesh, triangles, positions, out);
  return out;
}

}  // namespace manifold_uv

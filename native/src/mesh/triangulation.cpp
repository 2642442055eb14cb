#include "manifold_uv/mesh/triangulation.h"

#include <Eigen/Geometry>
#include <cmath>

namespace manifold_uv {
namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

bool inside_triangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                     const Eigen::Vector2d& c) {
  return cross2(b - a, p - a) >= 0 && cross2(c - b, p - b) >= 0 && cross2(a - c, p - c) >= 0;
}

// Ear clipping of one polygon projected to its Newell plane; falls back to a fan when no ear
// is found (self-intersecting or degenerate outlines).
void ear_clip(const PolygonMesh& mesh, int f, const Eigen::Vector3d& normal, Triangulation& out) {
  const int b = mesh.face_start[f], n = mesh.face_size(f);
  const Eigen::Vector3d z = normal.normalized();
  const Eigen::Vector3d x = z.unitOrthogonal(), y = z.cross(x);
  std::vector<Eigen::Vector2d> p(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d& q = mesh.positions[mesh.corner_vertex[b + i]];
    p[i] = {q.dot(x), q.dot(y)};
  }
  std::vector<int> ring(n);
  for (int i = 0; i < n; ++i) ring[i] = i;
  auto emit = [&](int i, int j, int k) {
    out.triangles.push_back({mesh.corner_vertex[b + i], mesh.corner_vertex[b + j], mesh.corner_vertex[b + k]});
    out.triangle_corner.push_back({b + i, b + j, b + k});
    out.triangle_face.push_back(f);
  };
  while (ring.size() > 3) {
    const int m = static_cast<int>(ring.size());
    bool clipped = false;
    for (int a = 0; a < m && !clipped; ++a) {
      const int i = ring[(a + m - 1) % m], j = ring[a], k = ring[(a + 1) % m];
      if (cross2(p[j] - p[i], p[k] - p[j]) <= 0) continue;  // reflex or flat corner
      bool empty = true;
      for (int r : ring)
        if (r != i && r != j && r != k && inside_triangle(p[r], p[i], p[j], p[k])) {
          empty = false;
          break;
        }
      if (!empty) continue;
      emit(i, j, k);
      ring.erase(ring.begin() + a);
      clipped = true;
    }
    if (!clipped) {  // no proper ear: fan the rest
      for (std::size_t a = 1; a + 1 < ring.size(); ++a) emit(ring[0], ring[a], ring[a + 1]);
      return;
    }
  }
  emit(ring[0], ring[1], ring[2]);
}

}  // namespace

Triangulation triangulate(const PolygonMesh& mesh) {
  Triangulation out;
  const std::size_t expected = mesh.corner_vertex.size() - 2 * static_cast<std::size_t>(mesh.face_count());
  out.triangles.reserve(expected);
  out.triangle_face.reserve(expected);
  out.triangle_corner.reserve(expected);
  for (int f = 0; f < mesh.face_count(); ++f) {
    const int b = mesh.face_start[f], n = mesh.face_size(f);
    const int* v = &mesh.corner_vertex[b];
    if (n == 3) {
      out.triangles.push_back({v[0], v[1], v[2]});
      out.triangle_corner.push_back({b, b + 1, b + 2});
      out.triangle_face.push_back(f);
      continue;
    }
    const Eigen::Vector3d normal = newell_normal(mesh, f);
    if (n == 4) {
      // Split along the diagonal whose two triangles both face the polygon's way; of two
      // such diagonals take the shorter.
      const Eigen::Vector3d* q[4];
      for (int i = 0; i < 4; ++i) q[i] = &mesh.positions[v[i]];
      auto facing = [&](int i, int j, int k) { return (*q[j] - *q[i]).cross(*q[k] - *q[i]).dot(normal) > 0; };
      const bool d02 = facing(0, 1, 2) && facing(0, 2, 3);
      const bool d13 = facing(1, 2, 3) && facing(1, 3, 0);
      const bool use13 = d13 && (!d02 || (*q[1] - *q[3]).squaredNorm() < (*q[0] - *q[2]).squaredNorm());
      const int s = use13 ? 1 : 0;
      const int a = s, bb = (s + 1) % 4, c = (s + 2) % 4, d = (s + 3) % 4;
      out.triangles.push_back({v[a], v[bb], v[c]});
      out.triangle_corner.push_back({b + a, b + bb, b + c});
      out.triangle_face.push_back(f);
      out.triangles.push_back({v[a], v[c], v[d]});
      out.triangle_corner.push_back({b + a, b + c, b + d});
      out.triangle_face.push_back(f);
      continue;
    }
    if (normal.squaredNorm() == 0) {
      for (int i = 1; i + 1 < n; ++i) {
        out.triangles.push_back({v[0], v[i], v[i + 1]});
        out.triangle_corner.push_back({b, b + i, b + i + 1});
        out.triangle_face.push_back(f);
      }
      continue;
    }
    ear_clip(mesh, f, normal, out);
  }
  return out;
}

Eigen::Vector3d newell_normal(const PolygonMesh& mesh, int f) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  const int b = mesh.face_start[f], e = mesh.face_start[f + 1];
  for (int k = b; k < e; ++k) {
    const Eigen::Vector3d& p = mesh.positions[mesh.corner_vertex[k]];
    const Eigen::Vector3d& q = mesh.positions[mesh.corner_vertex[k + 1 < e ? k + 1 : b]];
    n += p.cross(q);
  }
  return n;
}

double polygon_area(const PolygonMesh& mesh, int f) { return 0.5 * newell_normal(mesh, f).norm(); }

}  // namespace manifold_uv

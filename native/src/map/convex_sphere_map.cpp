#include "manifold_uv/map/convex_sphere_map.h"

#include <Eigen/Geometry>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "manifold_uv/map/centroid_system.h"

namespace manifold_uv {
namespace {

Eigen::Vector2d perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

// Breadth-first hop distances over the faces from `from`.
std::vector<int> face_distances(const HalfedgeMesh& m, int from) {
  std::vector<int> d(m.face_count(), -1), queue{from};
  d[from] = 0;
  for (std::size_t i = 0; i < queue.size(); ++i) {
    const int f = queue[i], h0 = m.face_halfedge(f);
    int h = h0;
    do {
      const int g = m.face(m.twin(h));
      if (d[g] < 0) d[g] = d[f] + 1, queue.push_back(g);
      h = m.next(h);
    } while (h != h0);
  }
  return d;
}

// A face near the middle of the dual graph: the Tutte embedding squeezes faces the more the
// farther they are from the outer face, so a central outer face keeps the squeeze shallow
// (and the arithmetic exact enough). Midpoint of a double-sweep diameter path.
int central_face(const HalfedgeMesh& m) {
  const std::vector<int> d0 = face_distances(m, 0);
  const int a = static_cast<int>(std::max_element(d0.begin(), d0.end()) - d0.begin());
  const std::vector<int> da = face_distances(m, a);
  const int b = static_cast<int>(std::max_element(da.begin(), da.end()) - da.begin());
  const std::vector<int> db = face_distances(m, b);
  int best = a, best_ecc = std::numeric_limits<int>::max();
  for (int f = 0; f < m.face_count(); ++f) {
    const int ecc = std::max(da[f], db[f]);
    if (ecc < best_ecc) best_ecc = ecc, best = f;
  }
  return best;
}

}  // namespace

SphereMapResult convex_sphere_map(const HalfedgeMesh& m, const std::vector<double>& weights, int outer_face) {
  const int nv = m.vertex_count(), nf = m.face_count(), nh = m.halfedge_count();
  for (int h = 0; h < nh; ++h)
    if (!(weights[h] > 0) || weights[h] != weights[m.twin(h)])
      throw std::invalid_argument("convex_sphere_map: weights must be positive and symmetric (halfedge " +
                                  std::to_string(h) + ")");
  SphereMapResult result;
  if (outer_face < 0) outer_face = central_face(m);
  result.outer_face = outer_face;

  // Tutte embedding: the outer face's corners on a triangle, clockwise so that every other
  // face comes out counter-clockwise; the rest at the weighted centroids of their neighbours.
  std::vector<int> corner(3);
  {
    int h = m.face_halfedge(outer_face);
    for (int k = 0; k < 3; ++k, h = m.next(h)) corner[k] = m.tail(h);
  }
  Eigen::MatrixX2d x = Eigen::MatrixX2d::Zero(nv, 2);
  std::vector<char> free(nv, 1);
  for (int k = 0; k < 3; ++k) {
    x.row(corner[k]) << std::cos(-2 * M_PI * k / 3), std::sin(-2 * M_PI * k / 3);
    free[corner[k]] = 0;
  }
  solve_centroid_system(m, weights, free, nullptr, true, x);
  std::vector<Eigen::Vector2d> p(nv);
  for (int v = 0; v < nv; ++v) p[v] = x.row(v).transpose();

  // Maxwell–Cremona: one affine height function per face, the gradient jumping by
  // ω_ij · perp(p_j - p_i) across edge ij, consistent around every interior vertex because
  // the weights balance there. Breadth-first over the faces, the outer face excluded.
  std::vector<Eigen::Vector2d> gradient(nf);
  std::vector<double> offset(nf);
  std::vector<char> done(nf, 0);
  std::vector<int> queue;
  const int start = outer_face == 0 ? 1 : 0;
  gradient[start].setZero();
  offset[start] = 0;
  done[start] = 1;
  done[outer_face] = 1;
  queue.push_back(start);
  for (std::size_t i = 0; i < queue.size(); ++i) {
    const int f = queue[i], h0 = m.face_halfedge(f);
    int h = h0;
    do {
      const int g = m.face(m.twin(h));
      if (!done[g]) {
        const Eigen::Vector2d& pi = p[m.tail(h)];
        gradient[g] = gradient[f] + weights[h] * perp(p[m.head(h)] - pi);
        offset[g] = offset[f] + (gradient[f] - gradient[g]).dot(pi);
        done[g] = 1;
        queue.push_back(g);
      }
      h = m.next(h);
    } while (h != h0);
  }
  std::vector<double> z(nv, 0);
  for (int f = 0; f < nf; ++f) {
    if (f == outer_face) continue;
    int h = m.face_halfedge(f);
    for (int k = 0; k < 3; ++k, h = m.next(h)) z[m.tail(h)] = gradient[f].dot(p[m.tail(h)]) + offset[f];
  }

  // Polytope vertices, whitened (an affine map keeps the polytope convex and rounds it, which
  // spreads the faces more evenly over the sphere), then projected from the vertex centroid,
  // an interior point.
  std::vector<Eigen::Vector3d> q;
  std::vector<int> used;
  for (int v = 0; v < nv; ++v)
    if (m.vertex_halfedge(v) >= 0) used.push_back(v);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int v : used) mean += Eigen::Vector3d(p[v].x(), p[v].y(), z[v]);
  mean /= static_cast<double>(used.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int v : used) {
    const Eigen::Vector3d d = Eigen::Vector3d(p[v].x(), p[v].y(), z[v]) - mean;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Vector3d scale = eig.eigenvalues().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
  const Eigen::Matrix3d whiten = scale.asDiagonal() * eig.eigenvectors().transpose();
  result.position.assign(nv, Eigen::Vector3d::Zero());
  for (int v : used) result.position[v] = (whiten * (Eigen::Vector3d(p[v].x(), p[v].y(), z[v]) - mean)).normalized();

  // Orientation: make det(p0, p1, p2) positive (whitening or the lift may mirror).
  double volume = 0;
  for (int f = 0; f < nf; ++f) {
    const int h = m.face_halfedge(f);
    volume += result.position[m.tail(h)].dot(result.position[m.head(h)].cross(result.position[m.head(m.next(h))]));
  }
  if (volume < 0)
    for (auto& s : result.position) s.x() = -s.x();
  return result;
}

}  // namespace manifold_uv

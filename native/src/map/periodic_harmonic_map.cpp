#include "manifold_uv/map/periodic_harmonic_map.h"

#include <cmath>

#include "manifold_uv/error.h"
#include "manifold_uv/map/centroid_system.h"

namespace manifold_uv {

namespace {

std::vector<char> free_vertices(const HalfedgeMesh& m, const HomologyBasis& basis) {
  std::vector<char> free(m.vertex_count(), 1);
  free[basis.base_vertex] = 0;
  return free;
}

}  // namespace

std::unique_ptr<CentroidSystem> periodic_harmonic_system(const HalfedgeMesh& m,
                                                         const HomologyBasis& basis) {
  return std::make_unique<CentroidSystem>(m, free_vertices(m, basis));
}

PeriodicMap periodic_harmonic_map(const HalfedgeMesh& m, const HomologyBasis& basis,
                                  const std::vector<double>& weights, CentroidSystem* system) {
  if (basis.loops.size() != 2)
    throw InputError("a periodic map needs a surface of genus 1; the homology basis has " +
                     std::to_string(basis.loops.size()) + " loops");
  const int nv = m.vertex_count(), nh = m.halfedge_count();
  for (int h = 0; h < nh; ++h)
    if (!(weights[h] > 0) || weights[h] != weights[m.twin(h)])
      throw std::invalid_argument("periodic_harmonic_map: weights must be positive and symmetric (halfedge " +
                                  std::to_string(h) + ")");
  PeriodicMap map;
  map.shift.resize(nh);
  for (int h = 0; h < nh; ++h) map.shift[h] = {basis.cocycles[0][h], basis.cocycles[1][h]};

  // The base vertex is pinned at 0 (the map is defined up to a translation); with symmetric
  // weights its own equation then holds too.
  std::vector<Eigen::Vector2d> offsets(nh);
  for (int h = 0; h < nh; ++h) offsets[h] = map.shift[h].cast<double>();
  Eigen::MatrixX2d x = Eigen::MatrixX2d::Zero(nv, 2);
  std::unique_ptr<CentroidSystem> own;
  if (!system) own = periodic_harmonic_system(m, basis), system = own.get();
  system->solve(weights, &offsets, true, x);

  // The degree of the map is the sign of the total signed area in the cover; flip it by
  // exchanging the loops' roles.
  map.position.resize(nv);
  for (int v = 0; v < nv; ++v) map.position[v] = x.row(v).transpose();
  double area = 0;
  for (int f = 0; f < m.face_count(); ++f) {
    const auto t = cover_triangle(m, map, f);
    area += 0.5 * ((t[1] - t[0]).x() * (t[2] - t[0]).y() - (t[1] - t[0]).y() * (t[2] - t[0]).x());
  }
  if (area < 0) {
    map.swapped = true;
    for (auto& p : map.position) std::swap(p.x(), p.y());
    for (auto& k : map.shift) std::swap(k.x(), k.y());
  }
  // Into the fundamental domain: shift each vertex by an integer vector and compensate the
  // edges' translations.
  std::vector<Eigen::Vector2i> cell(nv);
  for (int v = 0; v < nv; ++v) {
    for (int a = 0; a < 2; ++a) {
      double& p = map.position[v][a];
      cell[v][a] = static_cast<int>(std::floor(p));
      p -= cell[v][a];
      if (p >= 1) p -= 1, cell[v][a] += 1;  // -1e-17 + 1 rounds to 1
    }
  }
  for (int h = 0; h < nh; ++h) map.shift[h] += cell[m.head(h)] - cell[m.tail(h)];
  return map;
}

std::array<Eigen::Vector2d, 3> cover_triangle(const HalfedgeMesh& m, const PeriodicMap& map, int f) {
  const int h0 = m.face_halfedge(f), h1 = m.next(h0);
  const Eigen::Vector2d p0 = map.position[m.tail(h0)];
  const Eigen::Vector2d p1 = map.position[m.head(h0)] + map.shift[h0].cast<double>();
  const Eigen::Vector2d p2 = map.position[m.head(h1)] + (map.shift[h0] + map.shift[h1]).cast<double>();
  return {p0, p1, p2};
}

}  // namespace manifold_uv

#pragma once
/// \file The cylinder map without a seam: the annulus onto the flat cylinder (R/Z) × [0,1],
/// one rim on t = 0 and the other on t = 1 (each by arc length), every interior vertex the
/// weighted centroid of its neighbours in the universal cover, where edges crossing a path
/// between the rims carry a translation by 1 in s. Tutte's theorem in the periodic strip:
/// with positive weights and no interior edge joining two vertices of one rim (split those
/// first), the map is a bijection.
#include <memory>
#include <vector>

#include "manifold_uv/map/periodic_harmonic_map.h"

namespace manifold_uv {

/// Interior edges (as a halfedge each) whose two ends lie on the same boundary loop: the
/// cylinder's dividing edges, to split before periodic_strip_map.
std::vector<int> same_rim_edges(const HalfedgeMesh& mesh);

/// mesh: a triangulated annulus (genus 0, two boundary loops; InputError otherwise).
/// weights: #H positive, weight[h] that of head(h) in tail(h)'s equation; symmetric weights
/// (weight[h] == weight[twin(h)]) are solved by Cholesky, others by LU. system: nullptr, or
/// periodic_strip_system(mesh), kept across calls with new weights (its symbolic
/// factorisation is reused). Returns positions in [0,1) × [0,1] and per-halfedge translations
/// (only their s part is non-zero). Cost O(#H log #H) for the path, one sparse factorisation.
PeriodicMap periodic_strip_map(const HalfedgeMesh& mesh, const std::vector<Eigen::Vector3d>& positions,
                               const std::vector<double>& weights, CentroidSystem* system = nullptr);

/// The centroid system periodic_strip_map solves: the interior vertices free.
std::unique_ptr<CentroidSystem> periodic_strip_system(const HalfedgeMesh& mesh);

}  // namespace manifold_uv

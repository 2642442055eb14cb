#pragma once
/// \file A smoother sphere map for the fit of a coarse sphere component. The builders' maps
/// minimise stretch, and on a few hundred vertices their vertex positions wander from any
/// smooth map by a large part of an edge (a 162-vertex icosphere: 0.12 rad RMS from the
/// radial map, whose edges span 0.3 rad); the spline, a few edges per cell there, turns that
/// into curvature noise (K 134% RMS off, against 1.8% through the radial map). Gauss–Seidel
/// sweeps toward the cotangent-weighted centroid (the discrete harmonic map of the conformal
/// energy, which on a round mesh is near the radial map) smooth it out, bounded to each star's
/// kernel so that the map stays a bijection.
#include <optional>

#include "manifold_uv/map/parameterization.h"
#include "manifold_uv/mesh/polygon_mesh.h"

namespace manifold_uv {

/// Sphere components of at most this many vertices are fitted through smooth_sphere_map.
constexpr int kSmoothSphereMaxVertices = 2000;
/// Sweeps of the harmonic relax, and how much it may raise the map's L2 stretch (a conformal
/// map crushes long protrusions: such a map is left as it is). On the 162-vertex icosphere 20
/// sweeps take K from 134% to 2.0% RMS off (at most 2.05% over six rotations; with
/// mean-value weights 8.5%), 100 sweeps to 2.1%: the map drifts slowly along the Möbius maps.
constexpr int kSmoothSphereSweeps = 20;
constexpr double kSmoothSphereStretchRise = 1.1;

/// `map` (a bijective sphere map of `mesh`'s component) with its vertices relaxed by `sweeps`
/// harmonic sweeps (cotangent weights, floored at 1e-3 of their mean where obtuse angles make
/// them negative), its triangles re-charted (each in the partition chart of its centroid, or
/// else the first chart holding all its corners) and per-chart corners recomputed, its inverse
/// rebuilt and its distortion measured again. nullopt when the map is not a bijective sphere
/// map, when a triangle then has no chart, or when the L2 stretch rises by more than
/// `stretch_rise`. Cost O(sweeps · #T) plus O(#T · charts).
std::optional<ComponentMap> smooth_sphere_map(const PolygonMesh& mesh, const ComponentMap& map,
                                              int sweeps = kSmoothSphereSweeps,
                                              double stretch_rise = kSmoothSphereStretchRise);

}  // namespace manifold_uv

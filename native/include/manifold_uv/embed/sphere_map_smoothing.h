#pragma once
/// \file A smoother sphere map for the fit of a coarse sphere component. The builders' maps
/// minimise stretch, and on a few hundred vertices their vertex positions wander from any
/// smooth map by a large part of an edge (a 162-vertex icosphere: 0.12 rad RMS from the
/// radial map, whose edges span 0.3 rad); the spline, a few edges per cell there, turns that
/// into curvature noise (K 134% RMS off, against 1.8% through the radial map). Gauss–Seidel
/// sweeps toward the mean-value-weighted centroid (the discrete harmonic map, close to
/// conformal) smooth it out, bounded to each star's kernel so that the map stays a bijection.
#include <optional>

#include "manifold_uv/map/parameterization.h"
#include "manifold_uv/mesh/polygon_mesh.h"

namespace manifold_uv {

/// Sphere components of at most this many vertices are fitted through smooth_sphere_map.
constexpr int kSmoothSphereMaxVertices = 2000;
/// Sweeps of the harmonic relax, and how much it may raise the map's L2 stretch (a conformal
/// map crushes long protrusions: such a map is left as it is). On the 162-vertex icosphere 20
/// sweeps take K from 134% to 8.5% RMS off; 200 drift towards a Möbius degeneration (9.4%).
constexpr int kSmoothSphereSweeps = 20;
constexpr double kSmoothSphereStretchRise = 1.1;

/// The fit of a smoothed map: a thin-plate weight of at least 1e-2 and at least 3 parameter
/// corrections, for charts of a hundred samples or so (the icosphere: K 8.5% → 4.7%, H 4.3%
/// → 2.3% RMS, against 1.8% and 0.9% through the exact radial map).
constexpr double kSmoothSphereSmoothness = 1e-2;
constexpr int kSmoothSphereCorrections = 3;

/// `map` (a bijective sphere map of `mesh`'s component) with its vertices relaxed by `sweeps`
/// harmonic sweeps, its triangles re-charted (each in the partition chart of its centroid, or
/// else the first chart holding all its corners) and per-chart corners recomputed; the inverse
/// is dropped and the distortion measured again. nullopt when the map is not a bijective sphere
/// map, when a triangle then has no chart, or when the L2 stretch rises by more than
/// `stretch_rise`. Cost O(sweeps · #T) plus O(#T · charts).
std::optional<ComponentMap> smooth_sphere_map(const PolygonMesh& mesh, const ComponentMap& map,
                                              int sweeps = kSmoothSphereSweeps,
                                              double stretch_rise = kSmoothSphereStretchRise);

}  // namespace manifold_uv

#pragma once
/// \file The mesh → manifold map of §5 for a whole mesh: per connected component, the builder
/// of its manifold, the checks of §5.3, the outputs per triangle and corner, distortion, and
/// the packed atlas over all components. Field names are those of INTERFACES.md
/// (`manifold-uv map`, `parameterize`).
#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "manifold_uv/atlas/atlas.h"
#include "manifold_uv/map/atlas_packing.h"
#include "manifold_uv/map/distortion.h"
#include "manifold_uv/topology/topology.h"

namespace manifold_uv {

/// Which sphere map to build (§5.4.4): the paper's disk-of-1/6-area construction, the convex
/// construction with a guarantee (convex_sphere_map.h), or the paper's where it verifies and
/// the convex one where it folds.
enum class SphereConstruction { automatic, paper, convex };

struct MapOptions {
  CapHoles cap_holes = CapHoles::automatic;
  PackOptions pack;
  /// Relax after the initial map (§5.4), kept only where it lowers the L2 stretch and never
  /// breaking validity. Plane: re-projections of the whole square with Yoshizawa's stretch
  /// weights (one sparse solve each), then kernel-bounded sweeps toward the stretch-weighted
  /// centroid (stretch_relax.h). Sphere (relax_resolves > 0): rounds of stretch-reweighted
  /// convex maps (sphere_stretch.h), then kernel-bounded sweeps on the sphere (sphere_relax.h).
  /// The defaults cost about one more solve on the plane; 0 and 0 keep the initial map.
  int relax_resolves = 1, relax_sweeps = 5;
  /// Plane components above this many triangles skip the relax's re-projections (each costs
  /// as much as the map's own solve: 1.6 s CPU on the 400k-triangle disk of
  /// bench/bench_map_disk.cpp, where it lowered the L2 stretch only from 1.282 to 1.280).
  int relax_max_triangles = 200000;
  /// Torus and cylinder: area re-weighting rounds tried (periodic_relax.h) on maps whose
  /// area_max exceeds 20 (one round above 100k triangles); each costs one numeric
  /// factorisation and is kept only if the map stays valid and both the area RMS and the L2
  /// stretch drop. 0 keeps the harmonic (Tutte) map.
  int periodic_relax_rounds = 10;
  SphereConstruction sphere = SphereConstruction::automatic;
};

/// The inverse map of one component (§5.3, "inverting these functions"): canonical points
/// back to triangles and barycentric coordinates.
class InverseMap {
 public:
  virtual ~InverseMap() = default;
  /// Index into the component's triangles and barycentric coordinates of canonical point P,
  /// or triangle -1 where no triangle holds it (a capped hole, or a point off the surface).
  virtual std::pair<int, Eigen::Vector3d> locate(const Eigen::Vector3d& P) const = 0;
};

struct ComponentMap {
  ManifoldKind manifold = ManifoldKind::plane;
  int genus = 0, holes_capped = 0, charts = 0;
  /// The checks of §5.3 hold: every face positively oriented on the canonical surface (in
  /// the chart for the plane, the cover for the torus, det > 0 on the sphere) and the areas
  /// add up to the domain's (1, or 4π for the sphere's solid angles).
  bool bijective = false;
  int flipped_faces = 0;
  /// Faces whose three corners no single chart's window holds (possible on meshes of a few
  /// faces, e.g. a tetrahedron's faces are too large for any of the sphere's charts, and on
  /// stretched n-holed torus maps). The n-holed torus's are still given a chart, in its
  /// extended frame (triangle_chart); they are counted here all the same.
  int faces_without_chart = 0;
  /// Why the map is not bijective (empty when it is).
  std::string failure;
  /// Sphere components: "paper" or "convex", the construction that made the map.
  std::string construction;
  /// Faces the builder's first map had flipped, which the repair then re-projected.
  int repaired_faces = 0;
  Distortion distortion;
  /// Total length of the cutting loops (torus), relative to the bounding diagonal.
  std::optional<double> loops_length;
  double seconds = 0;

  /// #T input triangles of the component (input vertex indices; virtual caps left out).
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> triangle_face;
  std::vector<std::array<int, 3>> triangle_corner;
  /// #T a chart holding the whole triangle; where no chart's window does, -1, except on the
  /// n-holed torus: there the chart that misses it least (the smallest hyperbolic excess of
  /// chart_fit_relax.h, ties to the lower chart), whose extended frame (NTorusAtlas, every
  /// chart map is one LFT on the whole Poincaré disk) holds the triangle's connected copy as a
  /// positive geodesic triangle. in_extended_frame() tells the two apart.
  std::vector<int> triangle_chart;
  /// #T the corners in triangle_chart (in its extended frame for in_extended_frame triangles:
  /// st beyond the window, |st| < 1 / scale; triangle_point parametrises them as inside).
  std::vector<std::array<Eigen::Vector2d, 3>> corner_st;
  /// #T × 3 × charts × 2, row-major: corners in every chart, NaN where a chart's window does
  /// not hold the whole triangle (in every chart for in_extended_frame triangles).
  std::vector<double> chart_st;
  /// #T corners on the canonical surface.
  std::vector<std::array<Eigen::Vector3d, 3>> corner_canonical;
  /// #n input vertices of the component and their canonical points.
  std::vector<int> vertex_ids;
  std::vector<Eigen::Vector3d> vertex_canonical;

  std::shared_ptr<const InverseMap> inverse;
};

struct Parameterization {
  std::vector<ComponentMap> components;
  /// #L packed atlas coordinates of every input corner.
  std::vector<Eigen::Vector2d> corner_atlas_uv;
  /// #F component and partition chart of every input polygon.
  std::vector<int> face_component, face_partition;
  int islands = 0;
  double utilisation = 0;
  double seconds = 0;
};

/// Whether triangle t of an n-holed torus map is held by no chart window, its corner_st in
/// triangle_chart's extended frame (chart_st NaN there). False on the other manifolds and
/// where chart_st is not #T × 3 × charts × 2. O(1); precondition 0 ≤ t < #T.
bool in_extended_frame(const ComponentMap& map, int t);

/// Maps every component of the mesh onto the manifold of its topology. Throws InputError for
/// bad meshes (as analyze() does) and for non-orientable components. A component whose map
/// cannot be verified is returned with bijective false and the reason in `failure`.
Parameterization parameterize(const PolygonMesh& mesh, const MapOptions& options = {});

}  // namespace manifold_uv

#pragma once
/// \file The input polygon mesh's subdivision limit surface, evaluated exactly per base face
/// with OpenSubdiv's Bfr, closest points on it, and the comparison of a manifold surface
/// against it (issue #6, item 4). OpenSubdiv stays behind a pimpl.
///
/// Scheme: Loop when every face is a triangle, Catmull-Clark ("catmark") otherwise. Boundaries
/// interpolate edges and corners (Sdc VTX_BOUNDARY_EDGE_AND_CORNER: a boundary vertex of
/// valence two stays a sharp corner, so an open quad grid keeps its four corners). Face-varying
/// data is not used.
///
/// What (face, u, v) means: Bfr's own parameterization of base face `face`.
///  - Loop, triangles: u, v >= 0, u + v <= 1; the face's corners 0, 1, 2 sit at (0,0), (1,0),
///    (0,1).
///  - Catmark, quads: (u, v) in [0,1]^2; corners 0..3 at (0,0), (1,0), (1,1), (0,1).
///  - Catmark, triangles and n-gons (N != 4): Bfr's quadrangulated sub-faces. The face is split
///    into N quads, one per corner; sub-face i occupies the tile [x, x+1/2] x [y, y+1/2] with
///    x = i mod W, y = floor(i / W), W = ceil(sqrt(N)); the tile's origin is corner i and its
///    (x+1/2, y+1/2) corner is the face centre, its u runs along the edge from corner i to
///    corner i+1. Points between tiles are outside the domain.
/// A face that topology analysis re-orients (wound against the rest of its component) is handed
/// to OpenSubdiv reversed, corners 0, N-1, ..., 1, and its (u, v) refer to that order; so
/// normals follow each component's majority winding.
#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "manifold_uv/mesh/polygon_mesh.h"

namespace manifold_uv {

/// The limit surface at one (face, u, v).
struct LimitPoint {
  /// Position S(u, v) and unit normal (Su x Sv) / |Su x Sv|, which follows the mesh's winding.
  Eigen::Vector3d position, normal;
  /// Gaussian curvature K = (LN - M^2) / (EG - F^2) and mean curvature
  /// H = -(EN - 2FM + GL) / (2 (EG - F^2)), with L = Suu.n, M = Suv.n, N = Svv.n, so H > 0 on a
  /// sphere whose normals point outwards (the convention of INTERFACES.md). All three are 0
  /// where the tangent frame degenerates (Su x Sv = 0).
  double gaussian, mean;
  /// First and second partial derivatives in the face's (u, v).
  Eigen::Vector3d du, dv, duu, duv, dvv;
};

/// The foot point of one query on the limit surface.
struct ClosestPoint {
  /// Euclidean distance from the query to the foot point (absolute, in mesh units).
  double distance;
  /// Base face and Bfr coordinates (see the file comment) of the foot point.
  int face;
  double u, v;
};

/// The input polygon mesh's limit surface (Bfr). Surfaces per face are built on demand and
/// kept; the class is deterministic but not thread-safe (not even its const methods).
class LimitSurface {
 public:
  /// mesh  a polygon mesh that passes validate(), with manifold edges and vertices and
  ///       orientable components (faces wound against their component are re-oriented, see
  ///       the file comment); otherwise throws InputError naming the offence.
  /// Cost: O(#F) to build the topology; closest-point structures are built on first use.
  explicit LimitSurface(const PolygonMesh& mesh);
  ~LimitSurface();
  LimitSurface(LimitSurface&&) noexcept;
  LimitSurface& operator=(LimitSurface&&) noexcept;
  LimitSurface(const LimitSurface&) = delete;
  LimitSurface& operator=(const LimitSurface&) = delete;

  /// "loop" for an all-triangle mesh, "catmark" otherwise.
  const std::string& scheme() const;
  /// #F, the number of base faces.
  int face_count() const;

  /// Position, derivatives, normal and curvatures at (u, v) of base face `face` (coordinates as
  /// in the file comment). Throws InputError for a face index out of range or a (u, v) that is
  /// not finite or lies outside the face's domain by more than 1e-9. Cost: O(patch size) once
  /// the face's surface is built (on its first evaluation).
  LimitPoint evaluate(int face, double u, double v) const;

  /// Whether (u, v) lies in the domain of base face `face` (within `tolerance`).
  bool in_domain(int face, double u, double v, double tolerance = 1e-12) const;

  /// How far the limit surface lies from the flat mesh over base faces `faces` (indices, any
  /// order, repeats allowed), in mesh units: the largest |S(u, v) − flat(u, v)| over a grid of
  /// `steps` intervals per side on each triangle and its centroid (Loop: flat is the
  /// barycentric point (1 − u − v, u, v) of the corners) and on each quad (Catmull–Clark:
  /// bilinear), and over the corners
  /// and the centre (the corners' mean) of other faces. A peer for a smooth surface fitted to a
  /// coarse mesh (coarse_embedding.h): a regular tetrahedron's Loop limit lies 0.8 of the
  /// circumradius inside its vertices. Throws InputError for a face out of range or steps < 1.
  /// Cost: O(#faces · steps²) evaluations.
  double mesh_distance(const std::vector<int>& faces, int steps = 8) const;

  /// points  #P query points; returns #P closest points on the limit surface.
  /// A kd-tree over dense samples of every patch seeds a few projected Newton steps on the
  /// patch, continued on the neighbouring faces when the foot point reaches a patch edge.
  /// Cost: 16 evaluations per quad or triangle (9 per n-gon sub-face) and a kd-tree to build,
  /// once (about 1.2 s for 100k faces); then 20k to 60k queries per second (bench_limit).
  std::vector<ClosestPoint> closest_points(const std::vector<Eigen::Vector3d>& points) const;

  /// The OpenSubdiv side, opaque here (defined in native/src/embed/limit_surface_impl.h).
  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// The fields `opensubdiv` of `manifold-uv embed` (INTERFACES.md).
struct LimitComparison {
  std::string scheme;
  /// RMS and max closest-point distance from the samples to the limit surface, divided by the
  /// bounding diagonal.
  double distance_rms, distance_max;
  /// RMS over the samples of (K_sample - K_limit(foot point)), times diagonal^2: absolute but
  /// scale-free (a sphere, whose bounding diagonal is 2 sqrt(3) r, has K * diagonal^2 = 12).
  double gaussian_rms_difference;
  /// The limit surface's own distance from the component's flat faces
  /// (LimitSurface::mesh_distance), divided by the bounding diagonal: the peer of the manifold
  /// surface's distance from the mesh. On triangle meshes distance_max is at most this plus the
  /// largest distance of a sample from its flat centroid (the triangle inequality).
  double mesh_distance_max = NAN;
};

/// limit     the input mesh's limit surface
/// diagonal  the input mesh's bounding diagonal (bounding_diagonal(mesh)), > 0
/// samples   #S points of the manifold surface, gaussian #S their Gaussian curvature
/// Throws InputError for mismatched sizes, no samples, a non-positive diagonal or non-finite
/// input. Cost: one closest_points() query per sample.
LimitComparison compare_with_limit(const LimitSurface& limit, double diagonal,
                                   const std::vector<Eigen::Vector3d>& samples,
                                   const std::vector<double>& gaussian);

}  // namespace manifold_uv

#pragma once
// Internals of LimitSurface shared by its evaluation and closest-point sources; OpenSubdiv
// appears only here and in those sources.
#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/surface.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <memory>
#include <string>
#include <vector>

#include "manifold_uv/embed/limit_surface.h"

namespace manifold_uv {

class ClosestPointIndex;

/// Position and derivatives in a face's Bfr (u, v).
struct LimitDerivatives {
  Eigen::Vector3d p, du, dv, duu, duv, dvv;
};

struct LimitSurface::Impl {
  std::string scheme;
  OpenSubdiv::Sdc::SchemeType scheme_type;
  /// #V x 3 control points, interleaved, as Bfr gathers them.
  std::vector<double> control_points;
  /// Faces as handed to OpenSubdiv (re-oriented faces reversed), CSR like PolygonMesh.
  std::vector<int> face_start, face_vertex;
  std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> refiner;
  std::unique_ptr<OpenSubdiv::Bfr::RefinerSurfaceFactory<>> factory;

  struct Patch {
    OpenSubdiv::Bfr::Surface<double> surface;
    std::vector<double> points;
  };
  /// #F patches, built on first use (deterministic: a patch depends only on its face).
  mutable std::vector<std::unique_ptr<Patch>> patches;
  mutable std::unique_ptr<ClosestPointIndex> closest;

  Impl();
  ~Impl();

  int face_count() const { return static_cast<int>(face_start.size()) - 1; }
  int face_size(int f) const { return face_start[f + 1] - face_start[f]; }
  OpenSubdiv::Bfr::Parameterization parameterization(int f) const;
  const Patch& patch(int f) const;
  /// Unchecked evaluation at Bfr (u, v) of face f.
  LimitDerivatives derivatives(int f, double u, double v) const;
};

/// Normal and curvatures from derivatives (the LimitPoint of the public header).
LimitPoint limit_point(const LimitDerivatives& d);

}  // namespace manifold_uv

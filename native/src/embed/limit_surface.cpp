#include "manifold_uv/embed/limit_surface.h"

#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "limit_surface_closest_point.h"
#include "limit_surface_impl.h"
#include "manifold_uv/error.h"
#include "manifold_uv/topology/topology.h"

namespace manifold_uv {

namespace osd = OpenSubdiv;

namespace {
constexpr int kIrregularDepth = 6;
}  // namespace

LimitSurface::Impl::Impl() = default;
LimitSurface::Impl::~Impl() = default;

osd::Bfr::Parameterization LimitSurface::Impl::parameterization(int f) const {
  return osd::Bfr::Parameterization(scheme_type, face_size(f));
}

const LimitSurface::Impl::Patch& LimitSurface::Impl::patch(int f) const {
  if (!patches[f]) {
    auto p = std::make_unique<Patch>();
    // Every face has a limit surface: boundaries are interpolated and the mesh is manifold.
    if (!factory->InitVertexSurface(f, &p->surface))
      throw std::logic_error("OpenSubdiv could not build the limit surface of face " +
                             std::to_string(f));
    p->points.resize(3 * static_cast<std::size_t>(p->surface.GetNumPatchPoints()));
    p->surface.PreparePatchPoints(control_points.data(), 3, p->points.data(), 3);
    patches[f] = std::move(p);
  }
  return *patches[f];
}

LimitDerivatives LimitSurface::Impl::derivatives(int f, double u, double v) const {
  const Patch& p = patch(f);
  LimitDerivatives d;
  const double uv[2] = {u, v};
  p.surface.Evaluate(uv, p.points.data(), 3, d.p.data(), d.du.data(), d.dv.data(), d.duu.data(),
                     d.duv.data(), d.dvv.data());
  if (scheme_type == osd::Sdc::SCHEME_LOOP && !p.surface.IsRegular()) {
    // OpenSubdiv 3.5 scales the second derivatives of the rotated (middle) sub-triangles of an
    // irregular Loop patch by -4^depth instead of 4^depth (Far's EvaluatePatchBasis applies the
    // rotation's sign to d2Scale as well), while positions and first derivatives are right.
    // One-sided differences of the first derivatives tell the sign; the values stay Bfr's.
    // Steps stay inside the triangle (backwards near the u + v = 1 edge).
    const double h = u + v + 1e-5 <= 1 ? 1e-5 : -1e-5;
    Eigen::Vector3d p1, du_u, dv_u, du_v, dv_v;
    const double at_u[2] = {u + h, v}, at_v[2] = {u, v + h};
    p.surface.Evaluate(at_u, p.points.data(), 3, p1.data(), du_u.data(), dv_u.data());
    p.surface.Evaluate(at_v, p.points.data(), 3, p1.data(), du_v.data(), dv_v.data());
    const double agreement =
        d.duu.dot(du_u - d.du) + d.duv.dot(dv_u - d.dv) + d.dvv.dot(dv_v - d.dv);
    if (agreement * h < 0) d.duu = -d.duu, d.duv = -d.duv, d.dvv = -d.dvv;
  }
  return d;
}

LimitPoint limit_point(const LimitDerivatives& d) {
  LimitPoint q;
  q.position = d.p;
  q.du = d.du, q.dv = d.dv, q.duu = d.duu, q.duv = d.duv, q.dvv = d.dvv;
  const Eigen::Vector3d cross = d.du.cross(d.dv);
  const double e = d.du.squaredNorm(), f = d.du.dot(d.dv), g = d.dv.squaredNorm();
  const double det = e * g - f * f;
  // A degenerate tangent frame (zero-area control polygon) has no normal or curvature.
  if (!(det > 1e-300) || cross.norm() == 0) {
    q.normal = Eigen::Vector3d::Zero();
    q.gaussian = q.mean = 0;
    return q;
  }
  q.normal = cross.normalized();
  const double l = d.duu.dot(q.normal), m = d.duv.dot(q.normal), n = d.dvv.dot(q.normal);
  q.gaussian = (l * n - m * m) / det;
  // Sign: a sphere with outward normals curves away from them, so H > 0 needs the minus.
  q.mean = -(e * n - 2 * f * m + g * l) / (2 * det);
  return q;
}

LimitSurface::LimitSurface(const PolygonMesh& mesh) : impl_(std::make_unique<Impl>()) {
  // Validation, manifold edges and vertices, and the winding of every component.
  const Topology topology = analyze(mesh);
  for (std::size_t c = 0; c < topology.components.size(); ++c)
    if (!topology.components[c].orientable)
      throw InputError("component " + std::to_string(c) + " (first face " +
                       std::to_string(topology.components[c].face_ids.front()) +
                       ") is not orientable; a subdivision limit surface needs an orientable mesh");

  Impl& s = *impl_;
  bool all_triangles = true;
  for (int f = 0; f < mesh.face_count(); ++f) all_triangles &= mesh.face_size(f) == 3;
  s.scheme = all_triangles ? "loop" : "catmark";
  s.scheme_type = all_triangles ? osd::Sdc::SCHEME_LOOP : osd::Sdc::SCHEME_CATMARK;

  s.control_points.resize(3 * static_cast<std::size_t>(mesh.vertex_count()));
  for (int v = 0; v < mesh.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k) s.control_points[3 * v + k] = mesh.positions[v][k];
  s.face_start = mesh.face_start;
  s.face_vertex.resize(mesh.corner_vertex.size());
  std::vector<int> sizes(mesh.face_count());
  for (int f = 0; f < mesh.face_count(); ++f) {
    const int b = mesh.face_start[f], n = mesh.face_size(f);
    sizes[f] = n;
    for (int i = 0; i < n; ++i)  // re-oriented faces keep corner 0 and run backwards
      s.face_vertex[b + i] = mesh.corner_vertex[b + (topology.flipped[f] ? (n - i) % n : i)];
  }

  osd::Far::TopologyDescriptor desc;
  desc.numVertices = mesh.vertex_count();
  desc.numFaces = mesh.face_count();
  desc.numVertsPerFace = sizes.data();
  desc.vertIndicesPerFace = s.face_vertex.data();
  osd::Sdc::Options sdc;
  // A boundary vertex of valence two stays a corner, so open grids keep their corners.
  sdc.SetVtxBoundaryInterpolation(osd::Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  // No face-varying channels are given, so the face-varying rule never applies.
  sdc.SetFVarLinearInterpolation(osd::Sdc::Options::FVAR_LINEAR_ALL);
  using Factory = osd::Far::TopologyRefinerFactory<osd::Far::TopologyDescriptor>;
  s.refiner.reset(Factory::Create(desc, Factory::Options(s.scheme_type, sdc)));
  // analyze() has accepted the mesh, so OpenSubdiv refusing it is a broken invariant.
  if (!s.refiner) throw std::logic_error("OpenSubdiv rejected a validated manifold mesh");

  // Irregular faces are refined to depth 6 (Bfr's default is 2) because the Gregory patches
  // left around extraordinary vertices carry OpenSubdiv's approximate derivatives (the
  // rational terms are dropped): at depth 2 they are off by up to 20% over a quarter of the
  // face, at depth 6 only within 1/64 of the corner. Bfr's cache shares the patch trees of
  // faces with the same neighbourhood topology (7x faster to build on a scanned mesh); it is
  // keyed by topology alone, so results stay deterministic.
  osd::Bfr::SurfaceFactory::Options options;
  options.EnableCaching(true);
  options.SetApproxLevelSmooth(kIrregularDepth);
  s.factory = std::make_unique<osd::Bfr::RefinerSurfaceFactory<>>(*s.refiner, options);
  s.patches.resize(mesh.face_count());
}

LimitSurface::~LimitSurface() = default;
LimitSurface::LimitSurface(LimitSurface&&) noexcept = default;
LimitSurface& LimitSurface::operator=(LimitSurface&&) noexcept = default;

const std::string& LimitSurface::scheme() const { return impl_->scheme; }
int LimitSurface::face_count() const { return impl_->face_count(); }

bool LimitSurface::in_domain(int face, double u, double v, double tolerance) const {
  if (face < 0 || face >= face_count() || !std::isfinite(u) || !std::isfinite(v)) return false;
  const osd::Bfr::Parameterization param = impl_->parameterization(face);
  switch (param.GetType()) {
    case osd::Bfr::Parameterization::QUAD:
      return u >= -tolerance && v >= -tolerance && u <= 1 + tolerance && v <= 1 + tolerance;
    case osd::Bfr::Parameterization::TRI:
      return u >= -tolerance && v >= -tolerance && u + v <= 1 + tolerance;
    case osd::Bfr::Parameterization::QUAD_SUBFACES: {
      // Sub-face i is the tile [x, x + 1/2] x [y, y + 1/2] of a grid ceil(sqrt(N)) wide.
      const int n = param.GetFaceSize();
      const int width = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
      const double x = std::floor(u + tolerance), y = std::floor(v + tolerance);
      const int sub = static_cast<int>(y) * width + static_cast<int>(x);
      if (x < 0 || y < 0 || x >= width || sub >= n) return false;
      return u - x >= -tolerance && v - y >= -tolerance && u - x <= 0.5 + tolerance &&
             v - y <= 0.5 + tolerance;
    }
  }
  return false;
}

LimitPoint LimitSurface::evaluate(int face, double u, double v) const {
  if (face < 0 || face >= face_count())
    throw InputError("face " + std::to_string(face) + " is out of range: the limit surface has " +
                     std::to_string(face_count()) + " base faces");
  if (!in_domain(face, u, v, 1e-9))
    throw InputError("(u, v) = (" + std::to_string(u) + ", " + std::to_string(v) +
                     ") lies outside the parameter domain of face " + std::to_string(face) + " (" +
                     std::to_string(impl_->face_size(face)) + " corners, scheme " + scheme() + ")");
  return limit_point(impl_->derivatives(face, u, v));
}

double LimitSurface::mesh_distance(const std::vector<int>& faces, int steps) const {
  if (steps < 1)
    throw InputError("mesh_distance needs at least 1 step per side, got " + std::to_string(steps));
  const Impl& s = *impl_;
  double distance = 0;
  for (const int f : faces) {
    if (f < 0 || f >= face_count())
      throw InputError("face " + std::to_string(f) + " is out of range: the limit surface has " +
                       std::to_string(face_count()) + " base faces");
    const osd::Bfr::Parameterization param = s.parameterization(f);
    const int n = s.face_size(f);
    // face_vertex is in Bfr's corner order (re-oriented faces reversed).
    std::vector<Eigen::Vector3d> corner(n);
    for (int i = 0; i < n; ++i) {
      const int v = s.face_vertex[s.face_start[f] + i];
      corner[i] = Eigen::Vector3d(s.control_points[3 * v], s.control_points[3 * v + 1],
                                  s.control_points[3 * v + 2]);
    }
    const auto gap = [&](double u, double v, const Eigen::Vector3d& flat) {
      distance = std::max(distance, (s.derivatives(f, u, v).p - flat).norm());
    };
    const double h = 1.0 / steps;
    if (param.GetType() == osd::Bfr::Parameterization::TRI) {
      for (int j = 0; j <= steps; ++j)
        for (int i = 0; i + j <= steps; ++i)
          gap(i * h, j * h, (1 - (i + j) * h) * corner[0] + i * h * corner[1] + j * h * corner[2]);
      gap(1.0 / 3, 1.0 / 3, (corner[0] + corner[1] + corner[2]) / 3);
    } else if (param.GetType() == osd::Bfr::Parameterization::QUAD) {
      for (int j = 0; j <= steps; ++j)
        for (int i = 0; i <= steps; ++i) {
          const double u = i * h, v = j * h;
          gap(u, v,
              (1 - u) * (1 - v) * corner[0] + u * (1 - v) * corner[1] + u * v * corner[2] +
                  (1 - u) * v * corner[3]);
        }
    } else {
      double uv[2];
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (int i = 0; i < n; ++i) {
        param.GetVertexCoord(i, uv);
        gap(uv[0], uv[1], corner[i]);
        centre += corner[i] / n;
      }
      param.GetCenterCoord(uv);
      gap(uv[0], uv[1], centre);
    }
  }
  return distance;
}

std::vector<ClosestPoint> LimitSurface::closest_points(
    const std::vector<Eigen::Vector3d>& points) const {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      throw InputError("closest-point query " + std::to_string(i) + " has a non-finite coordinate");
  if (!impl_->closest) impl_->closest = std::make_unique<ClosestPointIndex>(*impl_);
  std::vector<ClosestPoint> result(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) result[i] = impl_->closest->query(points[i]);
  return result;
}

}  // namespace manifold_uv

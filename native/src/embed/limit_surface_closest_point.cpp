#include "limit_surface_closest_point.h"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <nanoflann.hpp>

namespace manifold_uv {

namespace osd = OpenSubdiv;

namespace {

// Samples per piece: a 4 x 4 grid of cell centres on quads, 16 cell centroids on triangles,
// 3 x 3 on the (smaller) sub-faces of n-gons. They only seed the descent; 9 per face halve the
// index time, give the same answers on smooth meshes, but on a scanned mesh (bunny00, queries
// 0.5% of the diagonal off) a few queries then settle in a farther local minimum.
constexpr int kQuadSamples = 4, kSubfaceSamples = 3, kTriangleSamples = 4;
constexpr int kNewtonIterations = 30;
constexpr int kSeeds = 4;            // nearest samples whose pieces are all descended
constexpr int kNeighbourRounds = 4;  // how far the search may walk across piece edges
constexpr double kEdgeTolerance = 1e-9;

struct SampleCloud {
  const std::vector<Eigen::Vector3d>& points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][dim]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

// The piece's domain as half-planes a . st <= b.
struct HalfPlane {
  Eigen::Vector2d a;
  double b;
};
const std::array<HalfPlane, 4> kSquare = {{{{-1, 0}, 0}, {{0, -1}, 0}, {{1, 0}, 1}, {{0, 1}, 1}}};
const std::array<HalfPlane, 3> kTriangle = {{{{-1, 0}, 0}, {{0, -1}, 0}, {{1, 1}, 1}}};

template <class Planes>
Eigen::Vector2d clip_step(const Planes& planes, const Eigen::Vector2d& x, Eigen::Vector2d dx) {
  double alpha = 1;
  for (const HalfPlane& h : planes) {
    const double rate = h.a.dot(dx);
    if (rate > 0) alpha = std::min(alpha, std::max(0.0, (h.b - h.a.dot(x)) / rate));
  }
  return alpha * dx;
}

}  // namespace

struct ClosestPointIndex::Tree {
  using Index =
      nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, SampleCloud>,
                                          SampleCloud, 3, std::size_t>;
  SampleCloud cloud;
  Index index;
  explicit Tree(const std::vector<Eigen::Vector3d>& points)
      : cloud{points}, index(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}
};

ClosestPointIndex::ClosestPointIndex(const LimitSurface::Impl& surface) : surface_(surface) {
  const int nf = surface.face_count();
  face_pieces_.assign(1, 0);
  for (int f = 0; f < nf; ++f) {
    const osd::Bfr::Parameterization param = surface.parameterization(f);
    if (param.GetType() == osd::Bfr::Parameterization::QUAD_SUBFACES) {
      for (int i = 0; i < param.GetFaceSize(); ++i) {
        const double zero[2] = {0, 0}, one[2] = {1, 0};
        double origin[2], corner[2];
        param.ConvertNormalizedSubFaceToCoord(i, zero, origin);
        param.ConvertNormalizedSubFaceToCoord(i, one, corner);
        pieces_.push_back({f, i, false, {origin[0], origin[1]}, corner[0] - origin[0]});
      }
    } else {
      pieces_.push_back({f, -1, param.GetType() == osd::Bfr::Parameterization::TRI, {0, 0}, 1.0});
    }
    face_pieces_.push_back(static_cast<int>(pieces_.size()));
  }

  // Faces around each vertex, then around each face; sorted so the walk is deterministic.
  int nv = 0;
  for (int v : surface.face_vertex) nv = std::max(nv, v + 1);
  std::vector<int> vertex_start(nv + 1, 0), vertex_faces(surface.face_vertex.size());
  for (int v : surface.face_vertex) ++vertex_start[v + 1];
  for (int v = 0; v < nv; ++v) vertex_start[v + 1] += vertex_start[v];
  std::vector<int> fill(vertex_start.begin(), vertex_start.end() - 1);
  for (int f = 0; f < nf; ++f)
    for (int k = surface.face_start[f]; k < surface.face_start[f + 1]; ++k)
      vertex_faces[fill[surface.face_vertex[k]]++] = f;
  neighbour_start_.assign(1, 0);
  std::vector<int> around;
  for (int f = 0; f < nf; ++f) {
    around.clear();
    for (int k = surface.face_start[f]; k < surface.face_start[f + 1]; ++k) {
      const int v = surface.face_vertex[k];
      around.insert(around.end(), vertex_faces.begin() + vertex_start[v],
                    vertex_faces.begin() + vertex_start[v + 1]);
    }
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    neighbours_.insert(neighbours_.end(), around.begin(), around.end());
    neighbour_start_.push_back(static_cast<int>(neighbours_.size()));
  }

  piece_samples_.assign(1, 0);
  for (int p = 0; p < static_cast<int>(pieces_.size()); ++p) {
    const Piece& piece = pieces_[p];
    std::vector<Eigen::Vector2d> st;
    if (piece.triangle) {
      const int n = kTriangleSamples;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i + j < n; ++i) {
          st.push_back(Eigen::Vector2d(i + 1.0 / 3, j + 1.0 / 3) / n);
          if (i + j + 1 < n) st.push_back(Eigen::Vector2d(i + 2.0 / 3, j + 2.0 / 3) / n);
        }
    } else {
      const int n = piece.sub < 0 ? kQuadSamples : kSubfaceSamples;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) st.push_back(Eigen::Vector2d(i + 0.5, j + 0.5) / n);
    }
    for (const Eigen::Vector2d& x : st) {
      const Eigen::Vector2d uv = piece.origin + piece.scale * x;
      sample_position_.push_back(surface.derivatives(piece.face, uv[0], uv[1]).p);
      sample_st_.push_back(x);
      sample_piece_.push_back(p);
    }
    piece_samples_.push_back(static_cast<int>(sample_position_.size()));
  }
  tree_ = std::make_unique<Tree>(sample_position_);
}

ClosestPointIndex::~ClosestPointIndex() = default;

int ClosestPointIndex::nearest_sample_of_piece(int piece, const Eigen::Vector3d& point) const {
  int best = piece_samples_[piece];
  for (int s = piece_samples_[piece] + 1; s < piece_samples_[piece + 1]; ++s)
    if ((sample_position_[s] - point).squaredNorm() <
        (sample_position_[best] - point).squaredNorm())
      best = s;
  return best;
}

// Minimises |S(s, t) - point|^2 / 2 over the piece: Newton steps (Gauss-Newton where the
// Hessian is not positive definite), reduced to the edge direction on an active edge, clipped
// to the domain and halved until the distance decreases.
ClosestPointIndex::Descent ClosestPointIndex::descend(int piece_id, Eigen::Vector2d st,
                                                      const Eigen::Vector3d& point) const {
  const Piece& piece = pieces_[piece_id];
  const double c = piece.scale;
  auto eval = [&](const Eigen::Vector2d& x) {
    const Eigen::Vector2d uv = piece.origin + c * x;
    LimitDerivatives d = surface_.derivatives(piece.face, uv[0], uv[1]);
    d.du *= c, d.dv *= c, d.duu *= c * c, d.duv *= c * c, d.dvv *= c * c;
    return d;
  };
  auto planes_at = [&](auto&& body) {
    if (piece.triangle)
      return body(kTriangle);
    else
      return body(kSquare);
  };

  LimitDerivatives d = eval(st);
  double f = 0.5 * (d.p - point).squaredNorm();
  for (int it = 0; it < kNewtonIterations; ++it) {
    const Eigen::Vector3d r = d.p - point;
    const Eigen::Vector2d g(d.du.dot(r), d.dv.dot(r));
    Eigen::Matrix2d h;
    h << d.du.dot(d.du) + d.duu.dot(r), d.du.dot(d.dv) + d.duv.dot(r),
        d.du.dot(d.dv) + d.duv.dot(r), d.dv.dot(d.dv) + d.dvv.dot(r);
    if (!(h.determinant() > 0 && h(0, 0) > 0)) {
      h << d.du.dot(d.du), d.du.dot(d.dv), d.du.dot(d.dv), d.dv.dot(d.dv);
      h += 1e-12 * h.trace() * Eigen::Matrix2d::Identity();
    }
    // Edges the descent presses against: the minimiser lies along them.
    const Eigen::Vector2d dx = planes_at([&](const auto& planes) -> Eigen::Vector2d {
      std::vector<Eigen::Vector2d> active;
      for (const HalfPlane& p : planes)
        if (p.a.dot(st) >= p.b - kEdgeTolerance && p.a.dot(g) < 0) active.push_back(p.a);
      if (active.empty()) return clip_step(planes, st, Eigen::Vector2d(-h.inverse() * g));
      // At a corner both edges may be active: keep the edge step the quadratic model prefers.
      Eigen::Vector2d chosen = Eigen::Vector2d::Zero();
      double model = 0;
      for (const Eigen::Vector2d& a : active) {
        const Eigen::Vector2d e(-a[1], a[0]);
        const double curvature = e.dot(h * e);
        const Eigen::Vector2d step =
            clip_step(planes, st, Eigen::Vector2d(-(e.dot(g) / std::max(curvature, 1e-300)) * e));
        const double m = g.dot(step) + 0.5 * step.dot(h * step);
        if (m < model) chosen = step, model = m;
      }
      return chosen;
    });
    // A collapsed patch (zero derivatives) has no descent direction.
    if (!dx.allFinite() || dx.norm() < 1e-14) break;
    double alpha = 1;
    bool improved = false;
    for (int halving = 0; halving < 30; ++halving, alpha *= 0.5) {
      const Eigen::Vector2d trial = st + alpha * dx;
      const LimitDerivatives dt = eval(trial);
      const double ft = 0.5 * (dt.p - point).squaredNorm();
      if (ft <= f) {
        improved = ft < f;
        st = trial, d = dt, f = ft;
        break;
      }
    }
    if (!improved || alpha * dx.norm() < 1e-13) break;
  }
  const bool on_edge = planes_at([&](const auto& planes) {
    for (const HalfPlane& p : planes)
      if (p.a.dot(st) >= p.b - 1e-7) return true;
    return false;
  });
  return {piece_id, st, std::sqrt(2 * f), on_edge};
}

ClosestPoint ClosestPointIndex::query(const Eigen::Vector3d& point) const {
  std::array<std::size_t, kSeeds> ids;
  std::array<double, kSeeds> dist;
  const std::size_t found = tree_->index.knnSearch(point.data(), kSeeds, ids.data(), dist.data());

  std::vector<int> visited;
  Descent best{-1, {0, 0}, std::numeric_limits<double>::infinity(), false};
  auto consider = [&](int piece, const Eigen::Vector2d& st) {
    visited.push_back(piece);
    const Descent d = descend(piece, st, point);
    if (d.distance < best.distance) best = d;
  };
  for (std::size_t k = 0; k < found; ++k) {
    const int piece = sample_piece_[ids[k]];
    if (std::find(visited.begin(), visited.end(), piece) == visited.end())
      consider(piece, sample_st_[ids[k]]);
  }
  // A foot point stopped on an edge may continue across it: descend on the pieces around.
  for (int round = 0; round < kNeighbourRounds && best.on_edge; ++round) {
    const int from = best.piece;
    const int face = pieces_[from].face;
    for (int n = neighbour_start_[face]; n < neighbour_start_[face + 1]; ++n)
      for (int p = face_pieces_[neighbours_[n]]; p < face_pieces_[neighbours_[n] + 1]; ++p)
        if (std::find(visited.begin(), visited.end(), p) == visited.end())
          consider(p, sample_st_[nearest_sample_of_piece(p, point)]);
    if (best.piece == from) break;
  }
  const Piece& piece = pieces_[best.piece];
  const Eigen::Vector2d uv = piece.origin + piece.scale * best.st;
  return {best.distance, piece.face, uv[0], uv[1]};
}

}  // namespace manifold_uv

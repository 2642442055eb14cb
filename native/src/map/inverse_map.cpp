#include "manifold_uv/map/inverse_map.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>

#include "manifold_uv/atlas/fundamental_polygon.h"
#include "manifold_uv/error.h"
#include "manifold_uv/map/hyperbolic_harmonic_map.h"

namespace manifold_uv {
namespace {

// Triangles binned by their bounding boxes in a plane.
class TriangleGrid {
 public:
  // By value: the callers' temporaries are moved in, not copied.
  void build(std::vector<std::array<Eigen::Vector2d, 3>> tris, std::vector<int> ids) {
    ids_ = std::move(ids);
    tris_ = std::move(tris);
    box_ = Eigen::AlignedBox2d();
    for (const auto& t : tris_)
      for (const auto& p : t) box_.extend(p);
    n_ = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(tris_.size()))));
    // Cells as one array (counting sort, triangles in order within a cell): a vector per
    // cell was a small allocation per triangle.
    const std::size_t cell_count = static_cast<std::size_t>(n_) * n_;
    cell_start_.assign(cell_count + 1, 0);
    auto for_cells = [&](std::size_t i, auto visit) {
      Eigen::AlignedBox2d b;
      for (const auto& p : tris_[i]) b.extend(p);
      const auto lo = cell(b.min()), hi = cell(b.max());
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int x = lo.x(); x <= hi.x(); ++x) visit(static_cast<std::size_t>(y) * n_ + x);
    };
    for (std::size_t i = 0; i < tris_.size(); ++i)
      for_cells(i, [&](std::size_t c) { ++cell_start_[c + 1]; });
    for (std::size_t c = 0; c < cell_count; ++c) cell_start_[c + 1] += cell_start_[c];
    cell_items_.resize(cell_start_[cell_count]);
    std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < tris_.size(); ++i)
      for_cells(i, [&](std::size_t c) { cell_items_[fill[c]++] = static_cast<int>(i); });
  }
  // Best (largest smallest coordinate) triangle holding p, to a tolerance.
  std::pair<int, Eigen::Vector3d> find(const Eigen::Vector2d& p) const {
    std::pair<int, Eigen::Vector3d> best{-1, Eigen::Vector3d::Constant(std::nan(""))};
    double best_min = -1e-9;
    visit(p, 1e-9, [&](int id, const Eigen::Vector3d& bary) {
      if (bary.minCoeff() > best_min) best_min = bary.minCoeff(), best = {id, bary};
    });
    return best;
  }
  // Calls visit(id, barycentric coordinates) for every triangle of p's cell whose smallest
  // coordinate is above -tolerance, in the order they were given.
  template <class Visit>
  void visit(const Eigen::Vector2d& p, double tolerance, Visit f) const {
    if (box_.isEmpty() || box_.exteriorDistance(p) > 1e-12) return;
    const std::size_t c = static_cast<std::size_t>(cell(p).y()) * n_ + cell(p).x();
    for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
      const int i = cell_items_[k];
      const auto& t = tris_[i];
      const Eigen::Vector2d a = t[1] - t[0], b = t[2] - t[0], q = p - t[0];
      const double d = a.x() * b.y() - a.y() * b.x();
      if (d == 0) continue;
      const double l1 = (q.x() * b.y() - q.y() * b.x()) / d, l2 = (a.x() * q.y() - a.y() * q.x()) / d;
      const Eigen::Vector3d bary(1 - l1 - l2, l1, l2);
      if (bary.minCoeff() > -tolerance) f(ids_[i], bary);
    }
  }

 private:
  Eigen::Vector2i cell(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d r = ((p - box_.min()).array() / box_.sizes().array().max(1e-300)).matrix() * n_;
    return {std::clamp(static_cast<int>(r.x()), 0, n_ - 1), std::clamp(static_cast<int>(r.y()), 0, n_ - 1)};
  }
  std::vector<std::array<Eigen::Vector2d, 3>> tris_;
  std::vector<int> ids_;
  std::vector<int> cell_start_, cell_items_;  // triangles of cell c: items [start[c], start[c + 1])
  Eigen::AlignedBox2d box_;
  int n_ = 1;
};

class PlanarInverse : public InverseMap {
 public:
  PlanarInverse(const std::vector<std::array<Eigen::Vector3d, 3>>& corners, ManifoldKind kind) : kind_(kind) {
    std::vector<std::array<Eigen::Vector2d, 3>> tris;
    std::vector<int> ids;
    tris.reserve(corners.size()), ids.reserve(corners.size());
    for (std::size_t t = 0; t < corners.size(); ++t) {
      tris.push_back({corners[t][0].head<2>(), corners[t][1].head<2>(), corners[t][2].head<2>()});
      ids.push_back(static_cast<int>(t));
    }
    grid_.build(std::move(tris), std::move(ids));
  }
  std::pair<int, Eigen::Vector3d> locate(const Eigen::Vector3d& P) const override {
    if (kind_ == ManifoldKind::plane) return grid_.find(P.head<2>());
    // The point's (u, v) in the cover, tried at its translates: the torus from its tube
    // angle and its angle round the axis, the cylinder from its angle and height.
    double u, v;
    if (kind_ == ManifoldKind::torus) {
      u = std::atan2(P.z(), std::hypot(P.x(), P.y()) - 1.5) / (2 * M_PI);
      v = std::atan2(P.y(), P.x()) / (2 * M_PI);
      v -= std::floor(v);
    } else {
      u = std::atan2(P.z(), P.x()) / (2 * M_PI);
      v = P.y() + 0.5;
    }
    u -= std::floor(u);
    const int reach = kind_ == ManifoldKind::torus ? 2 : 0;
    std::pair<int, Eigen::Vector3d> best{-1, Eigen::Vector3d::Constant(std::nan(""))};
    for (int i = -2; i <= 2; ++i)
      for (int j = -reach; j <= reach; ++j) {
        const auto hit = grid_.find({u + i, v + j});
        if (hit.first >= 0 && (best.first < 0 || hit.second.minCoeff() > best.second.minCoeff())) best = hit;
      }
    return best;
  }

 private:
  TriangleGrid grid_;
  ManifoldKind kind_;
};

// The six cube faces' Gnomonic planes: a triangle is binned on every face whose open
// hemisphere holds its three corners, where its Gnomonic image is a straight triangle.
class SphereInverse : public InverseMap {
 public:
  explicit SphereInverse(std::vector<std::array<Eigen::Vector3d, 3>> corners) : corners_(std::move(corners)) {
    for (int face = 0; face < 6; ++face) {
      std::vector<std::array<Eigen::Vector2d, 3>> tris;
      std::vector<int> ids;
      for (std::size_t t = 0; t < corners_.size(); ++t) {
        std::array<Eigen::Vector2d, 3> g;
        bool held = true;
        for (int k = 0; k < 3 && held; ++k) held = gnomonic(face, corners_[t][k], g[k]);
        if (held) tris.push_back(g), ids.push_back(static_cast<int>(t));
      }
      grids_[face].build(std::move(tris), std::move(ids));
    }
  }
  std::pair<int, Eigen::Vector3d> locate(const Eigen::Vector3d& P) const override {
    int face = 0;
    for (int a = 0; a < 3; ++a)
      if (std::abs(P[a]) > std::abs(P[face / 2])) face = 2 * a;
    if (P[face / 2] < 0) face += 1;
    Eigen::Vector2d g;
    if (gnomonic(face, P, g)) {
      const auto hit = grids_[face].find(g);
      if (hit.first >= 0) return {hit.first, sphere_bary(hit.first, P)};
    }
    // Large triangles reach past the face's hemisphere: look at them all.
    std::pair<int, Eigen::Vector3d> best{-1, Eigen::Vector3d::Constant(std::nan(""))};
    for (std::size_t t = 0; t < corners_.size(); ++t) {
      const Eigen::Vector3d b = sphere_bary(static_cast<int>(t), P);
      if (b.allFinite() && b.minCoeff() > -1e-9 && (best.first < 0 || b.minCoeff() > best.second.minCoeff()))
        best = {static_cast<int>(t), b};
    }
    return best;
  }

 private:
  static bool gnomonic(int face, const Eigen::Vector3d& p, Eigen::Vector2d& g) {
    const int a = face / 2;
    const double major = face % 2 ? -p[a] : p[a];
    if (major <= 1e-12) return false;
    g = {p[(a + 1) % 3] / major, p[(a + 2) % 3] / major};
    return true;
  }
  // β with P on the ray through Σ β_i p_i: β_i ∝ det(P, p_i+1, p_i+2); NaN facing away.
  Eigen::Vector3d sphere_bary(int t, const Eigen::Vector3d& P) const {
    const auto& p = corners_[t];
    Eigen::Vector3d b(P.dot(p[1].cross(p[2])), P.dot(p[2].cross(p[0])), P.dot(p[0].cross(p[1])));
    const double sum = b.sum();
    if (!(sum > 0)) return Eigen::Vector3d::Constant(std::nan(""));
    return b / sum;
  }
  std::vector<std::array<Eigen::Vector3d, 3>> corners_;
  TriangleGrid grids_[6];
};

// Klein barycentric coordinates of q in the geodesic triangle w (Poincaré points), evaluated
// in the frame that moves the corner nearest q to the origin. There the Klein model is nearly
// linear and the differences are taken from an exact point: a crowded triangle (couplingdown's
// needles are 1e-14 wide) keeps its relative precision, which differences of Klein points near
// the rim (absolute round-off 1e-16 against the Klein image's width) do not. The coordinates are
// then those of the triangle's own copy (own: its corners there): the Klein model's isometries
// are projective, and λ_i ∝ λ'_i · x0_i / x0'_i with x0 = cosh of the distance from the
// origin, the hyperboloid's first coordinate.
Eigen::Vector3d frame_barycentric(const std::array<Complex, 3>& w, Complex q,
                                  const std::array<Complex, 3>& own) {
  int n = 0;
  for (int i = 1; i < 3; ++i)
    if (std::norm(w[i] - q) < std::norm(w[n] - q)) n = i;
  // z -> (z − a) / (1 − ā z) with 1 − ā z = (1 − |a|²) − ā (z − a): the first term is the same
  // for every point, so the shape of nearby points is kept to relative round-off.
  const Complex a = w[n];
  const double s = 1 - std::norm(a);
  auto centred = [&](Complex z) {
    const Complex d = z - a;
    return d / (s - std::conj(a) * d);
  };
  const int i1 = (n + 1) % 3, i2 = (n + 2) % 3;
  const Complex p1 = centred(w[i1]), p2 = centred(w[i2]), pq = centred(q);
  const Eigen::Vector2d k1 = to_vector(poincare_to_klein(p1)),
                        k2 = to_vector(poincare_to_klein(p2)),
                        kq = to_vector(poincare_to_klein(pq));
  const double det = k1.x() * k2.y() - k1.y() * k2.x();
  Eigen::Vector3d frame;
  frame[i1] = (kq.x() * k2.y() - kq.y() * k2.x()) / det;
  frame[i2] = (k1.x() * kq.y() - k1.y() * kq.x()) / det;
  frame[n] = 1 - frame[i1] - frame[i2];
  const auto x0 = [](Complex z) { return (1 + std::norm(z)) / (1 - std::norm(z)); };
  Complex framed[3];
  framed[n] = 0, framed[i1] = p1, framed[i2] = p2;
  Eigen::Vector3d b;
  for (int i = 0; i < 3; ++i) b[i] = frame[i] * x0(own[i]) / x0(framed[i]);
  return b / b.sum();
}

class HyperbolicInverse : public InverseMap {
 public:
  HyperbolicInverse(int genus, const std::vector<std::array<Eigen::Vector3d, 3>>& corners,
                    const std::vector<std::array<Eigen::Vector3d, 3>>& anchors)
      : polygon_(genus) {
    const std::function<Lft(Complex)> reduce = [this](Complex w) { return polygon_.reduction(w); };
    std::vector<std::array<Eigen::Vector2d, 3>> tris;
    std::vector<int> ids;
    own_.reserve(corners.size());
    for (std::size_t t = 0; t < corners.size(); ++t) {
      std::array<Complex, 3> z;
      Complex k[3];
      for (int i = 0; i < 3; ++i) z[i] = Complex(corners[t][i].x(), corners[t][i].y()), k[i] = poincare_to_klein(z[i]);
      own_.push_back(z);
      const Complex centre = klein_to_poincare((k[0] + k[1] + k[2]) / 3.0);
      std::vector<Complex> placed;  // moved centroids, to bin each copy once
      Lft into[3];                  // each corner's deck transformation into the polygon
      bool anchored[3] = {false, false, false};
      for (int j = 0; j < 3; ++j) {
        into[j] = polygon_.reduction(z[j]);
        anchored[j] =
            !anchors.empty() &&
            std::abs(into[j](z[j]) - Complex(anchors[t][j].x(), anchors[t][j].y())) < 1e-9;
      }
      for (int i = 0; i < 4; ++i) {
        const Lft g = i < 3 ? into[i] : polygon_.reduction(centre);
        const Complex c = g(centre);
        bool seen = false;
        // Copies under different deck transformations lie a tile apart.
        for (const Complex& q : placed) seen = seen || std::abs(q - c) < 1e-9;
        if (seen) continue;
        placed.push_back(c);
        std::array<Complex, 3> w;
        for (int j = 0; j < 3; ++j) {
          if (!anchored[j]) {
            w[j] = g(z[j]);
            continue;
          }
          // From the corner's vertex point by the short deck transformation between the two
          // copies (the identity where g is the corner's own): a vertex's canonical point,
          // queried, lies on the corner exactly, and corners far out (|z| = 1 − 4e-5 on
          // couplingdown) are not moved by long transformations, whose round-off of 1e-12
          // is 1e-5 of a crowded triangle's coordinates.
          const Lft h = snap_lift((g * into[j].inverse()).normalized(), reduce);
          w[j] = h(Complex(anchors[t][j].x(), anchors[t][j].y()));
        }
        std::array<Eigen::Vector2d, 3> tri;
        for (int j = 0; j < 3; ++j) tri[j] = to_vector(poincare_to_klein(w[j]));
        tris.push_back(tri);
        ids.push_back(static_cast<int>(copies_.size()));
        copies_.push_back({static_cast<int>(t), w});
      }
    }
    grid_.build(std::move(tris), std::move(ids));
  }
  std::pair<int, Eigen::Vector3d> locate(const Eigen::Vector3d& P) const override {
    const Complex z(P.x(), P.y());
    if (!std::isfinite(P.x()) || !std::isfinite(P.y()) || !(std::abs(z) < 1))
      return {-1, Eigen::Vector3d::Constant(std::nan(""))};
    const Complex r = polygon_.reduction(z)(z);
    // The grid's Klein coordinates only shortlist (near the rim they are off by 1e-16 over a
    // side's length); the choice is made on the coordinates in each triangle's own frame.
    std::pair<int, Eigen::Vector3d> best{-1, Eigen::Vector3d::Constant(std::nan(""))};
    double best_min = -1e-9;
    grid_.visit(to_vector(poincare_to_klein(r)), kShortlist, [&](int id, const Eigen::Vector3d&) {
      const Copy& c = copies_[id];
      const Eigen::Vector3d bary = frame_barycentric(c.corners, r, own_[c.triangle]);
      if (bary.minCoeff() > best_min) best_min = bary.minCoeff(), best = {c.triangle, bary};
    });
    return best;
  }

 private:
  // Klein coordinates down to −1 are looked at again in the triangle's frame: across a needle
  // 1e-14 wide near |z| = 0.9 the grid's coordinates are off by more than the needle's width.
  static constexpr double kShortlist = 1;
  struct Copy {
    int triangle;
    std::array<Complex, 3> corners;  // moved into (or across) the central polygon
  };
  FundamentalPolygon polygon_;
  TriangleGrid grid_;
  std::vector<Copy> copies_;
  std::vector<std::array<Complex, 3>> own_;  // each triangle's own connected copy
};

}  // namespace

std::shared_ptr<const InverseMap> make_hyperbolic_inverse_map(
    int genus, const std::vector<std::array<Eigen::Vector3d, 3>>& corners,
    const std::vector<std::array<Eigen::Vector3d, 3>>& anchors) {
  if (!anchors.empty() && anchors.size() != corners.size())
    throw InputError("hyperbolic inverse map: " + std::to_string(anchors.size()) +
                     " triangles of corner anchors for " + std::to_string(corners.size()) +
                     " triangles; expected one per triangle, or none");
  return std::make_shared<HyperbolicInverse>(genus, corners, anchors);
}

std::shared_ptr<const InverseMap> make_inverse_map(ManifoldKind kind,
                                                   std::vector<std::array<Eigen::Vector3d, 3>> corners) {
  if (kind == ManifoldKind::sphere) return std::make_shared<SphereInverse>(std::move(corners));
  return std::make_shared<PlanarInverse>(corners, kind);
}

}  // namespace manifold_uv

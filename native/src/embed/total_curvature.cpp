#include "manifold_uv/embed/total_curvature.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "manifold_uv/embed/mesh_point.h"
#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

// Dunavant's 7-point rule, exact to degree 5 (as surface_area.cpp): (a, b) along the cell's
// edges from its first corner, weights summing to 1.
struct Node {
  double a, b, w;
};
constexpr double a1 = 0.059715871789770, b1 = 0.470142064105115, w1 = 0.132394152788506;
constexpr double a2 = 0.797426985353087, b2 = 0.101286507323456, w2 = 0.125939180544827;
constexpr Node kRule[7] = {{1.0 / 3, 1.0 / 3, 0.225},
                           {b1, b1, w1},
                           {a1, b1, w1},
                           {b1, a1, w1},
                           {b2, b2, w2},
                           {a2, b2, w2},
                           {b2, a2, w2}};

struct Sample {
  double k_da;  // K · |E_s × E_t| · |det ∂(s, t)/∂(u, v)|
  double da;    // |E_s × E_t| · |det ∂(s, t)/∂(u, v)|
  Eigen::Vector3d normal, position;
};

// A cell of a triangle's barycentric (u, v) square's lower half: its three corners.
using Cell = std::array<Eigen::Vector2d, 3>;

struct Rule {
  double integral = 0, absolute = 0, least_da = 0;
};

class Quadrature {
 public:
  Quadrature(const Embedding& surface, const ComponentMap& map, const TotalCurvatureOptions& o,
             double cell_tolerance)
      : surface_(surface), map_(map), options_(o), tolerance_(cell_tolerance) {}

  Sample sample(int t, const Eigen::Vector2d& uv) const {
    const MeshPointChart p =
        mesh_point_chart(surface_.atlas(), map_, t, {1 - uv.x() - uv.y(), uv.x(), uv.y()});
    // The Jacobian of triangle_point by central differences, as surface_area does.
    constexpr double h = 1e-6;
    const auto at = [&](double u, double v) {
      return surface_.atlas().triangle_point(p.chart, p.corners, {1 - u - v, u, v});
    };
    const Eigen::Vector2d du = (at(uv.x() + h, uv.y()) - at(uv.x() - h, uv.y())) / (2 * h);
    const Eigen::Vector2d dv = (at(uv.x(), uv.y() + h) - at(uv.x(), uv.y() - h)) / (2 * h);
    const double jacobian = std::abs(du.x() * dv.y() - du.y() * dv.x());
    const SurfacePoint q = surface_.point(p.chart, p.st);
    const double da = q.area_element * jacobian;
    // Where the area element vanishes K is NaN or huge; K dA is then taken as 0 here and the
    // cell is split until the fold is located.
    const double k_da = std::isfinite(q.gaussian) ? q.gaussian * da : 0.0;
    return {k_da, da, q.normal, q.position};
  }

  Rule rule(int t, const Cell& c) const {
    const double area = 0.5 * std::abs((c[1] - c[0]).x() * (c[2] - c[0]).y() -
                                       (c[1] - c[0]).y() * (c[2] - c[0]).x());
    Rule r;
    r.least_da = INFINITY;
    for (const Node& n : kRule) {
      const Sample s = sample(t, c[0] + n.a * (c[1] - c[0]) + n.b * (c[2] - c[0]));
      r.integral += n.w * area * s.k_da;
      r.absolute += n.w * area * std::abs(s.k_da);
      r.least_da = std::min(r.least_da, s.da);
    }
    return r;
  }

  // A finest cell whose corner normals still turn by more than π/2: along its edge that turns
  // most, the normal either turns gradually (a tight but immersed wrinkle) or flips between two
  // of kFoldSteps samples (a fold or cusp, where E_s × E_t passes through 0).
  void confirm_fold(int t, const Cell& c, const std::array<Eigen::Vector3d, 3>& normals,
                    TotalCurvature& out) const {
    constexpr int kFoldSteps = 64;
    int edge = 0;
    double widest = -2;
    for (int k = 0; k < 3; ++k) {
      const double angle = std::acos(std::clamp(normals[k].dot(normals[(k + 1) % 3]), -1.0, 1.0));
      if (angle > widest) widest = angle, edge = k;
    }
    const Eigen::Vector2d a = c[edge], b = c[(edge + 1) % 3];
    Sample previous = sample(t, a);
    for (int i = 1; i <= kFoldSteps; ++i) {
      const Eigen::Vector2d x = a + (b - a) * (double(i) / kFoldSteps);
      const Sample next = sample(t, x);
      const double jump = std::acos(std::clamp(previous.normal.dot(next.normal), -1.0, 1.0));
      if (jump > M_PI / 2 && (!out.fold || jump > out.fold->turn)) {
        const Eigen::Vector2d mid = a + (b - a) * ((i - 0.5) / kFoldSteps);
        Fold f;
        f.triangle = t;
        f.bary = {1 - mid.x() - mid.y(), mid.x(), mid.y()};
        f.position = sample(t, mid).position;
        f.turn = jump;
        f.area_ratio = std::min(previous.da, next.da);
        out.fold = f;
      }
      previous = next;
    }
  }

  // The cell's integral, splitting it while its rule and its children's disagree or its
  // corner normals turn too far.
  void integrate(int t, const Cell& c, const std::array<Eigen::Vector3d, 3>& normals,
                 const Rule& whole, int depth, TotalCurvature& out) const {
    const Eigen::Vector2d m01 = (c[0] + c[1]) / 2, m12 = (c[1] + c[2]) / 2, m20 = (c[2] + c[0]) / 2;
    const std::array<Cell, 4> children = {Cell{c[0], m01, m20}, Cell{m01, c[1], m12},
                                          Cell{m20, m12, c[2]}, Cell{m12, m20, m01}};
    std::array<Rule, 4> parts;
    double split = 0, absolute = 0;
    for (int k = 0; k < 4; ++k) {
      parts[k] = rule(t, children[k]);
      split += parts[k].integral;
      absolute += parts[k].absolute;
    }
    double turn = 0;
    for (int k = 0; k < 3; ++k)
      turn = std::max(turn, std::acos(std::clamp(normals[k].dot(normals[(k + 1) % 3]), -1.0, 1.0)));
    const double share =
        std::abs((c[1] - c[0]).x() * (c[2] - c[0]).y() - (c[1] - c[0]).y() * (c[2] - c[0]).x());
    const bool resolved =
        std::abs(split - whole.integral) <= tolerance_ * share && !(turn > options_.max_turn);
    if (resolved || depth >= options_.max_depth) {
      out.integral += split;
      out.absolute += absolute;
      out.error += std::abs(split - whole.integral);
      ++out.cells;
      if (!resolved) ++out.unresolved;
      if (!resolved && turn > M_PI / 2) confirm_fold(t, c, normals, out);
      return;
    }
    const Eigen::Vector3d n01 = sample(t, m01).normal, n12 = sample(t, m12).normal,
                          n20 = sample(t, m20).normal;
    const std::array<std::array<Eigen::Vector3d, 3>, 4> corner_normals = {
        std::array<Eigen::Vector3d, 3>{normals[0], n01, n20},
        std::array<Eigen::Vector3d, 3>{n01, normals[1], n12},
        std::array<Eigen::Vector3d, 3>{n20, n12, normals[2]},
        std::array<Eigen::Vector3d, 3>{n12, n20, n01}};
    for (int k = 0; k < 4; ++k)
      integrate(t, children[k], corner_normals[k], parts[k], depth + 1, out);
  }

 private:
  const Embedding& surface_;
  const ComponentMap& map_;
  const TotalCurvatureOptions& options_;
  double tolerance_;  // per unit of barycentric area (2 × the reference triangle's)
};

}  // namespace

TotalCurvature total_curvature(const Embedding& surface, const ComponentMap& map,
                               const TotalCurvatureOptions& options) {
  if (!(options.tolerance > 0) || !(options.max_turn > 0))
    throw InputError("the total curvature's tolerance and max_turn must be positive, got " +
                     std::to_string(options.tolerance) + " and " +
                     std::to_string(options.max_turn));
  if (options.max_depth < 0 || options.max_depth > 12)
    throw InputError("the total curvature's max_depth must lie in 0..12, got " +
                     std::to_string(options.max_depth));
  std::vector<int> held;
  for (std::size_t t = 0; t < map.triangles.size(); ++t)
    if (map.triangle_chart[t] >= 0) held.push_back(static_cast<int>(t));
  TotalCurvature out;
  if (held.empty()) return out;
  // An absolute tolerance of tolerance · 4π over the whole surface, shared by barycentric area.
  const Quadrature q(surface, map, options, options.tolerance * 4 * M_PI / held.size());
  const Cell whole = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)};
  std::vector<Rule> first(held.size());
  std::vector<double> da;
  for (std::size_t i = 0; i < held.size(); ++i) {
    first[i] = q.rule(held[i], whole);
    da.push_back(first[i].least_da);
  }
  // Fold area ratios are against the median of the triangles' smallest area elements.
  std::nth_element(da.begin(), da.begin() + da.size() / 2, da.end());
  const double median = da[da.size() / 2];
  for (std::size_t i = 0; i < held.size(); ++i) {
    const int t = held[i];
    const std::array<Eigen::Vector3d, 3> normals = {
        q.sample(t, whole[0]).normal, q.sample(t, whole[1]).normal, q.sample(t, whole[2]).normal};
    q.integrate(t, whole, normals, first[i], 0, out);
  }
  if (out.fold) out.fold->area_ratio /= median;
  return out;
}

std::optional<int> closed_euler_characteristic(const ComponentMap& map) {
  if (map.holes_capped > 0) return std::nullopt;
  switch (map.manifold) {
    case ManifoldKind::sphere:
      return 2;
    case ManifoldKind::torus:
      return 0;
    case ManifoldKind::n_torus:
      return 2 - 2 * map.genus;
    default:
      return std::nullopt;
  }
}

}  // namespace manifold_uv

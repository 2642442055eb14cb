#include "manifold_uv/embed/total_curvature.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "manifold_uv/embed/mesh_point.h"
#include "manifold_uv/error.h"
#include "triangle_rule.h"

namespace manifold_uv {
namespace {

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
      return mesh_point_st(surface_.atlas(), p, {1 - u - v, u, v});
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
    for (const TriangleRuleNode& n : kTriangleRule7) {  // (u, v) from the cell's first corner
      const Sample s = sample(t, c[0] + n.u * (c[1] - c[0]) + n.v * (c[2] - c[0]));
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
      // The flip kept is the one with the smallest area element: the likeliest fold.
      const double da = std::min(previous.da, next.da);
      if (jump > M_PI / 2 && (!out.fold || da < out.fold->area_ratio)) {
        const Eigen::Vector2d mid = a + (b - a) * ((i - 0.5) / kFoldSteps);
        Fold f;
        f.triangle = t;
        f.bary = {1 - mid.x() - mid.y(), mid.x(), mid.y()};
        f.position = sample(t, mid).position;
        f.turn = jump;
        f.area_ratio = da;
        f.gap = (next.position - previous.position).norm();
        f.step = (x - (a + (b - a) * (double(i - 1) / kFoldSteps))).norm() *
                 std::sqrt(0.5 * (previous.da + next.da));
        out.fold = f;
      }
      previous = next;
    }
  }

  // A cell with its own rule, its four children's, and how far the two disagree.
  struct Candidate {
    int t, depth;
    Cell cell;
    std::array<Eigen::Vector3d, 3> normals;
    Rule whole;
    std::array<Rule, 4> parts;
    double split = 0, absolute = 0, error = 0, turn = 0;
    // > 1: to be split (its error over its share of the tolerance, or its normals' turn).
    double priority = 0;
  };

  static std::array<Cell, 4> children(const Cell& c) {
    const Eigen::Vector2d m01 = (c[0] + c[1]) / 2, m12 = (c[1] + c[2]) / 2, m20 = (c[2] + c[0]) / 2;
    return {Cell{c[0], m01, m20}, Cell{m01, c[1], m12}, Cell{m20, m12, c[2]}, Cell{m12, m20, m01}};
  }

  Candidate candidate(int t, int depth, const Cell& c,
                      const std::array<Eigen::Vector3d, 3>& normals, const Rule& whole) const {
    Candidate x{t, depth, c, normals, whole, {}};
    const std::array<Cell, 4> cells = children(c);
    for (int k = 0; k < 4; ++k) {
      x.parts[k] = rule(t, cells[k]);
      x.split += x.parts[k].integral;
      x.absolute += x.parts[k].absolute;
    }
    x.error = std::abs(x.split - whole.integral);
    for (int k = 0; k < 3; ++k)
      x.turn =
          std::max(x.turn, std::acos(std::clamp(normals[k].dot(normals[(k + 1) % 3]), -1.0, 1.0)));
    const double share =
        std::abs((c[1] - c[0]).x() * (c[2] - c[0]).y() - (c[1] - c[0]).y() * (c[2] - c[0]).x());
    x.priority = x.error / (tolerance_ * share);
    if (x.turn > options_.max_turn) x.priority = std::max(x.priority, 1 + x.turn);
    return x;
  }

  std::array<Candidate, 4> split(const Candidate& x) const {
    const std::array<Cell, 4> cells = children(x.cell);
    const Cell& c = x.cell;
    const Eigen::Vector3d n01 = sample(x.t, (c[0] + c[1]) / 2).normal,
                          n12 = sample(x.t, (c[1] + c[2]) / 2).normal,
                          n20 = sample(x.t, (c[2] + c[0]) / 2).normal;
    const std::array<std::array<Eigen::Vector3d, 3>, 4> normals = {
        std::array<Eigen::Vector3d, 3>{x.normals[0], n01, n20},
        std::array<Eigen::Vector3d, 3>{n01, x.normals[1], n12},
        std::array<Eigen::Vector3d, 3>{n20, n12, x.normals[2]},
        std::array<Eigen::Vector3d, 3>{n12, n20, n01}};
    std::array<Candidate, 4> out;
    for (int k = 0; k < 4; ++k)
      out[k] = candidate(x.t, x.depth + 1, cells[k], normals[k], x.parts[k]);
    return out;
  }

  // A cell kept: its children's sum, and the fold check where it is kept unresolved.
  void keep(const Candidate& x, TotalCurvature& out) const {
    out.integral += x.split;
    out.absolute += x.absolute;
    out.error += x.error;
    ++out.cells;
    if (x.priority > 1) {
      ++out.unresolved;
      if (x.turn > M_PI / 2) confirm_fold(x.t, x.cell, x.normals, out);
    }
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
  if (options.max_cells_per_triangle < 1)
    throw InputError("the total curvature's max_cells_per_triangle must be at least 1, got " +
                     std::to_string(options.max_cells_per_triangle));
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
  // Level by level, every cell still to be split is split, the worst first once the budget of
  // cells would run out (the rest are kept as they are, their error in the bound).
  std::vector<Quadrature::Candidate> level;
  for (std::size_t i = 0; i < held.size(); ++i) {
    const int t = held[i];
    level.push_back(q.candidate(
        t, 0, whole,
        {q.sample(t, whole[0]).normal, q.sample(t, whole[1]).normal, q.sample(t, whole[2]).normal},
        first[i]));
  }
  long long budget = static_cast<long long>(options.max_cells_per_triangle) * held.size();
  budget -= static_cast<long long>(level.size());
  while (!level.empty()) {
    std::vector<std::size_t> wanted;
    for (std::size_t i = 0; i < level.size(); ++i)
      if (level[i].priority > 1 && level[i].depth < options.max_depth) wanted.push_back(i);
    const long long affordable = std::max(0LL, budget / 3);
    if (static_cast<long long>(wanted.size()) > affordable) {
      std::stable_sort(wanted.begin(), wanted.end(), [&](std::size_t a, std::size_t b) {
        return level[a].priority > level[b].priority;
      });
      wanted.resize(affordable);
      std::sort(wanted.begin(), wanted.end());
    }
    std::vector<char> splitting(level.size(), 0);
    for (std::size_t i : wanted) splitting[i] = 1;
    std::vector<Quadrature::Candidate> next;
    for (std::size_t i = 0; i < level.size(); ++i) {
      if (!splitting[i]) {
        q.keep(level[i], out);
        continue;
      }
      for (Quadrature::Candidate& child : q.split(level[i])) next.push_back(std::move(child));
    }
    budget -= 3 * static_cast<long long>(wanted.size());
    level = std::move(next);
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

bool gauss_bonnet_holds(const GaussBonnet& g) {
  const TotalCurvature& tc = g.total;
  return !tc.fold && tc.error <= kResolvedBound * 4 * M_PI &&
         std::abs(tc.integral - 2 * M_PI * g.euler_characteristic) <= tc.error + 1e-9 * 4 * M_PI;
}

}  // namespace manifold_uv

#include "manifold_uv/map/hyperbolic_harmonic_map.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

// cosh d(u, v) − 1 without cancellation.
double cosh_distance_minus_one(Complex u, Complex v) {
  return 2 * std::norm(u - v) / ((1 - std::norm(u)) * (1 - std::norm(v)));
}

// The hyperboloid point with spatial part δ, in the Poincaré disk.
Complex from_tangent(const Eigen::Vector2d& delta) {
  return Complex(delta.x(), delta.y()) / (1 + std::sqrt(1 + delta.squaredNorm()));
}

// One factorisation of the Newton system; CHOLMOD's supernodal LLᵀ, with a simplicial LDLᵀ
// for a matrix CHOLMOD refuses.
class NewtonSolver {
 public:
  bool factor(const Eigen::SparseMatrix<double>& H) {
    if (!analysed_) {
      cholmod_.cholmod().print = 0;  // its warnings would go to stdout, into --json
      cholmod_.analyzePattern(H);
      analysed_ = true;
    }
    if (!use_ldlt_) {
      cholmod_.factorize(H);
      if (cholmod_.info() == Eigen::Success) return true;
      use_ldlt_ = true;
    }
    ldlt_.compute(H);
    return ldlt_.info() == Eigen::Success;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& g) const {
    return use_ldlt_ ? Eigen::VectorXd(ldlt_.solve(g)) : Eigen::VectorXd(cholmod_.solve(g));
  }

 private:
  bool analysed_ = false, use_ldlt_ = false;
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> cholmod_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
};

bool is_identity(const Lft& g) {
  return g.a == Complex(1.0) && g.b == Complex(0.0) && g.c == Complex(0.0) && g.d == Complex(1.0);
}

bool finite(const Lft& g) {
  for (const Complex z : {g.a, g.b, g.c, g.d})
    if (!std::isfinite(z.real()) || !std::isfinite(z.imag())) return false;
  return true;
}

}  // namespace

Lft snap_lift(const Lft& g, const std::function<Lft(Complex)>& reduce) {
  const Complex w = g(Complex(0.0));
  if (!finite(g) || !(std::norm(w) < 1)) return g;
  const Lft exact = reduce(w).inverse().normalized();
  // 0.1 of hyperbolic distance: cosh 0.1 − 1 = 0.005; another tile's centre is twice the
  // inradius away.
  return cosh_distance_minus_one(exact(Complex(0.0)), w) < 0.005 ? exact : g;
}

double hyperbolic_harmonic_energy(const std::vector<LiftedEdge>& edges,
                                  const std::vector<Complex>& p) {
  double energy = 0;
  for (const LiftedEdge& e : edges)
    energy += e.weight * cosh_distance_minus_one(p[e.a], e.lift(p[e.b]));
  return energy;
}

HyperbolicHarmonicReport hyperbolic_harmonic_map(const std::vector<LiftedEdge>& edges,
                                                 std::vector<Complex>& p,
                                                 const HyperbolicHarmonicOptions& options) {
  const int P = static_cast<int>(p.size());
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const LiftedEdge& e = edges[k];
    if (e.a < 0 || e.a >= P || e.b < 0 || e.b >= P || e.a == e.b || !(e.weight > 0))
      throw InputError("hyperbolic harmonic map: edge " + std::to_string(k) + " joins vertices " +
                       std::to_string(e.a) + " and " + std::to_string(e.b) + " with weight " +
                       std::to_string(e.weight) + "; expected two distinct vertices below " +
                       std::to_string(P) + " and a positive weight");
    if (!finite(e.lift))
      throw InputError("hyperbolic harmonic map: edge " + std::to_string(k) + " (vertices " +
                       std::to_string(e.a) + " and " + std::to_string(e.b) +
                       ") has a lift with a non-finite entry");
  }
  for (int v = 0; v < P; ++v)
    if (!(std::norm(p[v]) < 1))
      throw InputError("hyperbolic harmonic map: start point " + std::to_string(v) +
                       " lies outside the open Poincaré disk");

  HyperbolicHarmonicReport report;
  report.edges = edges;
  report.moved.assign(P, Lft{});
  std::vector<std::vector<int>> incident;
  if (options.reduce) {
    incident.resize(P);
    for (std::size_t k = 0; k < edges.size(); ++k) {
      incident[edges[k].a].push_back(static_cast<int>(k));
      incident[edges[k].b].push_back(static_cast<int>(k));
    }
  }
  // Vertices outside the domain back into it, their edges' lifts conjugated to match.
  std::vector<Lft> move(P);
  std::vector<char> touched(edges.size(), 0);
  auto recentre = [&]() {
    if (!options.reduce) return;
    std::vector<int> changed;
    for (int v = 0; v < P; ++v) {
      move[v] = options.reduce(p[v]);
      if (is_identity(move[v])) continue;
      changed.push_back(v);
      p[v] = move[v](p[v]);
      report.moved[v] = (move[v] * report.moved[v]).normalized();
    }
    if (changed.empty()) return;
    report.moves += static_cast<int>(changed.size());
    std::vector<int> edits;
    for (int v : changed)
      for (int k : incident[v])
        if (!touched[k]) touched[k] = 1, edits.push_back(k);
    std::sort(edits.begin(), edits.end());
    for (int k : edits) {
      LiftedEdge& e = report.edges[k];
      e.lift = snap_lift((move[e.a] * e.lift * move[e.b].inverse()).normalized(), options.reduce);
      touched[k] = 0;
    }
    for (int v : changed) move[v] = Lft{};
  };
  recentre();
  const std::vector<LiftedEdge>& work = report.edges;
  report.energy_start = report.energy = hyperbolic_harmonic_energy(work, p);
  NewtonSolver solver;
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(8 * edges.size() + 2 * P);
  std::vector<Lft> frame(P);
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    // Each vertex in its own frame (moved to the origin); there the Riemannian gradient and
    // Hessian of one edge term w (cosh d − 1), with q the neighbour seen from a and θ the
    // rotation between the two frames, x = 2q / (1 − |q|²), x0 = cosh d:
    //   g_a = −w x,  g_b = w R(θ)ᵀ x,  H_aa = H_bb = w x0 I,  H_ab = −w (I + x xᵀ/(1 + x0)) R(θ).
    for (int v = 0; v < P; ++v) frame[v] = to_origin(p[v]);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(2 * P);
    Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(P);
    triplets.clear();
    for (const LiftedEdge& e : work) {
      const Lft h = (frame[e.a] * e.lift * frame[e.b].inverse()).normalized();
      const Complex q = h(Complex(0.0));
      const double r = std::norm(q);
      const Eigen::Vector2d x = 2 * to_vector(q) / (1 - r);
      const double x0 = (1 + r) / (1 - r);
      const double theta = std::arg(h.derivative(Complex(0.0)));
      Eigen::Matrix2d R;
      R << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
      const Eigen::Matrix2d Hab =
          -e.weight * (Eigen::Matrix2d::Identity() + x * x.transpose() / (1 + x0)) * R;
      g.segment<2>(2 * e.a) -= e.weight * x;
      g.segment<2>(2 * e.b) += e.weight * R.transpose() * x;
      diagonal[e.a] += e.weight * x0;
      diagonal[e.b] += e.weight * x0;
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
          triplets.emplace_back(2 * e.a + i, 2 * e.b + j, Hab(i, j));
          triplets.emplace_back(2 * e.b + j, 2 * e.a + i, Hab(i, j));
        }
    }
    // A ridge far below the Hessian's scale keeps the factorisation definite in round-off.
    const double ridge = 1e-12 * diagonal.mean();
    for (int v = 0; v < P; ++v)
      for (int i = 0; i < 2; ++i) triplets.emplace_back(2 * v + i, 2 * v + i, diagonal[v] + ridge);
    Eigen::SparseMatrix<double> H(2 * P, 2 * P);
    H.setFromTriplets(triplets.begin(), triplets.end());
    if (!solver.factor(H)) break;
    const Eigen::VectorXd step = -solver.solve(g);
    const double slope = g.dot(step);  // minus the Newton decrement
    report.decrement = -slope / 2 / std::max(report.energy, 1e-300);
    report.iterations = iteration + 1;
    if (!(slope < 0) || report.decrement < options.tolerance) {
      report.converged = report.decrement < options.tolerance || slope == 0;
      break;
    }
    // Backtracking (Armijo) along the step, each vertex moved in its frame.
    std::vector<Complex> trial(P);
    bool accepted = false;
    for (double t = 1; t > 1e-10; t /= 2) {
      for (int v = 0; v < P; ++v)
        trial[v] = frame[v].inverse()(from_tangent(t * step.segment<2>(2 * v)));
      const double energy = hyperbolic_harmonic_energy(work, trial);
      if (energy <= report.energy + 1e-4 * t * slope) {
        p.swap(trial);
        recentre();
        report.energy = hyperbolic_harmonic_energy(work, p);  // the same up to round-off
        accepted = true;
        break;
      }
    }
    if (!accepted) {  // round-off at the minimum
      report.converged = report.decrement < 1e3 * options.tolerance;
      break;
    }
  }
  return report;
}

}  // namespace manifold_uv

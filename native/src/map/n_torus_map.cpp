#include "manifold_uv/map/n_torus_map.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "manifold_uv/atlas/fundamental_polygon.h"
#include "manifold_uv/atlas/n_torus.h"
#include "manifold_uv/error.h"
#include "manifold_uv/map/chart_fit_relax.h"
#include "manifold_uv/map/disk_mesh.h"
#include "manifold_uv/map/distortion.h"
#include "manifold_uv/map/floater_weights.h"
#include "manifold_uv/map/hyperbolic_harmonic_map.h"
#include "manifold_uv/map/project.h"
#include "manifold_uv/map/symmetric_weights.h"
#include "manifold_uv/mesh/halfedge_mesh.h"
#include "manifold_uv/topology/topology.h"

namespace manifold_uv {
namespace {

// Boundary indices of the sides holding boundary index k (one, or two at a corner).
std::vector<int> sides_at(const CutDisk& d, int k) {
  std::vector<int> out;
  const int S = static_cast<int>(d.side_start.size()) - 1;
  for (int i = 0; i < S; ++i) {
    if (k >= d.side_start[i] && k < d.side_start[i + 1]) out.push_back(i);
    if (k == d.side_start[i]) out.push_back((i + S - 1) % S);
  }
  return out;
}

// Interior edges of the cut disk joining two vertices of one side, as refined vertex pairs.
std::vector<std::array<int, 2>> dividing_edges(const CanonicalSchema& s, const CutDisk& d) {
  std::set<std::pair<int, int>> loop;
  for (const auto& side : s.sides)
    for (std::size_t i = 0; i + 1 < side.size(); ++i)
      loop.insert(std::minmax(side[i], side[i + 1]));
  std::vector<int> at(d.vertex_of.size(), -1);
  for (std::size_t k = 0; k < d.boundary.size(); ++k) at[d.boundary[k]] = static_cast<int>(k);
  std::set<std::pair<int, int>> found;
  for (const auto& t : d.triangles)
    for (int k = 0; k < 3; ++k) {
      const int x = t[k], y = t[(k + 1) % 3];
      if (at[x] < 0 || at[y] < 0) continue;
      const auto e = std::minmax(d.vertex_of[x], d.vertex_of[y]);
      if (loop.count(e)) continue;
      const auto a = sides_at(d, at[x]), b = sides_at(d, at[y]);
      bool shared = false;
      for (int i : a) shared = shared || std::find(b.begin(), b.end(), i) != b.end();
      if (shared) found.insert(e);
    }
  std::vector<std::array<int, 2>> out;
  for (const auto& [a, b] : found) out.push_back({a, b});
  return out;
}

bool finite_point(Complex z) { return std::isfinite(z.real()) && std::isfinite(z.imag()); }

bool finite_lift(const Lft& g) {
  return finite_point(g.a) && finite_point(g.b) && finite_point(g.c) && finite_point(g.d);
}

}  // namespace

double hyperbolic_triangle_area(Complex a, Complex b, Complex c) {
  // With a moved to the origin, the triangle (0, p, q) has area 2 arg(1 − p̄ q)⁻¹ =
  // 2 atan2(p × q, 1 − p · q) (the disk's area form integrated). The differences b − a, c − a
  // of nearby points are exact in floating point, so a triangle crowded to sides of 1e-10
  // keeps its relative precision, which π minus the angle sum (cancelling to 1e-16 absolute)
  // does not. Positive counter-clockwise.
  // The corner nearest the disk's centre goes to the origin (a cyclic shift keeps the sign):
  // the isometry's 1 − āz loses the fewest digits there.
  const Complex z[3] = {a, b, c};
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::norm(z[i]) < std::norm(z[k])) k = i;
  const Lft m = to_origin(z[k]);
  const Complex p = m(z[(k + 1) % 3]), q = m(z[(k + 2) % 3]);
  return 2 * std::atan2(p.real() * q.imag() - p.imag() * q.real(),
                        1 - (p.real() * q.real() + p.imag() * q.imag()));
}

double klein_signed_area2(Complex a, Complex b, Complex c) {
  const Complex p = poincare_to_klein(a), q = poincare_to_klein(b), r = poincare_to_klein(c);
  return (q.real() - p.real()) * (r.imag() - p.imag()) -
         (q.imag() - p.imag()) * (r.real() - p.real());
}

void check_finite_map(const NTorusMap& map) {
  for (std::size_t v = 0; v < map.vertex.size(); ++v)
    if (!finite_point(map.vertex[v]))
      throw std::runtime_error("n_torus_map: vertex " + std::to_string(v) +
                               " has a non-finite canonical point");
  for (std::size_t t = 0; t < map.corners.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (!finite_point(map.corners[t][k]))
        throw std::runtime_error("n_torus_map: corner " + std::to_string(k) + " of triangle " +
                                 std::to_string(t) + " is not finite");
}

NTorusMap n_torus_map(const std::vector<Eigen::Vector3d>& positions,
                      const std::vector<std::array<int, 3>>& triangles) {
  for (std::size_t v = 0; v < positions.size(); ++v)
    if (!positions[v].allFinite())
      throw InputError("the n-holed torus map needs finite positions, vertex " + std::to_string(v) +
                       " has a non-finite coordinate");
  NTorusMap out;
  out.schema = canonical_schema(positions, triangles);
  CanonicalSchema& s = out.schema;
  if (s.genus < 2)
    throw InputError("the n-holed torus map needs genus >= 2, this surface has genus " +
                     std::to_string(s.genus));
  const FundamentalPolygon polygon(s.genus);
  const int E = polygon.edge_count();

  // Split dividing edges (their midpoints become interior vertices), so that Tutte's theorem
  // applies: no interior edge, and so no triangle, on one straight side.
  out.disk = cut_disk(s);
  for (int round = 0; round < 3; ++round) {
    const auto dividing = dividing_edges(s, out.disk);
    if (dividing.empty()) break;
    if (round == 2) throw std::logic_error("n_torus_map: dividing edges left after splitting");
    out.dividing_edges += static_cast<int>(dividing.size());
    split_edges(s, dividing);
    out.disk = cut_disk(s);
  }
  const CutDisk& d = out.disk;
  const int D = static_cast<int>(d.vertex_of.size()), B = static_cast<int>(d.boundary.size());

  // Boundary: side i runs from corner i-1 to corner i; sides 4k and 4k+1 by arc length along
  // the geodesic, their partners through the pairing, so the seams agree.
  std::vector<Complex> z(D, Complex(0.0));
  std::vector<char> fixed(D, 0);
  auto side_index = [&](int i, int t) { return (d.side_start[i] + t) % B; };
  auto side_length = [&](int i) { return d.side_start[i + 1] - d.side_start[i]; };
  for (int i = 0; i < E; ++i) {
    if (i % 4 >= 2) continue;
    const int n = side_length(i);
    std::vector<double> arc(n + 1, 0.0);
    for (int t = 0; t < n; ++t)
      arc[t + 1] = arc[t] + (s.positions[d.vertex_of[d.boundary[side_index(i, t + 1)]]] -
                             s.positions[d.vertex_of[d.boundary[side_index(i, t)]]])
                                .norm();
    const Complex a = polygon.corner((i + E - 1) % E), b = polygon.corner(i);
    const int j = polygon.partner(i);
    const Lft to_partner = polygon.pairing(i).inverse();
    for (int t = 0; t <= n; ++t) {
      const int x = d.boundary[side_index(i, t)];
      const Complex p = t == 0 ? a : t == n ? b : geodesic_point(a, b, arc[t] / arc[n]);
      z[x] = p;
      fixed[x] = 1;
      const int y = d.boundary[side_index(j, n - t)];
      z[y] = to_partner(p);
      fixed[y] = 1;
    }
  }
  for (int k = 0; k < B; ++k)
    if (!fixed[d.boundary[k]])
      throw std::logic_error("n_torus_map: a boundary vertex was not placed");

  // Interior: Floater's weights, the boundary fixed in the Klein model where it is convex.
  std::vector<Eigen::Vector3d> disk_positions(D);
  for (int x = 0; x < D; ++x) disk_positions[x] = s.positions[d.vertex_of[x]];
  const DiskMesh disk = make_disk(disk_positions, d.triangles);
  for (int x = 0; x < D; ++x)
    if (disk.vertex_input[x] != x)
      throw std::logic_error("n_torus_map: the cut disk renumbered its vertices");
  const FloaterWeights weights = floater_weights(disk);
  Eigen::MatrixX2d uv = Eigen::MatrixX2d::Zero(D, 2);
  std::vector<char> free(D, 0);
  for (int x = 0; x < D; ++x) {
    free[x] = !fixed[x];
    if (fixed[x]) {
      const Complex k = poincare_to_klein(z[x]);
      uv.row(x) << k.real(), k.imag();
    }
  }
  solve_free(disk, weights, free, uv);
  for (int x = 0; x < D; ++x)
    if (free[x]) z[x] = klein_to_poincare({uv(x, 0), uv(x, 1)});
  for (int x = 0; x < D; ++x)
    if (!finite_point(z[x]))
      throw std::runtime_error("n_torus_map: the Tutte map put disk vertex " + std::to_string(x) +
                               " (refined vertex " + std::to_string(d.vertex_of[x]) +
                               ") at a non-finite point");
  out.disk_position = z;
  for (const auto& t : d.triangles)
    out.refined_flipped += !(klein_signed_area2(z[t[0]], z[t[1]], z[t[2]]) > 0);

  // Deck transformations: the twin of a point on side i is a point on side partner(i), and
  // deck(twin) = deck(point) ∘ g_i. Spread from each vertex's own copy (identity).
  out.deck.assign(D, Lft{});
  std::vector<std::vector<std::pair<int, int>>> twins(D);  // (twin, side of this copy)
  for (int i = 0; i < E; ++i) {
    const int n = side_length(i), j = polygon.partner(i);
    for (int t = 0; t <= n; ++t)
      twins[d.boundary[side_index(i, t)]].push_back({d.boundary[side_index(j, n - t)], i});
  }
  std::vector<char> known(D, 0);
  for (int v = 0; v < static_cast<int>(s.positions.size()); ++v) {
    known[v] = 1;
    std::vector<int> queue{v};
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const int x = queue[q];
      for (const auto& [y, i] : twins[x])
        if (!known[y]) {
          known[y] = 1;
          out.deck[y] = (out.deck[x] * polygon.pairing(i)).normalized();
          queue.push_back(y);
        }
    }
  }
  out.vertex.assign(s.positions.size(), Complex(0.0));
  for (int v = 0; v < static_cast<int>(s.positions.size()); ++v) out.vertex[v] = z[v];
  for (int x = 0; x < D; ++x) {
    if (!known[x]) throw std::logic_error("n_torus_map: a seam copy without a deck transformation");
    out.seam_error =
        std::max(out.seam_error, std::abs(out.deck[x](z[x]) - out.vertex[d.vertex_of[x]]));
    for (const auto& [y, i] : twins[x])  // the twins' positions agree under the pairing
      out.seam_error = std::max(out.seam_error, std::abs(polygon.pairing(i)(z[y]) - z[x]));
  }

  // Input triangles: corner 0 at its canonical point, the others carried along the refined
  // edges of the triangle's sides by the lift of each edge, deck(tail) ∘ deck(head)⁻¹ in
  // the face holding it.
  std::map<std::pair<int, int>, std::pair<int, int>>
      directed;  // (tail, head) -> (face, corner of tail)
  for (std::size_t f = 0; f < s.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k)
      directed[{s.triangles[f][k], s.triangles[f][(k + 1) % 3]}] = {static_cast<int>(f), k};
  auto lift = [&](int a, int b) {
    Lft g;
    const std::vector<int> chain = edge_chain(s, a, b);
    for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
      const auto [f, k] = directed.at({chain[i], chain[i + 1]});
      const int x = d.triangles[f][k], y = d.triangles[f][(k + 1) % 3];
      if (x != chain[i] || y != chain[i + 1])
        g = (g * out.deck[x] * out.deck[y].inverse()).normalized();
    }
    return g;
  };
  const int T = static_cast<int>(triangles.size()), V0 = static_cast<int>(positions.size());
  std::vector<std::array<Lft, 2>> corner_lift(T);  // corner 0 -> corners 1, 2
  for (int t = 0; t < T; ++t)
    corner_lift[t] = {lift(triangles[t][0], triangles[t][1]),
                      lift(triangles[t][0], triangles[t][2])};
  // Both halves of an input edge must give inverse lifts (the cut's transformations agree).
  {
    std::map<std::pair<int, int>, Lft> half;
    for (int t = 0; t < T; ++t) {
      const Lft l[3] = {Lft{}, corner_lift[t][0], corner_lift[t][1]};
      for (int k = 0; k < 3; ++k) {
        const int j = (k + 1) % 3;
        half[{triangles[t][k], triangles[t][j]}] = (l[k].inverse() * l[j]).normalized();
      }
    }
    for (const auto& [e, g] : half) {
      const auto twin = half.find({e.second, e.first});
      if (twin == half.end()) continue;
      const Complex z = out.vertex[e.first];
      const Complex round_trip = (g * twin->second)(z);
      out.lift_error = std::max(out.lift_error, std::abs(round_trip - z));
    }
  }
  std::vector<Complex> p(out.vertex.begin(), out.vertex.begin() + V0);
  // Each input triangle's share of the polygon: its mesh area over the mesh's.
  std::vector<double> target(T);
  double mesh_total = 0;
  for (int t = 0; t < T; ++t) {
    const auto& v = triangles[t];
    target[t] =
        0.5 * (positions[v[1]] - positions[v[0]]).cross(positions[v[2]] - positions[v[0]]).norm();
    mesh_total += target[t];
  }
  for (double& a : target) a *= mesh_total > 0 ? polygon.area() / mesh_total : 0;
  // Positive means a positive Klein signed area and a positive hyperbolic area (the latter
  // exact to relative round-off even for a triangle crowded to sides of 1e-10).
  std::vector<double> triangle_area(T);
  auto evaluate = [&](const std::vector<Complex>& q, int& flipped, double& area) {
    flipped = 0;
    area = 0;
    for (int t = 0; t < T; ++t) {
      const auto& v = triangles[t];
      const Complex c0 = q[v[0]], c1 = corner_lift[t][0](q[v[1]]), c2 = corner_lift[t][1](q[v[2]]);
      const double a = hyperbolic_triangle_area(c0, c1, c2);
      flipped += !(klein_signed_area2(c0, c1, c2) > 0 && a > 0);
      area += a;
      triangle_area[t] = a;
    }
  };
  // Area fit of the last evaluation: the target-weighted RMS of log(area / target) and the
  // largest |log| (a folded triangle counts as area 1e-300).
  auto area_fit = [&](double& rms, double& worst) {
    double sum = 0, weight = 0;
    worst = 0;
    for (int t = 0; t < T; ++t) {
      if (!(target[t] > 0)) continue;
      const double l = std::log(std::max(triangle_area[t], 1e-300) / target[t]);
      sum += target[t] * l * l;
      weight += target[t];
      worst = std::max(worst, std::abs(l));
    }
    rms = weight > 0 ? std::sqrt(sum / weight) : 0;
  };
  evaluate(p, out.flipped, out.area);
  out.tutte_flipped = out.flipped;

  // Where the loops run in parallel strands an input edge crosses many of them, and its lift
  // (the product of the pairings its refined chain crosses) takes the polygon that many tiles
  // away: entries of 1e6 on turbine, past the doubles on couplingdown (NaN). The refined
  // edges' lifts are single pairings, so the equivariant harmonic map is first solved on the
  // refined surface, every vertex kept in the central polygon (its edges' lifts conjugated
  // along); there each input edge's chain is short, and its lift, the product along it, too.
  const std::function<Lft(Complex)> reduce = [&polygon](Complex w) { return polygon.reduction(w); };
  bool far_lifts = !(out.lift_error < kNTorusFarLiftError);
  for (int t = 0; t < T && !far_lifts; ++t)
    far_lifts = !finite_lift(corner_lift[t][0]) || !finite_lift(corner_lift[t][1]);
  if (far_lifts) {
    PolygonMesh pm;
    pm.positions = s.positions;
    for (const auto& t : s.triangles) pm.add_face({t[0], t[1], t[2]});
    const HalfedgeMesh he(pm, std::vector<char>(pm.face_count(), 0));
    const std::vector<double> w = symmetric_mean_value_weights(he, s.positions);
    std::vector<LiftedEdge> refined_edges;
    for (std::size_t f = 0; f < d.triangles.size(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int x = d.triangles[f][k], y = d.triangles[f][(k + 1) % 3];
        const int a = d.vertex_of[x], b = d.vertex_of[y];
        if (a < b)
          refined_edges.push_back(
              {a, b, (out.deck[x] * out.deck[y].inverse()).normalized(), w[3 * f + k]});
      }
    std::vector<Complex> q = out.vertex;
    HyperbolicHarmonicOptions options;
    options.reduce = reduce;
    const HyperbolicHarmonicReport r = hyperbolic_harmonic_map(refined_edges, q, options);
    out.refined_relax_iterations = r.iterations;
    out.refined_relax_converged = r.converged;
    std::map<std::pair<int, int>, Lft> directed_lift;
    for (const LiftedEdge& e : r.edges) {
      directed_lift[{e.a, e.b}] = e.lift;
      directed_lift[{e.b, e.a}] = e.lift.inverse();
    }
    auto chain_lift = [&](int a, int b) {
      Lft g;
      const std::vector<int> chain = edge_chain(s, a, b);
      for (std::size_t i = 0; i + 1 < chain.size(); ++i)
        g = (g * directed_lift.at({chain[i], chain[i + 1]})).normalized();
      return snap_lift(g, reduce);
    };
    for (int t = 0; t < T; ++t)
      corner_lift[t] = {chain_lift(triangles[t][0], triangles[t][1]),
                        chain_lift(triangles[t][0], triangles[t][2])};
    p.assign(q.begin(), q.begin() + V0);
    for (int v = 0; v < V0; ++v)
      if (!finite_point(p[v]))
        throw std::runtime_error("n_torus_map: the refined harmonic map put vertex " +
                                 std::to_string(v) + " at a non-finite point");
    evaluate(p, out.flipped, out.area);
    out.refined_relax_flipped = out.flipped;
  }
  HyperbolicHarmonicOptions relax_options;
  relax_options.reduce = reduce;
  // A relaxation run with moves: its points are the moved ones, and the corner lifts are
  // conjugated by the moves (each snapped to its group element).
  auto adopt_moves = [&](const HyperbolicHarmonicReport& r) {
    if (r.moves == 0) return;
    for (int t = 0; t < T; ++t)
      for (int j = 0; j < 2; ++j)
        corner_lift[t][j] = snap_lift(
            (r.moved[triangles[t][0]] * corner_lift[t][j] * r.moved[triangles[t][j + 1]].inverse())
                .normalized(),
            reduce);
  };

  // Relaxation on the input triangles: the equivariant harmonic map of the hyperbolic metric
  // (hyperbolic_harmonic_map.h), every vertex free, the deck transformations of the cut fixed.
  // Its minimiser is an embedding; it is kept when it folds no input triangle (or fewer than
  // the Tutte map), else the Tutte map stays: a relaxation that folds is never accepted.
  std::vector<LiftedEdge> edges;
  {
    PolygonMesh pm;
    pm.positions = positions;
    for (const auto& t : triangles) pm.add_face({t[0], t[1], t[2]});
    const HalfedgeMesh he(pm, std::vector<char>(pm.face_count(), 0));
    const std::vector<double> w = symmetric_mean_value_weights(he, positions);
    for (int t = 0; t < T; ++t) {
      const auto& v = triangles[t];
      const Lft l[3] = {Lft{}, corner_lift[t][0], corner_lift[t][1]};
      for (int k = 0; k < 3; ++k) {
        const int j = (k + 1) % 3;
        if (v[k] < v[j])  // each edge once: its other half runs v[j] -> v[k]
          edges.push_back({v[k], v[j], (l[k].inverse() * l[j]).normalized(), w[3 * t + k]});
      }
    }
    std::vector<Complex> relaxed = p;
    const HyperbolicHarmonicReport r = hyperbolic_harmonic_map(edges, relaxed, relax_options);
    out.relax_iterations = r.iterations;
    out.relax_converged = r.converged;
    int relaxed_flipped = 0;
    double relaxed_area = 0;
    const std::vector<std::array<Lft, 2>> cut_lift = corner_lift;
    adopt_moves(r);
    evaluate(relaxed, relaxed_flipped, relaxed_area);
    out.relaxed_flipped = relaxed_flipped;
    if (relaxed_flipped == 0 || relaxed_flipped < out.flipped) {
      p = relaxed;
      edges = r.edges;
      out.relaxed = true;
      out.flipped = relaxed_flipped;
    } else {
      corner_lift = cut_lift;
    }
  }
  // The L2 stretch of the hyperbolic image (as the report measures it), which a kept round
  // must lower too: area alone can be bought with shear (anchor: stretch 28 -> 33).
  std::vector<std::array<Eigen::Vector3d, 3>> mesh_triangles(T), image_triangles(T);
  Eigen::AlignedBox3d box;
  for (const auto& x : positions) box.extend(x);
  const double zero_area = kZeroAreaTolerance * box.diagonal().squaredNorm();
  for (int t = 0; t < T; ++t)
    for (int k = 0; k < 3; ++k) mesh_triangles[t][k] = positions[triangles[t][k]];
  auto stretch = [&](const std::vector<Complex>& q) {
    for (int t = 0; t < T; ++t) {
      const auto& v = triangles[t];
      const Complex c[3] = {q[v[0]], corner_lift[t][0](q[v[1]]), corner_lift[t][1](q[v[2]])};
      for (int k = 0; k < 3; ++k) image_triangles[t][k] = {c[k].real(), c[k].imag(), 0};
    }
    return hyperbolic_distortion(mesh_triangles, image_triangles, zero_area).stretch_l2;
  };
  evaluate(p, out.flipped, out.area);
  area_fit(out.area_rms_before, out.area_log_max_before);
  out.area_rms = out.area_rms_before;
  out.area_log_max = out.area_log_max_before;

  // Area re-weighting (as periodic_relax.h does on the flat torus). Any harmonic map squeezes
  // a long protrusion exponentially (femur's shaft: hyperbolic areas of 1e-20); softening the
  // springs round squeezed vertices spreads them. The minimiser is an embedding for any
  // positive symmetric weights, so each round re-solves the same equivariant problem with new
  // weights, from the last map, and is kept only if it folds no more triangles and lowers the
  // area RMS and the L2 stretch; a rejected round halves the exponent once, a second one ends
  // the relax.
  if ((out.relaxed || far_lifts) && out.area_log_max > std::log(kNTorusAreaRelaxMinAreaMax)) {
    const int rounds = T > kNTorusAreaRelaxMaxTriangles ? 0 : kNTorusAreaRelaxRounds;
    double exponent = 0.5;
    std::vector<double> log_ratio(V0), vertex_weight(V0);
    std::vector<double> kept_area = triangle_area;
    double kept_stretch = stretch(p);
    for (int round = 0; round < rounds; ++round) {
      std::fill(log_ratio.begin(), log_ratio.end(), 0.0);
      std::fill(vertex_weight.begin(), vertex_weight.end(), 0.0);
      for (int t = 0; t < T; ++t) {
        if (!(target[t] > 0) || !(kept_area[t] > 0)) continue;
        const double l = std::log(kept_area[t] / target[t]);
        for (int v : triangles[t]) {
          log_ratio[v] += target[t] * l;
          vertex_weight[v] += target[t];
        }
      }
      for (int v = 0; v < V0; ++v)
        log_ratio[v] = vertex_weight[v] > 0 ? log_ratio[v] / vertex_weight[v] : 0;
      std::vector<LiftedEdge> trial_edges = edges;
      for (LiftedEdge& e : trial_edges)
        e.weight *= std::exp(std::clamp(exponent * 0.5 * (log_ratio[e.a] + log_ratio[e.b]),
                                        -kNTorusAreaRelaxMaxLogStep, kNTorusAreaRelaxMaxLogStep));
      std::vector<Complex> trial = p;
      const HyperbolicHarmonicReport r = hyperbolic_harmonic_map(trial_edges, trial, relax_options);
      int trial_flipped = 0;
      double trial_area = 0, rms = 0, worst = 0;
      const std::vector<std::array<Lft, 2>> kept_lift = corner_lift;
      adopt_moves(r);
      evaluate(trial, trial_flipped, trial_area);
      area_fit(rms, worst);
      ++out.area_rounds_tried;
      // On far lifts (turbine, couplingdown) the start itself may fold, and crowded triangles
      // of area 0 in round-off make the stretch infinite: there a round that folds fewer
      // triangles is kept, and an infinite stretch does not block a lower area RMS.
      const bool fewer = far_lifts && trial_flipped < out.flipped;
      const bool no_more = trial_flipped <= out.flipped && rms < out.area_rms;
      const double trial_stretch = fewer || no_more ? stretch(trial) : INFINITY;
      const bool keep = fewer || (no_more && (trial_stretch < kept_stretch ||
                                              (far_lifts && !std::isfinite(kept_stretch))));
      if (!keep) {
        corner_lift = kept_lift;
        exponent *= 0.5;
        if (exponent < 0.25) break;
        continue;
      }
      ++out.area_rounds_kept;
      out.relaxed = true;
      p.swap(trial);
      trial_edges = r.edges;
      edges.swap(trial_edges);
      kept_area = triangle_area;
      kept_stretch = trial_stretch;
      out.flipped = trial_flipped;
      out.area = trial_area;
      out.area_rms = rms;
      out.area_log_max = worst;
      out.relax_iterations += r.iterations;
      out.relax_converged = out.relax_converged && r.converged;
    }
  }
  // Every face whole in one chart window (chart_fit_relax.h): stiffer springs on the faces no
  // chart holds, then single vertex moves; each kept step folds nothing.
  out.chart_fit = chart_fit_relax(NTorusAtlas(s.genus), triangles, edges, corner_lift, p);
  // Back into the central polygon: each vertex by its own deck transformation, each
  // triangle's connected copy by the one of its corner 0 (a single isometry, so the copy keeps
  // its orientation exactly as evaluated; conjugating the lifts instead would stack long LFT
  // products, whose round-off flips tiny triangles near the polygon's corners).
  std::vector<Lft> into(V0);
  for (int v = 0; v < V0; ++v) into[v] = polygon.reduction(p[v]);
  out.corners.resize(T);
  out.corner_lift.resize(T);
  out.flipped = 0;
  out.area = 0;
  for (int t = 0; t < T; ++t) {
    const auto& v = triangles[t];
    const Lft& m = into[v[0]];
    out.corners[t] = {m(p[v[0]]), m(corner_lift[t][0](p[v[1]])), m(corner_lift[t][1](p[v[2]]))};
    for (int j = 0; j < 2; ++j)
      out.corner_lift[t][j] = (m * corner_lift[t][j] * into[v[j + 1]].inverse()).normalized();
    const auto& z = out.corners[t];
    const double a = hyperbolic_triangle_area(z[0], z[1], z[2]);
    out.flipped += !(klein_signed_area2(z[0], z[1], z[2]) > 0 && a > 0);
    out.area += a;
  }
  for (int v = 0; v < V0; ++v) out.vertex[v] = into[v](p[v]);
  check_finite_map(out);
  return out;
}

}  // namespace manifold_uv

#include "manifold_uv/atlas/n_torus.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "manifold_uv/error.h"

namespace manifold_uv {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Chart points this close outside the co-domain (rounding in an LFT round trip) count as in.
constexpr double kChartTolerance = 1e-12;
// Eq. 39's scale: with it every edge chart is injective for n = 2…8 (7/8 is also what the
// paper uses; 0.95 already folds for n = 2).
constexpr double kEdgeScale = 7.0 / 8.0;
// Hyperbolic radius of the inside and corner charts over the inradius, which is the
// injectivity radius at the centre and at the corner (the shortest loops through them run
// across to a paired edge, or along an edge: both 2·inradius long). Larger windows hold
// larger triangles whole: at the earlier (ρ/2 + inradius)/2 (0.90–0.94 of the inradius),
// elephant left 112 faces without a chart, helmet 136, anchor 128; at 0.98 19, 44, 104. The
// edge charts are at their own limit already (7/8; a larger λ folds them from n = 3 on: a
// paired edge's midpoint lies only two edges round).
constexpr double kDiskReach = 0.98;

bool identity(const Lft& g) { return g.b == 0.0 && g.c == 0.0 && g.a == g.d; }

// Jets of the holomorphic f in the real coordinates (s, t) of z = s + it: ∂s = f', ∂t = i f',
// ∂ss = f'', ∂st = i f'', ∂tt = −f''.
template <int N>
ChartJet<N> holomorphic_jet(const Lft& f, Complex z) {
  const Complex w = f(z), d1 = f.derivative(z), d2 = f.second_derivative(z);
  const Complex i(0.0, 1.0);
  auto put = [](Complex v) {
    Eigen::Matrix<double, N, 1> out = Eigen::Matrix<double, N, 1>::Zero();
    out(0) = v.real();
    out(1) = v.imag();
    return out;
  };
  ChartJet<N> jet;
  jet.value = put(w);
  jet.d.col(0) = put(d1);
  jet.d.col(1) = put(i * d1);
  jet.dd = {put(d2), put(i * d2), put(-d2)};
  return jet;
}

// A chart point that rounding pushed just past the boundary, put back on it.
Eigen::Vector2d clamp_to_chart(ChartShape shape, Eigen::Vector2d st) {
  if (shape == ChartShape::square) return st.cwiseMax(-0.5).cwiseMin(0.5);
  const double r = st.norm();
  return r > 0.5 ? Eigen::Vector2d(st * (0.5 / r)) : st;
}

bool within(ChartShape shape, const Eigen::Vector2d& st, double tolerance) {
  if (!std::isfinite(st.x()) || !std::isfinite(st.y())) return false;
  if (shape == ChartShape::square) return st.cwiseAbs().maxCoeff() <= 0.5 + tolerance;
  return st.squaredNorm() <= (0.5 + tolerance) * (0.5 + tolerance);
}

// Points spread over a chart's co-domain: a grid and a dense ring on the boundary.
std::vector<Eigen::Vector2d> chart_samples(ChartShape shape, int grid, int ring) {
  std::vector<Eigen::Vector2d> out;
  for (int a = 0; a <= grid; ++a) {
    for (int b = 0; b <= grid; ++b) {
      const Eigen::Vector2d st(-0.5 + double(a) / grid, -0.5 + double(b) / grid);
      if (within(shape, st, 0.0)) out.push_back(st);
    }
  }
  for (int k = 0; k < ring; ++k) {
    const double u = double(k) / ring;
    if (shape == ChartShape::disk) {
      out.emplace_back(0.5 * std::cos(2 * kPi * u), 0.5 * std::sin(2 * kPi * u));
    } else {
      const double e = -0.5 + std::fmod(4.0 * u, 1.0);
      const int side = int(4.0 * u);
      out.push_back(side == 0   ? Eigen::Vector2d(e, -0.5)
                    : side == 1 ? Eigen::Vector2d(0.5, e)
                    : side == 2 ? Eigen::Vector2d(-e, 0.5)
                                : Eigen::Vector2d(-0.5, -e));
    }
  }
  return out;
}

}  // namespace

std::unique_ptr<Atlas> make_n_torus_atlas(int genus) {
  return std::make_unique<NTorusAtlas>(genus);
}

NTorusAtlas::NTorusAtlas(int genus) : polygon_(genus) {
  const int count = polygon_.edge_count();
  const double omega = polygon_.omega();
  const double gamma = polygon_.inradius();
  const double big_omega = polygon_.circumradius();
  const double h = polygon_.edge_circle_distance();

  edge_scale_ = kEdgeScale;
  // β (eq. 45) is the point of the bisector of corner 0 that edge charts e_0 and e_1 both
  // reach at (−s, ±s). In edge 0's frame z = λ·st the bisector is the geodesic through −γ
  // (the centre) and iγ (the corner); it is symmetric about the line y = −x, so β = λs(−1 + i)
  // is its point on that line: λs = h − √(h² − ½).
  partition_half_width_ = (h - std::sqrt(h * h - 0.5)) / edge_scale_;
  // β is also the hyperbolic midpoint of centre and corner (distance ρ/2 from both). The
  // inside and corner charts must reach past β (they hold the partition wheels) and stay
  // below the inradius (the inside disk stays in the polygon, the corner disk stays injective:
  // disks about the two ends of an edge meet beyond half the edge length, which equals the
  // inradius here). Both are disks of hyperbolic radius kDiskReach · inradius, past ρ/2
  // (ρ/2 is 0.80–0.89 of the inradius for n = 2…8), so the partition keeps a margin in them.
  const double inradius = 2.0 * std::atanh(gamma);
  disk_scale_ = 2.0 * std::tanh(kDiskReach * inradius / 2.0);

  wedge_corner_ = polygon_.corner_cycle();

  const int charts = chart_count();
  cover_.resize(charts);
  cover_[inside_chart()] = Lft::scale(disk_scale_);
  for (int c = 1; c < corner_chart(); ++c) {
    cover_[c] = Lft::rotation(chart_edge(c, false) * omega) * Lft::translation(gamma) *
                Lft::scale(edge_scale_);
  }
  cover_[corner_chart()] = Lft::rotation((wedge_corner_[0] + 0.5) * omega) *
                           Lft::translation(big_omega) * Lft::scale(disk_scale_);
  // Eq. 39, c >= 0: turned by π onto the inner side of the partner edge. It equals the side
  // pairing applied to the cover map, so the two halves glue across s = 0.
  right_pieces_.resize(charts);
  for (int c = 1; c < corner_chart(); ++c) {
    right_pieces_[c] = Lft::rotation(chart_edge(c, true) * omega) * Lft::translation(gamma) *
                       Lft::scale(edge_scale_) * Lft::scale(-1.0);
  }
  // Eq. 44 with R_j = −j: wedge j (centred at π − jω) turned onto corner C_j's interior angle.
  for (int w = 0; w < count; ++w) {
    wedge_pieces_.push_back(Lft::rotation((wedge_corner_[w] + 0.5) * omega) *
                            Lft::translation(big_omega) * Lft::rotation(w * omega) *
                            Lft::scale(disk_scale_));
  }

  // The LFT pieces of each chart (eqs. 35, 39, 44, and their reductions where a piece leaves
  // the polygon), found by sampling the co-domain densely, bucketed by the polar sector of
  // the polygon their images reach (and the two sectors beside, so a sliver between samples
  // is not missed). canonical_to_chart inverts only the pieces of the point's sector.
  const int buckets = 2 * count;
  pieces_.resize(charts);
  bucket_pieces_.assign(charts, std::vector<std::vector<int>>(buckets));
  for (int c = 0; c < charts; ++c) {
    std::vector<Complex> keys;
    std::vector<std::vector<bool>> seen;
    for (const Eigen::Vector2d& st : chart_samples(chart_shape(c), 48, 4096)) {
      const Lft piece = chart_piece(c, st);
      const Complex key = piece(0.0);
      int index = -1;
      for (std::size_t k = 0; k < keys.size() && index < 0; ++k) {
        if (std::abs(keys[k] - key) < 1e-9) index = int(k);
      }
      if (index < 0) {
        index = int(keys.size());
        keys.push_back(key);
        pieces_[c].push_back(piece.inverse());
        seen.emplace_back(buckets, false);
      }
      const int b = bucket(piece(to_complex(st)));
      for (int d = -1; d <= 1; ++d) seen[index][(b + d + buckets) % buckets] = true;
    }
    for (std::size_t k = 0; k < keys.size(); ++k) {
      for (int b = 0; b < buckets; ++b) {
        if (seen[k][b]) bucket_pieces_[c][b].push_back(int(k));
      }
    }
  }

  adjacent_.assign(charts, std::vector<bool>(charts, false));
  for (int i = 0; i < charts; ++i) {
    for (const Eigen::Vector2d& st : chart_samples(chart_shape(i), 40, 1024)) {
      const Eigen::Vector2d inner = st * (1.0 - 1e-6);
      const Complex z = chart_piece(i, inner)(to_complex(inner));
      const int b = bucket(z);
      for (int j = 0; j < charts; ++j) {
        if (j != i && !adjacent_[i][j] && chart_lift(j, z, b)) {
          adjacent_[i][j] = adjacent_[j][i] = true;
        }
      }
    }
  }
}

int NTorusAtlas::bucket(Complex z) const {
  const int buckets = 2 * polygon_.edge_count();
  const int b = int(std::floor(std::arg(z) / (0.5 * polygon_.omega())));
  return ((b % buckets) + buckets) % buckets;
}

void NTorusAtlas::check_chart(int c) const {
  if (c < 0 || c >= chart_count()) {
    std::ostringstream out;
    out << "chart " << c << " is out of range: the " << genus()
        << "-holed torus atlas has charts 0.." << chart_count() - 1;
    throw InputError(out.str());
  }
}

ChartShape NTorusAtlas::chart_shape(int c) const {
  check_chart(c);
  return c == inside_chart() || c == corner_chart() ? ChartShape::disk : ChartShape::square;
}

bool NTorusAtlas::in_chart(int c, const Eigen::Vector2d& st) const {
  return within(chart_shape(c), st, 0.0);
}

int NTorusAtlas::edge_chart(int edge) const { return 1 + 2 * (edge / 4) + edge % 2; }

int NTorusAtlas::chart_edge(int c, bool right) const {
  check_chart(c);
  if (c == inside_chart() || c == corner_chart()) {
    std::ostringstream out;
    out << "chart " << c << " is not an edge chart (those are 1.." << 2 * genus() << ")";
    throw InputError(out.str());
  }
  const int j = c - 1;
  return 4 * (j / 2) + j % 2 + (right ? 2 : 0);
}

int NTorusAtlas::wedge(const Eigen::Vector2d& st) const {
  const int count = polygon_.edge_count();
  const double angle = std::atan2(st.y(), st.x());
  const int w = int(std::floor((kPi - angle) / polygon_.omega() + 0.5));
  return ((w % count) + count) % count;
}

Lft NTorusAtlas::chart_piece(int c, const Eigen::Vector2d& st) const {
  check_chart(c);
  const Lft& piece = c == corner_chart()                   ? wedge_pieces_[wedge(st)]
                     : st.x() < 0.0 || c == inside_chart() ? cover_[c]
                                                           : right_pieces_[c];
  const Lft g = polygon_.reduction(piece(to_complex(st)));
  return identity(g) ? piece : g * piece;
}

std::optional<Lft> NTorusAtlas::chart_lift(int c, Complex z, int b) const {
  const ChartShape shape = chart_shape(c);
  for (int k : bucket_pieces_[c][b < 0 ? bucket(z) : b]) {
    const Lft& inverse = pieces_[c][k];
    if (within(shape, to_vector(inverse(z)), kChartTolerance)) return inverse;
  }
  return std::nullopt;
}

ChartJet<3> NTorusAtlas::chart_to_canonical(int c, const Eigen::Vector2d& st) const {
  if (!in_chart(c, st)) {
    std::ostringstream out;
    out << "point (" << st.x() << ", " << st.y() << ") is outside chart " << c << " (the "
        << (chart_shape(c) == ChartShape::square ? "square [-1/2, 1/2]^2" : "disk of radius 1/2")
        << ")";
    throw InputError(out.str());
  }
  return holomorphic_jet<3>(chart_piece(c, st), to_complex(st));
}

namespace {

Complex disk_point(const Eigen::Vector3d& P) {
  if (!P.allFinite() || std::abs(P.z()) > 1e-9) {
    std::ostringstream out;
    out << "point (" << P.x() << ", " << P.y() << ", " << P.z()
        << ") is not a Poincaré-disk point (x, y, 0)";
    throw InputError(out.str());
  }
  return {P.x(), P.y()};
}

}  // namespace

namespace {

// The point st of chart c's extended frame on the disk, InputError outside the frame.
Complex extended_point(const NTorusAtlas& atlas, int c, const Eigen::Vector2d& st) {
  const double scale =
      atlas.chart_shape(c) == ChartShape::square ? atlas.edge_scale() : atlas.disk_scale();
  if (!st.allFinite() || !(scale * scale * st.squaredNorm() < 1.0)) {
    std::ostringstream out;
    out << "(" << st.x() << ", " << st.y() << ") lies outside chart " << c
        << "'s extended frame (|st| < " << 1.0 / scale << " expected)";
    throw InputError(out.str());
  }
  return atlas.chart_cover(c)(to_complex(st));
}

}  // namespace

Eigen::Vector3d NTorusAtlas::extended_to_canonical(int c, const Eigen::Vector2d& st) const {
  check_chart(c);
  const Complex z = extended_point(*this, c, st);
  const Complex r = polygon_.reduction(z)(z);
  return {r.real(), r.imag(), 0.0};
}

std::optional<Lft> NTorusAtlas::extended_to_chart(int c, const Eigen::Vector2d& st, int d) const {
  check_chart(c);
  check_chart(d);
  const std::optional<Lft> to_d = disk_to_chart(extended_point(*this, c, st), d);
  if (!to_d) return std::nullopt;
  return (*to_d * cover_[c]).normalized();
}

std::optional<Lft> NTorusAtlas::disk_to_chart(Complex z, int d) const {
  check_chart(d);
  if (!std::isfinite(z.real()) || !std::isfinite(z.imag()) || !(std::norm(z) < 1.0)) {
    std::ostringstream out;
    out << "(" << z.real() << ", " << z.imag() << ") lies outside the Poincaré disk";
    throw InputError(out.str());
  }
  const Lft g = polygon_.reduction(z);
  const std::optional<Lft> lift = chart_lift(d, g(z));
  if (!lift) return std::nullopt;
  return (identity(g) ? *lift : *lift * g).normalized();
}

std::optional<CanonicalJet> NTorusAtlas::canonical_to_chart(int c, const Eigen::Vector3d& P) const {
  check_chart(c);
  const Complex z = disk_point(P);
  const Lft g = polygon_.reduction(z);
  const std::optional<Lft> lift = chart_lift(c, g(z));
  if (!lift) return std::nullopt;
  const Lft f = identity(g) ? *lift : *lift * g;
  const ChartJet<2> jet = holomorphic_jet<2>(f, z);
  CanonicalJet out;
  out.value = clamp_to_chart(chart_shape(c), jet.value);
  out.d.setZero();
  out.d.leftCols<2>() = jet.d;
  for (int k = 0; k < 2; ++k) {
    out.dd[k].setZero();
    out.dd[k](0, 0) = jet.dd[0](k);
    out.dd[k](0, 1) = out.dd[k](1, 0) = jet.dd[1](k);
    out.dd[k](1, 1) = jet.dd[2](k);
  }
  return out;
}

int NTorusAtlas::partition_chart(const Eigen::Vector3d& P) const {
  Complex z = disk_point(P);
  z = polygon_.reduction(z)(z);
  const int count = polygon_.edge_count();
  const double omega = polygon_.omega();
  // The sector of edge a lies between the bisectors of corners a−1 and a; in edge a's frame
  // it splits into the wheel (c < −s), the partition square and the corner piece (|d| > s).
  int a = int(std::floor(std::arg(z) / omega + 0.5));
  a = ((a % count) + count) % count;
  const Complex w =
      (Lft::translation(-polygon_.inradius()) * Lft::rotation(-a * omega))(z) / edge_scale_;
  const double s = partition_half_width_;
  if (std::abs(w.imag()) > s) return corner_chart();
  if (w.real() < -s) return inside_chart();
  return edge_chart(a);
}

bool NTorusAtlas::in_partition(int c, const Eigen::Vector2d& st) const {
  return partition_chart(chart_to_canonical(c, st).value) == c;
}

bool NTorusAtlas::adjacent(int i, int j) const {
  check_chart(i);
  check_chart(j);
  return adjacent_[i][j];
}

ChartJet<1> NTorusAtlas::proto_blend(int c, const Eigen::Vector2d& st) const {
  ChartJet<1> jet;
  jet.value.setZero();
  jet.d.setZero();
  for (auto& m : jet.dd) m.setZero();
  if (!in_chart(c, st)) return jet;
  if (chart_shape(c) == ChartShape::disk) {
    // f(u) = (1 − u)⁴ with u = 4|st|².
    const double u = 4.0 * st.squaredNorm(), v = 1.0 - u;
    const double f = v * v * v * v, f1 = -4.0 * v * v * v, f2 = 12.0 * v * v;
    const double us = 8.0 * st.x(), ut = 8.0 * st.y();
    jet.value(0) = f;
    jet.d << f1 * us, f1 * ut;
    jet.dd[0](0) = f2 * us * us + 8.0 * f1;
    jet.dd[1](0) = f2 * us * ut;
    jet.dd[2](0) = f2 * ut * ut + 8.0 * f1;
    return jet;
  }
  // b(x) = (1 − 4x²)⁴.
  auto bump = [](double x) {
    const double v = 1.0 - 4.0 * x * x;
    return Eigen::Vector3d(v * v * v * v, -32.0 * x * v * v * v,
                           -32.0 * v * v * v + 768.0 * x * x * v * v);
  };
  const Eigen::Vector3d bs = bump(st.x()), bt = bump(st.y());
  jet.value(0) = bs(0) * bt(0);
  jet.d << bs(1) * bt(0), bs(0) * bt(1);
  jet.dd[0](0) = bs(2) * bt(0);
  jet.dd[1](0) = bs(1) * bt(1);
  jet.dd[2](0) = bs(0) * bt(2);
  return jet;
}

ManifoldPoint NTorusAtlas::manifold_point(const Eigen::Vector3d& P) const {
  ManifoldPoint point;
  for (int c = 0; c < chart_count(); ++c) {
    if (const auto jet = canonical_to_chart(c, P)) point.push_back({c, jet->value});
  }
  return point;
}

std::optional<ChartJet<2>> NTorusAtlas::transition(int i, int j, const Eigen::Vector2d& st) const {
  check_chart(j);
  if (!in_chart(i, st)) return std::nullopt;
  const Lft piece = chart_piece(i, st);
  const std::optional<Lft> lift = chart_lift(j, piece(to_complex(st)));
  if (!lift) return std::nullopt;
  ChartJet<2> jet = holomorphic_jet<2>(*lift * piece, to_complex(st));
  jet.value = clamp_to_chart(chart_shape(j), jet.value);
  return jet;
}

namespace {

double frame_scale(const NTorusAtlas& atlas, int c) {
  return atlas.chart_shape(c) == ChartShape::square ? atlas.edge_scale() : atlas.disk_scale();
}

Complex klein_in_frame(double scale, const Eigen::Vector2d& st, int c) {
  const Complex p = scale * to_complex(st);
  if (!std::isfinite(p.real()) || !std::isfinite(p.imag()) || !(std::norm(p) < 1.0)) {
    std::ostringstream out;
    out << "triangle corner (" << st.x() << ", " << st.y() << ") of chart " << c
        << " lies outside the Poincaré disk of that chart (|st| < " << 1.0 / scale << " expected)";
    throw InputError(out.str());
  }
  return poincare_to_klein(p);
}

}  // namespace

Eigen::Vector2d NTorusAtlas::triangle_point(int c, const std::array<Eigen::Vector2d, 3>& corners,
                                            const Eigen::Vector3d& bary) const {
  const double scale = frame_scale(*this, c);
  if (!bary.allFinite()) throw InputError("barycentric coordinates must be finite");
  Complex k = 0.0;
  for (int v = 0; v < 3; ++v) k += bary(v) * klein_in_frame(scale, corners[v], c);
  if (!(std::norm(k) < 1.0)) {
    throw InputError(
        "barycentric coordinates reach past the Klein disk (use a convex combination)");
  }
  return to_vector(klein_to_poincare(k) / scale);
}

Eigen::Vector3d NTorusAtlas::triangle_barycentric(int c,
                                                  const std::array<Eigen::Vector2d, 3>& corners,
                                                  const Eigen::Vector2d& st) const {
  const double scale = frame_scale(*this, c);
  Eigen::Matrix3d m;
  for (int v = 0; v < 3; ++v) {
    const Complex k = klein_in_frame(scale, corners[v], c);
    m.col(v) << k.real(), k.imag(), 1.0;
  }
  const Complex k = klein_in_frame(scale, st, c);
  const Eigen::PartialPivLU<Eigen::Matrix3d> lu(m);
  if (!(std::abs(lu.determinant()) > 1e-300)) {
    std::ostringstream out;
    out << "the triangle in chart " << c << " is degenerate (its corners are collinear in the "
        << "Klein model), so barycentric coordinates are undefined";
    throw InputError(out.str());
  }
  return lu.solve(Eigen::Vector3d(k.real(), k.imag(), 1.0));
}

}  // namespace manifold_uv

#include "manifold_uv/map/periodic_relax.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

double cover_area(const std::array<Eigen::Vector2d, 3>& t) {
  const Eigen::Vector2d a = t[1] - t[0], b = t[2] - t[0];
  return 0.5 * (a.x() * b.y() - a.y() * b.x());
}

// Better on both counts: the area RMS and the L2 stretch.
bool improves(const Distortion& trial, const Distortion& current) {
  return trial.area_rms < current.area_rms && trial.stretch_l2 < current.stretch_l2;
}

// One round's weights: each edge's times exp(γ (log r_i + log r_j) / 2), r_v the
// mesh-area-weighted mean log area ratio over the faces round vertex v.
void reweight(const HalfedgeMesh& m, const std::vector<Eigen::Vector3d>& positions,
              const std::vector<double>& area_ratio, const std::vector<double>& weights,
              double exponent, double max_log_step, std::vector<double>& trial_weights) {
  const int nv = m.vertex_count(), nh = m.halfedge_count();
  std::vector<double> log_ratio(nv, 0.0), vertex_area(nv, 0.0);
  for (int f = 0; f < m.face_count(); ++f) {
    const double r = area_ratio[f];
    if (!(r > 0) || !std::isfinite(r)) continue;  // zero-area mesh face or flat image
    int h = m.face_halfedge(f);
    const double a = 0.5 * (positions[m.head(h)] - positions[m.tail(h)])
                               .cross(positions[m.head(m.next(h))] - positions[m.tail(h)])
                               .norm();
    for (int k = 0; k < 3; ++k, h = m.next(h)) {
      log_ratio[m.tail(h)] += a * std::log(r);
      vertex_area[m.tail(h)] += a;
    }
  }
  for (int v = 0; v < nv; ++v)
    log_ratio[v] = vertex_area[v] > 0 ? log_ratio[v] / vertex_area[v] : 0;
  trial_weights.resize(nh);
  for (int h = 0; h < nh; ++h) {
    const double step = exponent * 0.5 * (log_ratio[m.tail(h)] + log_ratio[m.head(h)]);
    trial_weights[h] = weights[h] * std::exp(std::clamp(step, -max_log_step, max_log_step));
  }
}

}  // namespace

Distortion periodic_distortion(const HalfedgeMesh& m, const std::vector<Eigen::Vector3d>& positions,
                               const PeriodicMap& map, double zero_area,
                               const CoverToCanonical& canonical) {
  const int nf = m.face_count();
  std::vector<std::array<Eigen::Vector3d, 3>> mesh(nf), image(nf);
  for (int f = 0; f < nf; ++f) {
    const auto cover = cover_triangle(m, map, f);
    int h = m.face_halfedge(f);
    for (int k = 0; k < 3; ++k, h = m.next(h)) {
      mesh[f][k] = positions[m.tail(h)];
      image[f][k] =
          canonical ? canonical(cover[k]) : Eigen::Vector3d(cover[k].x(), cover[k].y(), 0);
    }
  }
  return distortion(mesh, image, zero_area);
}

Distortion periodic_distortion(const HalfedgeMesh& m, const std::vector<Eigen::Vector3d>& positions,
                               const PeriodicMap& map, double zero_area,
                               const std::vector<char>& measured,
                               const CoverToCanonical& canonical) {
  if (static_cast<int>(measured.size()) != m.face_count())
    throw InputError("periodic_distortion: " + std::to_string(measured.size()) +
                     " measured-face flags for a mesh of " + std::to_string(m.face_count()) +
                     " faces");
  std::vector<std::array<Eigen::Vector3d, 3>> mesh, image;
  for (int f = 0; f < m.face_count(); ++f) {
    if (!measured[f]) continue;
    const auto cover = cover_triangle(m, map, f);
    std::array<Eigen::Vector3d, 3> x, y;
    int h = m.face_halfedge(f);
    for (int k = 0; k < 3; ++k, h = m.next(h)) {
      x[k] = positions[m.tail(h)];
      y[k] = canonical ? canonical(cover[k]) : Eigen::Vector3d(cover[k].x(), cover[k].y(), 0);
    }
    mesh.push_back(x);
    image.push_back(y);
  }
  return distortion(mesh, image, zero_area);
}

bool periodic_map_valid(const HalfedgeMesh& m, const PeriodicMap& map) {
  double total = 0;
  for (int f = 0; f < m.face_count(); ++f) {
    const double a = cover_area(cover_triangle(m, map, f));
    if (!(a > 0)) return false;
    total += a;
  }
  return std::abs(total - 1) < 1e-9;
}

PeriodicRelaxStats relax_periodic_map(
    const HalfedgeMesh& m, const std::vector<Eigen::Vector3d>& positions, double zero_area,
    const std::function<PeriodicMap(const std::vector<double>&)>& solve,
    const PeriodicRelaxOptions& options, std::vector<double>& weights, PeriodicMap& map,
    const CoverToCanonical& canonical) {
  const int nh = m.halfedge_count(), nv = m.vertex_count();
  if (static_cast<int>(weights.size()) != nh)
    throw InputError("relax_periodic_map: " + std::to_string(weights.size()) +
                     " weights for a mesh of " + std::to_string(nh) + " halfedges");
  if (static_cast<int>(positions.size()) != nv || static_cast<int>(map.position.size()) != nv)
    throw InputError("relax_periodic_map: positions and map need one entry per vertex (" +
                     std::to_string(nv) + ")");
  if (options.rounds < 0 || !(options.exponent > 0) || !(options.max_log_step > 0))
    throw InputError("relax_periodic_map needs rounds >= 0 and a positive exponent and step, got " +
                     std::to_string(options.rounds) + ", " + std::to_string(options.exponent) +
                     " and " + std::to_string(options.max_log_step));
  PeriodicRelaxStats stats;
  stats.before = stats.after = periodic_distortion(m, positions, map, zero_area, canonical);
  std::vector<double> trial_weights(nh);
  double exponent = options.exponent;
  const int rounds = stats.before.area_max > options.min_area_max ? options.rounds : 0;
  for (int round = 0; round < rounds; ++round) {
    reweight(m, positions, stats.after.area_ratio, weights, exponent, options.max_log_step,
             trial_weights);
    ++stats.rounds_tried;
    PeriodicMap trial = solve(trial_weights);
    Distortion d;
    const bool valid = periodic_map_valid(m, trial);
    if (valid) d = periodic_distortion(m, positions, trial, zero_area, canonical);
    if (!valid || !improves(d, stats.after)) {
      // A step too long for the stretch: halve it once; a second rejection ends the relax.
      exponent *= 0.5;
      if (exponent < 0.5 * options.exponent) break;
      continue;
    }
    map = std::move(trial);
    weights = trial_weights;
    stats.after = std::move(d);
    ++stats.rounds_kept;
  }
  return stats;
}

PeriodicRelaxStats relax_crowded_periodic_map(
    const HalfedgeMesh& m, const std::vector<Eigen::Vector3d>& positions, double zero_area,
    const std::function<PeriodicMap(const std::vector<double>&)>& solve,
    const CrowdedRelaxOptions& options, const std::vector<char>& measured,
    std::vector<double>& weights, PeriodicMap& map, const CoverToCanonical& canonical) {
  const int nh = m.halfedge_count(), nv = m.vertex_count(), nf = m.face_count();
  if (static_cast<int>(weights.size()) != nh)
    throw InputError("relax_crowded_periodic_map: " + std::to_string(weights.size()) +
                     " weights for a mesh of " + std::to_string(nh) + " halfedges");
  if (static_cast<int>(positions.size()) != nv || static_cast<int>(map.position.size()) != nv)
    throw InputError("relax_crowded_periodic_map: positions and map need one entry per vertex (" +
                     std::to_string(nv) + ")");
  if (static_cast<int>(measured.size()) != nf)
    throw InputError("relax_crowded_periodic_map: " + std::to_string(measured.size()) +
                     " measured-face flags for a mesh of " + std::to_string(nf) + " faces");
  if (options.rounds < 0 || !(options.exponent > 0) || !(options.max_log_step > 0) ||
      !(options.min_exponent > 0) || !(options.min_exponent <= options.exponent))
    throw InputError(
        "relax_crowded_periodic_map needs rounds >= 0, a positive exponent and step and a "
        "minimum exponent in (0, exponent], got " +
        std::to_string(options.rounds) + ", " + std::to_string(options.exponent) + ", " +
        std::to_string(options.max_log_step) + " and " + std::to_string(options.min_exponent));
  PeriodicRelaxStats stats;
  stats.before = stats.after =
      periodic_distortion(m, positions, map, zero_area, measured, canonical);
  Distortion all = periodic_distortion(m, positions, map, zero_area, canonical);
  std::vector<double> trial_weights;
  double exponent = options.exponent;
  for (int round = 0; round < options.rounds && exponent >= options.min_exponent; ++round) {
    reweight(m, positions, all.area_ratio, weights, exponent, options.max_log_step, trial_weights);
    ++stats.rounds_tried;
    PeriodicMap trial = solve(trial_weights);
    Distortion d;
    const bool valid = periodic_map_valid(m, trial);
    if (valid) d = periodic_distortion(m, positions, trial, zero_area, measured, canonical);
    if (!valid || !(d.area_rms < stats.after.area_rms)) {
      exponent *= 0.5;
      continue;
    }
    map = std::move(trial);
    weights = trial_weights;
    stats.after = std::move(d);
    all = periodic_distortion(m, positions, map, zero_area, canonical);
    exponent = std::min(1.5 * exponent, options.exponent);
    ++stats.rounds_kept;
  }
  return stats;
}

}  // namespace manifold_uv

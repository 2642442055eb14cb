#include "manifold_uv/map/stretch_relax.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "manifold_uv/error.h"
#include "manifold_uv/map/distortion.h"
#include "manifold_uv/topology/topology.h"

namespace manifold_uv {
namespace {

constexpr double kFlatStretch = 1e12;

// Every triangle of the orientation of the whole map (its total signed area).
bool all_oriented(const DiskMesh& disk, const Eigen::MatrixX2d& uv) {
  double total = 0;
  for (const auto& t : disk.triangles)
    total += signed_area2(uv.row(t[0]), uv.row(t[1]), uv.row(t[2]));
  const double sign = total < 0 ? -1.0 : 1.0;
  for (const auto& t : disk.triangles)
    if (!(sign * signed_area2(uv.row(t[0]), uv.row(t[1]), uv.row(t[2])) > 0)) return false;
  return true;
}

void check_uv(const DiskMesh& disk, const Eigen::MatrixX2d& uv) {
  if (uv.rows() != disk.vertex_count())
    throw InputError("uv has " + std::to_string(uv.rows()) + " rows, expected one per vertex (" +
                     std::to_string(disk.vertex_count()) + ")");
}

// One pass over the triangles gives both what the relax needs of a map: its L2 stretch, as
// plane_distortion(disk, uv).stretch_l2 (the sums over the same triangles in the same order,
// so bit-identical, with no per-triangle arrays), and the per-vertex stretch of
// vertex_stretch (only where vertex is non-null).
double measure_stretch(const DiskMesh& disk, const Eigen::MatrixX2d& uv,
                       std::vector<double>* vertex) {
  check_uv(disk, uv);
  Eigen::AlignedBox3d box;
  for (const auto& p : disk.positions) box.extend(p);
  const double diagonal = box.diagonal().norm();
  const double zero_area = kZeroAreaTolerance * diagonal * diagonal;
  const int nv = disk.vertex_count();
  std::vector<double> sum, area;
  if (vertex) sum.assign(nv, 0), area.assign(nv, 0);
  double mesh_total = 0, image_total = 0, stretch2_sum = 0;
  int faces = 0;
  for (const auto& t : disk.triangles) {
    std::array<Eigen::Vector3d, 3> mesh, image;
    for (int k = 0; k < 3; ++k) {
      mesh[k] = disk.positions[t[k]];
      image[k] = Eigen::Vector3d(uv(t[k], 0), uv(t[k], 1), 0);
    }
    const TriangleDistortion d = triangle_distortion(mesh, image);
    if (vertex && d.mesh_area > 0) {
      double s2 = kFlatStretch * kFlatStretch;
      if (d.sigma2 > 0)
        s2 = std::min(s2, (1 / (d.sigma1 * d.sigma1) + 1 / (d.sigma2 * d.sigma2)) / 2);
      for (int v : t) sum[v] += d.mesh_area * s2, area[v] += d.mesh_area;
    }
    if (!(d.mesh_area > zero_area)) continue;
    mesh_total += d.mesh_area;
    image_total += d.image_area;
    stretch2_sum += d.mesh_area * (1 / (d.sigma1 * d.sigma1) + 1 / (d.sigma2 * d.sigma2)) / 2;
    ++faces;
  }
  if (vertex) {
    vertex->assign(nv, 1.0);
    for (int v = 0; v < nv; ++v)
      if (area[v] > 0) (*vertex)[v] = std::sqrt(sum[v] / area[v]);
  }
  if (faces == 0) return Distortion().stretch_l2;
  const double inv_s = std::sqrt(image_total / mesh_total);
  return image_total > 0 ? inv_s * std::sqrt(stretch2_sum / mesh_total) : INFINITY;
}

}  // namespace

std::vector<double> vertex_stretch(const DiskMesh& disk, const Eigen::MatrixX2d& uv) {
  std::vector<double> out;
  measure_stretch(disk, uv, &out);
  return out;
}

FloaterWeights stretch_weights(const FloaterWeights& weights, const std::vector<double>& stretch) {
  const int nv = static_cast<int>(weights.start.size()) - 1;
  if (static_cast<int>(stretch.size()) != nv)
    throw InputError("the stretch has " + std::to_string(stretch.size()) +
                     " values for weights of " + std::to_string(nv) + " vertices");
  for (int v = 0; v < nv; ++v)
    if (!(stretch[v] > 0 && std::isfinite(stretch[v])))
      throw InputError("the stretch at vertex " + std::to_string(v) + " is " +
                       std::to_string(stretch[v]) + ", expected positive and finite");
  FloaterWeights out = weights;
  for (int v = 0; v < nv; ++v) {
    double total = 0;
    for (int k = out.start[v]; k < out.start[v + 1]; ++k)
      total += out.weight[k] = weights.weight[k] / stretch[weights.neighbour[k]];
    for (int k = out.start[v]; k < out.start[v + 1]; ++k) out.weight[k] /= total;
  }
  return out;
}

StretchRelaxStats stretch_relax(const DiskMesh& disk, const FloaterWeights& weights,
                                const StretchRelaxOptions& options, Eigen::MatrixX2d& uv,
                                LinearSolver solver) {
  if (options.resolves < 0 || options.sweeps < 0)
    throw InputError("stretch_relax needs non-negative rounds and sweeps, got " +
                     std::to_string(options.resolves) + " and " + std::to_string(options.sweeps));
  StretchRelaxStats stats;
  // The per-vertex stretch of the current map comes with its L2 stretch, from one pass.
  std::vector<double> stretch;
  stats.stretch_before = stats.stretch_after = measure_stretch(disk, uv, &stretch);
  const VertexStars stars = vertex_stars(disk);
  std::vector<char> free(disk.vertex_count(), 0);
  for (int v = 0; v < disk.vertex_count(); ++v) free[v] = !stars.on_boundary[v];
  FloaterWeights current = weights;
  for (int round = 0; round < options.resolves; ++round) {
    // Yoshizawa's rounds accumulate: the new weights divide the last ones.
    FloaterWeights next = stretch_weights(current, stretch);
    Eigen::MatrixX2d trial = uv;
    solve_free(disk, next, free, trial, solver);
    // Floater's theorem says the trial is valid; doubles get the last word.
    std::vector<double> trial_stretch;
    const double s = measure_stretch(disk, trial, &trial_stretch);
    if (!(s < stats.stretch_after) || !all_oriented(disk, trial)) break;
    uv = std::move(trial);
    stretch = std::move(trial_stretch);
    current = std::move(next);
    stats.stretch_after = s;
    ++stats.resolves_kept;
  }
  if (options.sweeps > 0) {
    Eigen::MatrixX2d trial = uv;
    const RelaxStats r =
        relax(disk, stars, stretch_weights(current, stretch), options.sweeps, trial);
    const double s = measure_stretch(disk, trial, nullptr);
    if (s < stats.stretch_after) {
      uv = std::move(trial);
      stats.stretch_after = s;
      stats.relax = r;
    }
  }
  return stats;
}

}  // namespace manifold_uv

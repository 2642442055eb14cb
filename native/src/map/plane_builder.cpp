#include "manifold_uv/map/plane_builder.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "manifold_uv/map/condition_split.h"
#include "manifold_uv/map/edge_split.h"
#include "manifold_uv/map/square_boundary.h"

namespace manifold_uv {
PlaneMap build_plane_map(DiskMesh input, LinearSolver solver, BoundaryPlacement placement) {
  PlaneMap out;
  out.disk = std::move(input);  // by value: a caller's temporary disk is moved, not copied
  // Four corners need four boundary vertices: split the longest boundary edge until there are.
  while (out.disk.boundary.size() < 4) {
    const auto& b = out.disk.boundary;
    const int nb = static_cast<int>(b.size());
    int best = 0;
    double longest = -1;
    for (int i = 0; i < nb; ++i) {
      const double l = (out.disk.positions[b[(i + 1) % nb]] - out.disk.positions[b[i]]).norm();
      if (l > longest) longest = l, best = i;
    }
    out.disk = split_edges(out.disk, {{b[best], b[(best + 1) % nb]}});
    ++out.boundary_splits;
  }

  const auto& b = out.disk.boundary;
  const int nb = static_cast<int>(b.size());
  std::vector<double> length(nb);
  double total = 0;
  for (int i = 0; i < nb; ++i)
    total += length[i] = (out.disk.positions[b[(i + 1) % nb]] - out.disk.positions[b[i]]).norm();
  const double floor = 1e-6 * (total > 0 ? total / nb : 1.0);
  std::vector<double> arc(nb + 1, 0.0);
  for (int i = 0; i < nb; ++i) arc[i + 1] = arc[i] + std::max(length[i], floor);

  out.corners[0] = 0;
  for (int k = 1; k < 4; ++k) {
    const double target = arc[nb] * k / 4;
    int best =
        static_cast<int>(std::lower_bound(arc.begin(), arc.begin() + nb, target) - arc.begin());
    if (best > 0 && target - arc[best - 1] <= arc[best] - target) --best;
    out.corners[k] = std::clamp(best, out.corners[k - 1] + 1, nb - (4 - k));
  }

  // The boundary placement (square_boundary.h): by arc length, bent at the corners after
  // their surface angles.
  const Eigen::MatrixX2d boundary_uv = square_boundary(out.disk, out.corners, arc, placement);

  ConditionSplit split = condition_split(
      std::move(out.disk), {out.corners[0], out.corners[1], out.corners[2], out.corners[3]});
  out.disk = std::move(split.disk);
  out.dividing_edges = split.dividing_edges;
  out.ears = split.ears;
  out.weights = floater_weights(out.disk);
  out.uv = project(out.disk, out.weights, boundary_uv, solver);
  return out;
}

}  // namespace manifold_uv

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "component_builders.h"
#include "manifold_uv/map/convex_sphere_map.h"
#include "manifold_uv/map/paper_sphere_map.h"
#include "manifold_uv/map/repair.h"
#include "manifold_uv/map/sphere_relax.h"
#include "manifold_uv/map/sphere_stretch.h"
#include "manifold_uv/map/symmetric_weights.h"

namespace manifold_uv::detail {
namespace {

int folded_faces(const std::vector<std::array<int, 3>>& triangles,
                 const std::vector<Eigen::Vector3d>& p) {
  int n = 0;
  // Orientation in difference form, exact enough for tiny triangles.
  for (const auto& t : triangles) n += !(sphere_orientation(p[t[0]], p[t[1]], p[t[2]]) > 0);
  return n;
}

double solid_angle_sum(const std::vector<std::array<int, 3>>& triangles,
                       const std::vector<Eigen::Vector3d>& p) {
  double solid = 0;
  for (const auto& t : triangles) {
    const Eigen::Vector3d &a = p[t[0]], &b = p[t[1]], &c = p[t[2]];
    solid += 2 * std::atan2(a.dot(b.cross(c)), 1 + a.dot(b) + b.dot(c) + c.dot(a));
  }
  return solid;
}

}  // namespace

// The paper's construction where it verifies, else (or by choice) the one with a guarantee:
// Tutte, Maxwell-Cremona, central projection; then relaxed on the sphere.
ComponentImage build_sphere(const LocalSurface& s, const Atlas& atlas, const MapOptions& options) {
  ComponentImage b;
  const HalfedgeMesh he = oriented_halfedges(s.mesh);
  std::vector<std::array<int, 3>> triangles(s.mesh.face_count());
  for (int f = 0; f < s.mesh.face_count(); ++f)
    for (int k = 0; k < 3; ++k) triangles[f][k] = s.mesh.corner_vertex[3 * f + k];
  const std::vector<double> weights = symmetric_mean_value_weights(he, s.mesh.positions);
  // A candidate map with its charts; faces no chart holds (only on coarse meshes) count
  // against it, and the rotation search below is costly.
  auto charted = [&](std::vector<Eigen::Vector3d> p) {
    ComponentImage x;
    x.vertex = std::move(p);
    for (const auto& t : triangles) x.corners.push_back({x.vertex[t[0]], x.vertex[t[1]], x.vertex[t[2]]});
    assign_sphere_charts(atlas, x);
    return x;
  };
  auto without_chart = [](const ComponentImage& x) { return std::count(x.triangle_chart.begin(), x.triangle_chart.end(), -1); };
  // On a coarse mesh a triangle's corners can be too far apart for any one chart (and the
  // convex map's lid can be too large for one); a rotation of the sphere keeps the map valid,
  // so try a fixed sequence of them and keep the best.
  auto rotate_into_charts = [&](ComponentImage& x) {
    if (x.corners.size() > 20000) return;
    std::mt19937_64 rng(20030512);
    std::normal_distribution<double> normal;
    ComponentImage best = x;
    const int trials = static_cast<int>(std::clamp<std::size_t>(2000000 / x.corners.size(), 64, 8192));
    for (int trial = 0; trial < trials && without_chart(best) > 0; ++trial) {
      const Eigen::Matrix3d R = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized().toRotationMatrix();
      ComponentImage r = x;
      for (auto& v : r.vertex) v = R * v;
      for (auto& t : r.corners)
        for (auto& p : t) p = R * p;
      assign_sphere_charts(atlas, r);
      if (without_chart(r) < without_chart(best)) best = std::move(r);
    }
    x = std::move(best);
  };
  auto stretch = [&](const ComponentImage& x) { return sphere_stretch_l2(triangles, s.mesh.positions, x.vertex); };
  std::string paper_failure;
  std::vector<double> relax_weights = weights;
  if (options.sphere != SphereConstruction::convex) {
    PaperSphereMap paper = paper_sphere_map(triangles, s.mesh.positions);
    if ((paper.valid || options.sphere == SphereConstruction::paper) && !paper.position.empty()) {
      b = charted(std::move(paper.position));
      b.construction = "paper";
      b.repaired = paper.folded_before_repair;
    }
    if (!paper.valid) paper_failure = paper.failure;
  }
  // With relaxing on, the convex map is built (and its stretch minimised) even beside a
  // valid paper map: on long protrusions (cow, camel) it ends far less stretched.
  const bool minimise = options.relax_resolves > 0;
  if (options.sphere != SphereConstruction::paper &&
      (b.vertex.empty() || without_chart(b) > 0 || minimise)) {
    SphereMapResult convex_map = convex_sphere_map(he, weights);
    std::vector<Eigen::Vector3d> convex = std::move(convex_map.position);
    const int repaired = folded_faces(triangles, convex);
    if (repaired > 0) repair_sphere_map(triangles, s.mesh.positions, convex);
    std::vector<double> convex_relax_weights = weights;
    if (minimise && sphere_map_valid(triangles, convex)) {
      convex_relax_weights =
          minimise_sphere_stretch(he, s.mesh.positions, weights, convex_map.outer_face, {}, convex).weights;
      // The polytope's lid, one mesh face, takes a large spherical triangle: the larger that
      // face on the mesh, the less it is stretched. So the rounds also start from the largest
      // face as the lid, and the lower stretch of the two is kept (cow: L2 stretch 24.6 ->
      // 7.8, bunny00 76 -> 8.6; man and armadillo do better with the central lid).
      int largest = 0;
      double largest_area = -1;
      for (int f = 0; f < static_cast<int>(triangles.size()); ++f) {
        const auto& x = s.mesh.positions;
        const auto& t = triangles[f];
        const double area = (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm();
        if (area > largest_area) largest_area = area, largest = f;
      }
      std::vector<Eigen::Vector3d> wide = convex_sphere_map(he, weights, largest).position;
      if (largest != convex_map.outer_face && sphere_map_valid(triangles, wide)) {
        const SphereStretchStats st = minimise_sphere_stretch(he, s.mesh.positions, weights, largest, {}, wide);
        if (st.stretch_after < sphere_stretch_l2(triangles, s.mesh.positions, convex))
          convex = std::move(wide), convex_relax_weights = st.weights;
      }
    }
    ComponentImage c = charted(std::move(convex));
    // The polytope's lid is one large spherical triangle (cow: 2 to 7% of the sphere), at times
    // too large for any chart as it lies; a rotation fits it before the comparison below.
    if (minimise && !b.vertex.empty() && without_chart(c) > without_chart(b)) rotate_into_charts(c);
    // Automatic: the paper's map where every face has a chart or it leaves fewer without one
    // than the convex map (before the rotation search below, which favours neither), and,
    // between maps as well charted, the paper's unless the convex one has an L2 stretch lower
    // by a fifth: the paper's maps are the more conformal, and gain more from the relax below
    // (blobby: 1.55 before it, 1.48 after, against the convex map's 1.28 and angles worse).
    if (b.vertex.empty() || without_chart(c) < without_chart(b) ||
        (without_chart(c) == without_chart(b) && (without_chart(b) > 0 ||
                                                (sphere_map_valid(triangles, c.vertex) && stretch(c) < 0.8 * stretch(b))))) {
      b = std::move(c);
      b.construction = "convex";
      b.repaired = repaired;
      relax_weights = std::move(convex_relax_weights);
    }
  }
  if (b.vertex.empty()) {
    b.failure = "the paper's sphere construction failed: " + paper_failure;
    return b;
  }
  // Relax only a valid map whose faces all have a chart (a coarse mesh's large faces are
  // better left where the rotation search can fit them): its kernel-bounded steps keep it
  // valid, and the result is kept only if every face still has a chart and the L2 stretch
  // does not rise.
  if (options.relax_sweeps > 0 && folded_faces(triangles, b.vertex) == 0 && without_chart(b) == 0) {
    std::vector<Eigen::Vector3d> relaxed = b.vertex;
    // The stretch weights of the first map serve every sweep: recomputing them per sweep
    // costs a distortion pass each and changed the outcome little.
    const std::vector<double> w = sphere_stretch_weights(he, s.mesh.positions, relax_weights, relaxed);
    relax_sphere(he, w, options.relax_sweeps, relaxed);
    if (folded_faces(triangles, relaxed) == 0 &&
        std::abs(solid_angle_sum(triangles, relaxed) - 4 * M_PI) < 1e-9) {
      ComponentImage r = charted(std::move(relaxed));
      // Kept where it does not raise the stretch: on a stretch-minimised convex map the
      // sweeps pull protrusions back in (homer: L2 stretch 5.6 to 8.4).
      if (without_chart(r) == 0 && stretch(r) <= stretch(b)) {
        r.construction = b.construction;
        r.repaired = b.repaired;
        b = std::move(r);
      }
    }
  }
  b.flipped = folded_faces(triangles, b.vertex);
  const double solid = solid_angle_sum(triangles, b.vertex);
  if (without_chart(b) > 0) rotate_into_charts(b);
  b.valid = b.flipped == 0 && std::abs(solid - 4 * M_PI) < 1e-9;
  if (!b.valid)
    b.failure = std::to_string(b.flipped) + " faces fold on the sphere (solid angles sum to " +
                std::to_string(solid / M_PI) + "π) after the repair, in the " + b.construction +
                " construction" + (paper_failure.empty() ? "" : " (the paper's: " + paper_failure + ")");
  return b;
}

}  // namespace manifold_uv::detail

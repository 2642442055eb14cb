// The area re-weighting of the torus and cylinder maps (periodic_relax.h): on CGAL's real
// meshes it lowers the distortion and the maps stay bijections whose seams agree under the
// transitions and whose loops keep their homology classes.
#include "manifold_uv/map/periodic_relax.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <random>

#include "generated_meshes.h"
#include "manifold_uv/error.h"
#include "manifold_uv/map/centroid_system.h"
#include "manifold_uv/map/parameterization.h"
#include "manifold_uv/map/symmetric_weights.h"
#include "map/map_test_support.h"

namespace manifold_uv {
namespace {

PolygonMesh cgal_mesh(const std::string& name) {
  const std::string dir = testing::cgal_meshes_dir();
  if (dir.empty()) throw std::runtime_error("tests/cgal_data.py could not extract CGAL's meshes");
  return testing::read_off_for_tests(dir + "/" + name);
}

const double* chart_st(const ComponentMap& c, std::size_t t, int k, int chart) {
  return &c.chart_st[((t * 3 + k) * c.charts + chart) * 2];
}

// Seams: every chart holding a triangle puts its corners on the same canonical point.
void expect_seams_agree(const ComponentMap& c) {
  const auto atlas = make_atlas(c.manifold, c.genus);
  double worst = 0;
  for (std::size_t t = 0; t < c.triangles.size(); ++t)
    for (int ch = 0; ch < c.charts; ++ch) {
      if (std::isnan(chart_st(c, t, 0, ch)[0])) continue;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector2d st(chart_st(c, t, k, ch)[0], chart_st(c, t, k, ch)[1]);
        worst = std::max(
            worst, (atlas->chart_to_canonical(ch, st).value - c.corner_canonical[t][k]).norm());
      }
    }
  EXPECT_LT(worst, 1e-9);
}

// GGT's premise and conclusion: positive symmetric weights, and the loops' images running once
// round the flat torus along their own axes.
void expect_ggt_weights_keep_the_classes(const HalfedgeMesh& he, const HomologyBasis& basis,
                                         const std::vector<double>& weights,
                                         const PeriodicMap& map) {
  for (int h = 0; h < he.halfedge_count(); ++h) {
    if (!(weights[h] > 0) || weights[h] != weights[he.twin(h)]) {
      ADD_FAILURE() << "halfedge " << h << ": weight " << weights[h] << ", twin's "
                    << weights[he.twin(h)];
      break;
    }
  }
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector2d period = Eigen::Vector2d::Zero();
    for (int h : basis.loops[k])
      period += map.position[he.head(h)] + map.shift[h].cast<double>() - map.position[he.tail(h)];
    const int axis = map.swapped ? 1 - k : k;
    EXPECT_NEAR(period[axis], 1, 1e-12);
    EXPECT_NEAR(period[1 - axis], 0, 1e-12);
  }
}

struct Measured {
  Distortion harmonic, relaxed;
  double harmonic_seconds = 0, relaxed_seconds = 0;
};

// The map without and with the relax; both must be verified bijections with agreeing seams.
Measured map_both_ways(const std::string& name, ManifoldKind kind) {
  const PolygonMesh mesh = cgal_mesh(name);
  Measured out;
  for (int rounds : {0, MapOptions().periodic_relax_rounds}) {
    MapOptions options;
    options.periodic_relax_rounds = rounds;
    const Parameterization p = parameterize(mesh, options);
    EXPECT_EQ(p.components.size(), 1u);
    const ComponentMap& c = p.components[0];
    EXPECT_EQ(c.manifold, kind) << name;
    EXPECT_TRUE(c.bijective) << name << ": " << c.failure;
    EXPECT_EQ(c.flipped_faces, 0) << name;
    EXPECT_EQ(c.faces_without_chart, 0) << name;
    expect_seams_agree(c);
    (rounds == 0 ? out.harmonic : out.relaxed) = c.distortion;
    (rounds == 0 ? out.harmonic_seconds : out.relaxed_seconds) = c.seconds;
  }
  const Distortion &a = out.harmonic, &b = out.relaxed;
  std::printf(
      "%-24s area_rms %.3f -> %.3f  area_max %.4g -> %.4g  stretch_l2 %.3f -> %.3f  "
      "conformal_mean %.3f -> %.3f  seconds %.3f -> %.3f\n",
      name.c_str(), a.area_rms, b.area_rms, a.area_max, b.area_max, a.stretch_l2, b.stretch_l2,
      a.conformal_mean, b.conformal_mean, out.harmonic_seconds, out.relaxed_seconds);
  return out;
}

// elk: legs and antlers packed into tiny regions by the harmonic map (area_max 6.3e5 in
// session 2's report). The relax must win by a wide margin on area, and not lose on stretch.
TEST(PeriodicRelax, ElkTorusLosesMostOfItsAreaDistortion) {
  const Measured m = map_both_ways("elk.off", ManifoldKind::torus);
  EXPECT_LT(m.relaxed.area_rms, 0.5 * m.harmonic.area_rms);
  EXPECT_LT(m.relaxed.area_max, 1e-3 * m.harmonic.area_max);
  EXPECT_LT(m.relaxed.stretch_l2, m.harmonic.stretch_l2);
}

TEST(PeriodicRelax, RotorTorusLosesAreaDistortion) {
  const Measured m = map_both_ways("rotor.off", ManifoldKind::torus);
  EXPECT_LT(m.relaxed.area_rms, 0.8 * m.harmonic.area_rms);
  EXPECT_LT(m.relaxed.stretch_l2, m.harmonic.stretch_l2);
}

// The dragon's strip map squeezes its head and tail (area RMS 5.1 unrelaxed).
TEST(PeriodicRelax, DragonCylinderLosesAreaDistortion) {
  const Measured m = map_both_ways("ChineseDragon-10kv.off", ManifoldKind::cylinder);
  EXPECT_LT(m.relaxed.area_rms, 0.5 * m.harmonic.area_rms);
  EXPECT_LT(m.relaxed.stretch_l2, m.harmonic.stretch_l2);
}

// GGT: the relaxed weights are positive and symmetric, so the loops' images still run once
// round the flat torus along their own axes.
TEST(PeriodicRelax, RelaxedElkKeepsItsLoopsHomologyClasses) {
  const PolygonMesh mesh = testing::triangulated(cgal_mesh("elk.off"));
  const Topology topo = analyze(mesh);
  const HalfedgeMesh he(mesh, topo.flipped);
  const HomologyBasis basis = homology_basis(he, mesh.positions);
  const auto system = periodic_harmonic_system(he, basis);
  std::vector<double> weights = symmetric_mean_value_weights(he, mesh.positions);
  PeriodicMap map = periodic_harmonic_map(he, basis, weights, system.get());
  const std::vector<double> initial = weights;
  const PeriodicRelaxStats stats = relax_periodic_map(
      he, mesh.positions, 0,
      [&](const std::vector<double>& w) {
        return periodic_harmonic_map(he, basis, w, system.get());
      },
      PeriodicRelaxOptions(), weights, map);
  EXPECT_GE(stats.rounds_kept, 1);
  EXPECT_NE(weights, initial);
  EXPECT_TRUE(periodic_map_valid(he, map));
  expect_ggt_weights_keep_the_classes(he, basis, weights, map);
}

// b9_mesh's component 0: a torus of 4,793 triangles with 16 holes capped, whose handle is one
// edge between two stretches of the same capped loop. The plain relax left it at area_max
// 3.8e8, stretch_l2 2.9e4 and 2 faces in no chart (the handle's edge ran 0.9 of the way round
// the torus); the crowded relax and the chart fit measured 5.6e4, 277 and 0.
TEST(PeriodicRelax, CrowdedB9TorusGetsEveryFaceInAChart) {
  const PolygonMesh mesh = cgal_mesh("b9_mesh.off");
  const Parameterization p = parameterize(mesh, MapOptions());
  ASSERT_EQ(p.components.size(), 47u);
  const ComponentMap& c = p.components[0];
  ASSERT_EQ(c.manifold, ManifoldKind::torus);
  EXPECT_EQ(c.holes_capped, 16);
  EXPECT_EQ(c.triangles.size(), 4793u);
  EXPECT_TRUE(c.bijective) << c.failure;
  EXPECT_EQ(c.flipped_faces, 0);
  EXPECT_EQ(c.faces_without_chart, 0);
  expect_seams_agree(c);
  std::printf(
      "b9_mesh component 0: area_rms %.3f area_max %.4g stretch_l2 %.4g conformal_max %.4g\n",
      c.distortion.area_rms, c.distortion.area_max, c.distortion.stretch_l2,
      c.distortion.conformal_max);
  EXPECT_LT(c.distortion.area_max, 1e6);
  EXPECT_LT(c.distortion.stretch_l2, 1e3);
  EXPECT_LT(c.distortion.area_rms, 1.71);
}

// The crowded relax on elk's harmonic map (area_rms 4.6 on the flat torus), measured on every
// face and on half of them: it keeps only rounds that lower the measured area RMS (4.6 -> 0.89
// and 5.0 -> 0.96 measured), and GGT keeps the loops' classes under its positive symmetric
// weights.
TEST(PeriodicRelax, CrowdedRelaxLowersTheMeasuredAreaAndKeepsTheClasses) {
  const PolygonMesh mesh = testing::triangulated(cgal_mesh("elk.off"));
  const Topology topo = analyze(mesh);
  const HalfedgeMesh he(mesh, topo.flipped);
  const HomologyBasis basis = homology_basis(he, mesh.positions);
  const auto system = periodic_harmonic_system(he, basis);
  const auto solve = [&](const std::vector<double>& w) {
    return periodic_harmonic_map(he, basis, w, system.get());
  };
  for (bool every_face : {true, false}) {
    std::vector<double> weights = symmetric_mean_value_weights(he, mesh.positions);
    PeriodicMap map = solve(weights);
    // Measured: every face, or the faces of one half of the vertices only.
    std::vector<char> measured(he.face_count(), 1);
    if (!every_face)
      for (int f = 0; f < he.face_count(); ++f)
        measured[f] = he.tail(he.face_halfedge(f)) < he.vertex_count() / 2;
    const Distortion start = periodic_distortion(he, mesh.positions, map, 0, measured);
    const PeriodicRelaxStats stats = relax_crowded_periodic_map(
        he, mesh.positions, 0, solve, CrowdedRelaxOptions(), measured, weights, map);
    std::printf(
        "elk crowded relax (%s): area_rms %.3f -> %.3f, area_max %.4g -> %.4g, %d of %d "
        "rounds kept\n",
        every_face ? "every face" : "half", stats.before.area_rms, stats.after.area_rms,
        stats.before.area_max, stats.after.area_max, stats.rounds_kept, stats.rounds_tried);
    EXPECT_EQ(stats.before.area_rms, start.area_rms);
    EXPECT_EQ(stats.before.faces, start.faces);
    EXPECT_GE(stats.rounds_kept, 1);
    EXPECT_LT(stats.after.area_rms, 0.5 * stats.before.area_rms);
    EXPECT_EQ(periodic_distortion(he, mesh.positions, map, 0, measured).area_rms,
              stats.after.area_rms);
    EXPECT_TRUE(periodic_map_valid(he, map));
    expect_ggt_weights_keep_the_classes(he, basis, weights, map);
  }
}

TEST(PeriodicRelax, CrowdedRelaxRefusesBadInput) {
  const PolygonMesh mesh = testing::triangulated(testing::quad_grid(8, 5, true, true));
  const HalfedgeMesh he(mesh, analyze(mesh).flipped);
  const HomologyBasis basis = homology_basis(he, mesh.positions);
  std::vector<double> weights(he.halfedge_count(), 1.0);
  PeriodicMap map = periodic_harmonic_map(he, basis, weights);
  auto solve = [&](const std::vector<double>& w) { return periodic_harmonic_map(he, basis, w); };
  const std::vector<char> all(he.face_count(), 1), short_flags(3, 1);
  const CrowdedRelaxOptions good;
  std::vector<double> short_weights(3, 1.0);
  EXPECT_THROW(
      relax_crowded_periodic_map(he, mesh.positions, 0, solve, good, all, short_weights, map),
      InputError);
  EXPECT_THROW(
      relax_crowded_periodic_map(he, mesh.positions, 0, solve, good, short_flags, weights, map),
      InputError);
  std::vector<Eigen::Vector3d> few(2);
  EXPECT_THROW(relax_crowded_periodic_map(he, few, 0, solve, good, all, weights, map), InputError);
  CrowdedRelaxOptions bad = good;
  bad.rounds = -1;
  EXPECT_THROW(relax_crowded_periodic_map(he, mesh.positions, 0, solve, bad, all, weights, map),
               InputError);
  bad = good;
  bad.exponent = 0;
  EXPECT_THROW(relax_crowded_periodic_map(he, mesh.positions, 0, solve, bad, all, weights, map),
               InputError);
  bad = good;
  bad.max_log_step = -1;
  EXPECT_THROW(relax_crowded_periodic_map(he, mesh.positions, 0, solve, bad, all, weights, map),
               InputError);
  bad = good;
  bad.min_exponent = 0;
  EXPECT_THROW(relax_crowded_periodic_map(he, mesh.positions, 0, solve, bad, all, weights, map),
               InputError);
  bad = good;
  bad.min_exponent = 2 * good.exponent;
  EXPECT_THROW(relax_crowded_periodic_map(he, mesh.positions, 0, solve, bad, all, weights, map),
               InputError);
  EXPECT_THROW(periodic_distortion(he, mesh.positions, map, 0, short_flags), InputError);
}

// One system, solved again with new weights, equals a fresh solve (the kept symbolic
// factorisation is only an ordering); the LU path for asymmetric weights too.
TEST(CentroidSystem, RepeatedSolvesEqualFreshOnes) {
  const PolygonMesh mesh = testing::triangulated(testing::quad_grid(14, 9, false, false));
  const HalfedgeMesh he(mesh, analyze(mesh).flipped);
  std::vector<char> free(he.vertex_count(), 1);
  Eigen::MatrixX2d fixed = Eigen::MatrixX2d::Zero(he.vertex_count(), 2);
  for (int h = 0; h < he.halfedge_count(); ++h)
    if (he.is_boundary(h)) {
      const Eigen::Vector3d& p = mesh.positions[he.tail(h)];
      free[he.tail(h)] = 0, fixed.row(he.tail(h)) << p.x(), p.y() + 0.1 * p.x() * p.x();
    }
  CentroidSystem system(he, free);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.1, 10);
  for (bool symmetric : {true, false, true}) {
    std::vector<double> w(he.halfedge_count());
    for (int h = 0; h < he.halfedge_count(); ++h)
      if (!symmetric || h < he.twin(h)) w[h] = w[he.twin(h)] = u(rng);
    Eigen::MatrixX2d reused = fixed, fresh = fixed;
    system.solve(w, nullptr, symmetric, reused);
    solve_centroid_system(he, w, free, nullptr, !symmetric ? false : true, fresh);
    EXPECT_LT((reused - fresh).cwiseAbs().maxCoeff(), 1e-12);
    // The equations hold at every free vertex.
    double residual = 0;
    for (int v = 0; v < he.vertex_count(); ++v) {
      if (!free[v]) continue;
      Eigen::RowVector2d sum = Eigen::RowVector2d::Zero();
      const int h0 = he.vertex_halfedge(v);
      int h = h0;
      do sum += w[h] * (reused.row(he.head(h)) - reused.row(v)), h = he.rotate(h);
      while (h != h0);
      residual = std::max(residual, sum.norm());
    }
    EXPECT_LT(residual, 1e-10);
  }
}

TEST(PeriodicRelax, RefusesBadInput) {
  const PolygonMesh mesh = testing::triangulated(testing::quad_grid(8, 5, true, true));
  const HalfedgeMesh he(mesh, analyze(mesh).flipped);
  const HomologyBasis basis = homology_basis(he, mesh.positions);
  std::vector<double> weights(he.halfedge_count(), 1.0);
  PeriodicMap map = periodic_harmonic_map(he, basis, weights);
  auto solve = [&](const std::vector<double>& w) { return periodic_harmonic_map(he, basis, w); };
  std::vector<double> short_weights(3, 1.0);
  EXPECT_THROW(relax_periodic_map(he, mesh.positions, 0, solve, {}, short_weights, map),
               InputError);
  PeriodicRelaxOptions negative;
  negative.rounds = -1;
  EXPECT_THROW(relax_periodic_map(he, mesh.positions, 0, solve, negative, weights, map),
               InputError);
  PeriodicRelaxOptions flat;
  flat.exponent = 0;
  EXPECT_THROW(relax_periodic_map(he, mesh.positions, 0, solve, flat, weights, map), InputError);
  std::vector<Eigen::Vector3d> few(2);
  EXPECT_THROW(relax_periodic_map(he, few, 0, solve, {}, weights, map), InputError);
  MapOptions options;
  options.periodic_relax_rounds = -2;
  EXPECT_THROW(parameterize(mesh, options), InputError);
}

}  // namespace
}  // namespace manifold_uv

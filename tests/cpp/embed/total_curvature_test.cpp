// Gauss–Bonnet on every closed embedding the embed tests use (issue #6): ∫K dA = 2πχ for any
// smooth immersed closed surface, whatever the fit's accuracy, so the adaptive quadrature
// (total_curvature.h) must land within its own error bound of 2πχ wherever it finds no fold;
// and where the fit is not an immersion (CGAL's tetrahedra) it must name the fold.
//
// The tolerance: the quadrature's own bound Σ |children's rule − cell's rule| (it keeps the
// children's sum, far more accurate than that difference), plus 1e-9 · 4π for rounding. The
// bound itself must stay small (at most 2 × the requested 1e-2 · 4π), or the check would be
// empty.
#include "manifold_uv/embed/total_curvature.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "embed_test_support.h"
#include "manifold_uv/embed/coarse_embedding.h"
#include "manifold_uv/embed/embed_report.h"
#include "manifold_uv/embed/mesh_point.h"
#include "manifold_uv/embed/mesh_refinement.h"
#include "manifold_uv/error.h"
#include "manifold_uv/io/mesh_io.h"
#include "map/map_test_support.h"

namespace manifold_uv::testing {
namespace {

PolygonMesh cgal(const std::string& name) {
  const std::string dir = cgal_meshes_dir();
  EXPECT_FALSE(dir.empty()) << "tests/cgal_data.py could not extract CGAL's meshes";
  return read_mesh(dir + "/" + name);
}

const ComponentMap& fitted_map(const ComponentEmbedding& e) {
  return e.refinement ? e.refinement->map : e.map;
}

ComponentEmbedding embed_one(const PolygonMesh& mesh) {
  MeshEmbedding m = embed(mesh);
  EXPECT_EQ(m.components.size(), 1u);
  return std::move(m.components.at(0));
}

// The theorem on an immersed closed surface, and the report's "gauss_bonnet" saying so.
void expect_gauss_bonnet(const char* name, const ComponentEmbedding& e, int euler,
                         const TotalCurvatureOptions& options = {}) {
  ASSERT_TRUE(e.surface) << name << ": " << e.failure;
  ASSERT_EQ(closed_euler_characteristic(e.map), std::optional<int>(euler)) << name;
  const TotalCurvature tc = total_curvature(*e.surface, fitted_map(e), options);
  const double expected = 2 * M_PI * euler;
  std::printf(
      "[ figures  ] %s: ∫K dA / 4π %.7f (expected %.1f), error bound %.2e, ∫|K| dA / 4π %.3f, "
      "%.1f cells per triangle, fold %s\n",
      name, tc.integral / (4 * M_PI), expected / (4 * M_PI), tc.error / (4 * M_PI),
      tc.absolute / (4 * M_PI), double(tc.cells) / fitted_map(e).triangles.size(),
      tc.fold ? "yes" : "none");
  EXPECT_FALSE(tc.fold) << name << ": a fold at (" << tc.fold->position.transpose() << ")";
  EXPECT_LE(tc.error, 2 * 1e-2 * 4 * M_PI) << name;
  EXPECT_NEAR(tc.integral, expected, tc.error + 1e-9 * 4 * M_PI) << name;
  // ∫|K| dA ≥ |∫K dA|, with equality only where K keeps one sign (the sphere's).
  EXPECT_GE(tc.absolute, std::abs(tc.integral) * (1 - 1e-12)) << name;
  const nlohmann::ordered_json j = gauss_bonnet_json(e);
  EXPECT_EQ(j["euler_characteristic"], euler) << name;
  EXPECT_EQ(j["immersion"], true) << name;
  EXPECT_EQ(j["resolved"], true) << name;
  EXPECT_EQ(j["holds"], true) << name;
  EXPECT_TRUE(j["fold"].is_null()) << name;
  // The report's figure is embed()'s own quadrature (its budget), the one stored.
  ASSERT_TRUE(e.gauss_bonnet) << name;
  EXPECT_FALSE(e.gauss_bonnet->total.fold) << name;
  EXPECT_DOUBLE_EQ(j["total_curvature"].get<double>(), e.gauss_bonnet->total.integral) << name;
}

// A recorded fold, through the report (its budget of 8 cells per triangle keeps big meshes
// affordable): "immersion" false with the point. Fails the day the fit is an immersion.
void expect_known_fold(const char* name, const ComponentEmbedding& e, int euler) {
  const nlohmann::ordered_json j = gauss_bonnet_json(e);
  std::printf("[ figures  ] %s: %s\n", name, j.dump().c_str());
  ASSERT_FALSE(j.is_null()) << name;
  EXPECT_EQ(j["euler_characteristic"], euler) << name;
  ASSERT_TRUE(j["fold"].is_object()) << name << ": an immersion now: make it expect_gauss_bonnet";
  EXPECT_EQ(j["immersion"], false) << name;
  EXPECT_LT(j["fold"]["area_ratio"].get<double>(), kFoldAreaRatio) << name;
  EXPECT_EQ(j["holds"], false) << name;
}

TEST(TotalCurvature, SphereMapped) {
  const ComponentEmbedding e = embed_one(icosphere(3));
  expect_gauss_bonnet("icosphere 642 v", e, 2);
  // A convex surface: K > 0 everywhere, so ∫|K| dA = ∫K dA.
  const TotalCurvature tc = total_curvature(*e.surface, e.map);
  EXPECT_NEAR(tc.absolute, tc.integral, 1e-6 * tc.absolute);
}

TEST(TotalCurvature, TorusMapped) {
  expect_gauss_bonnet("torus 48 x 24", embed_one(torus_surface(3.0, 1.0, 48, 24).mesh), 0);
}

// Genus 2: eight (even charts, the plain fit).
TEST(TotalCurvature, CgalEight) {
  expect_gauss_bonnet("eight.off", embed_one(cgal("eight.off")), -2);
}

// A known gap (fails the day it closes): elk's fit (uneven charts, flat points) is not an
// immersion. Measured through the report: a fold at triangle 168 where the area element is
// 4.7e-4 of the median; ∫K dA / 4π −5.2 against 0, with an error bound of 138 (× 4π) from the
// cells around its folds (cgal_fit_test's 1.4% of elk's normals against the mesh's).
TEST(TotalCurvature, KnownGapElkFolds) {
  const ComponentEmbedding e = embed_one(cgal("elk.off"));
  ASSERT_TRUE(e.surface) << e.failure;
  expect_known_fold("elk.off", e, 0);
}

// A known gap (fails the day it closes): the genus-3 meshes' fits are not shown immersions.
// 3torus.off (refined twice) folds: ∫K dA / 4π −1.985 against −2, bound 0.44, the area element
// 3.9e-3 of the median at the fold (report budget: ∫K dA / 4π −1.50, bound 2.6). elephant.off
// (measured by the CLI, too slow for this suite: 29 s of fit) flips its normal where the area
// element is regular (0.73 of the median): ∫K dA / 4π −4.84, bound 1.8e3, "immersion": null;
// joint.off (genus 2) likewise (0.72).
TEST(TotalCurvature, KnownGapGenusThreeFolds) {
  const ComponentEmbedding e = embed_one(cgal("3torus.off"));
  ASSERT_TRUE(e.surface) << e.failure;
  expect_known_fold("3torus.off", e, -4);
  // The recorded fold is a real one: the normal flips (more than π/2) between samples 1/2^12
  // of a refined triangle's edge apart, where the area element is a few percent of the median
  // or less, at a point of the fitted surface; and the quadrature cannot converge across it.
  // The ladder is not tried on it (not a sphere): every weight of it folds (area ratios 3.7e-4
  // to 1.3e-3), which cost 13 s of refits.
  EXPECT_EQ(e.smoothness, 0) << "the stiffer refits are for spheres only: the caller's is kept";
  const TotalCurvature tc = total_curvature(*e.surface, fitted_map(e));
  ASSERT_TRUE(tc.fold) << "an immersion now: make KnownGapGenusThreeFolds a plain check";
  std::printf(
      "[ figures  ] 3torus.off: ∫K dA / 4π %.4f, error bound %.2e, fold at (%.4f, %.4f, %.4f), "
      "turn %.3f, area ratio %.2e\n",
      tc.integral / (4 * M_PI), tc.error / (4 * M_PI), tc.fold->position.x(), tc.fold->position.y(),
      tc.fold->position.z(), tc.fold->turn, tc.fold->area_ratio);
  EXPECT_GT(tc.fold->turn, M_PI / 2);
  EXPECT_LT(tc.fold->area_ratio, kFoldAreaRatio);
  const MeshPointChart p =
      mesh_point_chart(e.surface->atlas(), fitted_map(e), tc.fold->triangle, tc.fold->bary);
  EXPECT_LT((e.surface->point(p.chart, p.st).position - tc.fold->position).norm(),
            1e-12 * bounding_diagonal(cgal("3torus.off")));
  EXPECT_GT(tc.error, 1e-2 * 4 * M_PI);
  const nlohmann::ordered_json j = gauss_bonnet_json(e);
  EXPECT_EQ(j["immersion"], false);
  EXPECT_EQ(j["holds"], false);
  ASSERT_TRUE(j["fold"].is_object());
  EXPECT_GE(j["fold"]["triangle"].get<int>(), 0);
  EXPECT_LT(j["fold"]["triangle"].get<int>(), static_cast<int>(e.map.triangles.size()));
}

// The three tetrahedra of the embed tests, embedded through a refined copy (3 levels). The
// crude rule of coarse_embedding_test (K at 1024 cell centres per face times the flat cell's
// area) measured ∫K dA / 4π as −0.22, 1.58 and 2.77 on the CGAL ones; the cause was not the
// blend (its chart independence holds to 1e-14 on them) but (a) and (b): tet-shuffled's
// surface is an immersion with wrinkles too tight for fixed cells (∫|K| dA / 4π = 3.3), and
// the adaptive rule gives 1 to its bound; tetrahedron.off's and reference_tetrahedron.off's
// fits folded (E_s × E_t passes through 0: the area element at 4e-4 and 5e-3 of the median,
// K up to 2e10, the normal flipping between neighbouring samples): the 1e-5 thin-plate term
// (and the refined fallback's up to 1e-1) let the spline ring across the tetrahedron's edges,
// E_c's normal turning past π/2 from the mesh's in every chart. Both are now refitted stiffer
// (embed_unfolded): tetrahedron.off at 1e-2 (∫K dA / 4π 1.0025 within its report bound 3.7e-2,
// vertex error 0.114 → 0.087), reference_tetrahedron.off at 3e-2 (1.0000 within 9.8e-3, vertex
// error 0.099 → 0.101; every other weight of the ladder folds, area ratios 6e-4 to 2e-3).
TEST(TotalCurvature, TetrahedraImmersed) {
  PolygonMesh generated;
  generated.positions = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  for (const std::vector<int>& f :
       std::vector<std::vector<int>>{{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}})
    generated.add_face(f);
  expect_gauss_bonnet("generated tetrahedron", embed_one(generated), 2);
  expect_gauss_bonnet("tet-shuffled.off", embed_one(cgal("tet-shuffled.off")), 2);
  // Their rounded corners bend tightly: 64 cells per triangle leave a bound of up to
  // 3.7e-2 · 4π, so the check is made with a deeper budget.
  TotalCurvatureOptions deep;
  deep.max_cells_per_triangle = 256;
  deep.max_depth = 8;
  for (const auto& [name, smoothness] : std::vector<std::pair<std::string, double>>{
           {"tetrahedron.off", 1e-2}, {"reference_tetrahedron.off", 3e-2}}) {
    const ComponentEmbedding e = embed_one(cgal(name));
    expect_gauss_bonnet(name.c_str(), e, 2, deep);
    EXPECT_EQ(e.smoothness, smoothness) << name;
    // Judged, as every refined fit, against the limit surface's distance from the mesh
    // (0.38 to 0.43 of the diagonal on the tetrahedra; coarse_embedding_test).
    EXPECT_LE(e.vertex_error_max, 0.15) << name;
  }
}

// Coarse meshes with creases whose default fits folded (the report's "immersion": false) and
// that a stiffer thin-plate term makes immersions (embed_unfolded), with the trade in vertex
// error measured: cross_quad.off (38 quads) folded with area ratio 1.0e-2, ∫K dA / 4π 1.030
// (bound 1.66); at 3e-2 it is an immersion whose bound is not resolved (5.7e-2), at 1e-1 the
// theorem holds, vertex error 0.029 → 0.096. hedra.off folded
// (3.4e-4); at 1e-4 vertex error 7.2e-4 → 4.5e-3. beam.off folded (3.8e-3); at 1e-1 vertex
// error 5.3e-3 → 4.4e-2. Each within the accepted max(2 × the folded fit's, 0.1).
TEST(TotalCurvature, CoarseCreasesUnfoldedByAStifferFit) {
  for (const auto& [name, smoothness] : std::vector<std::pair<std::string, double>>{
           {"cross_quad.off", 1e-1}, {"hedra.off", 1e-4}, {"beam.off", 1e-1}}) {
    SCOPED_TRACE(name);
    const ComponentEmbedding e = embed_one(cgal(name));
    expect_gauss_bonnet(name.c_str(), e, 2);
    EXPECT_EQ(e.smoothness, smoothness);
    EXPECT_LE(e.vertex_error_max, kRefinedVertexErrorMax);
    EXPECT_FALSE(folds(e));
  }
}

// The refit only replaces a fold: a surface that is an immersion, or another method's, comes
// back unchanged (same surface object), and so does a folded one that is too large for it.
TEST(TotalCurvature, UnfoldLeavesOtherEmbeddingsAlone) {
  const PolygonMesh sphere = icosphere(2);
  MeshEmbedding m = embed(sphere);
  ASSERT_EQ(m.components.size(), 1u);
  ComponentEmbedding e = m.components[0];
  ASSERT_TRUE(e.surface && e.gauss_bonnet) << e.failure;
  EXPECT_FALSE(folds(e));
  const Embedding* before = e.surface.get();
  const ComponentMap map = e.map;
  ComponentEmbedding same = embed_unfolded(sphere, map, e, {});
  EXPECT_EQ(same.surface.get(), before);
  EXPECT_EQ(same.smoothness, 0);
  // A fold recorded by hand: the rbf method is never refitted, nor a map above the size limit.
  Fold fold;
  fold.area_ratio = kFoldAreaRatio / 2;
  e.gauss_bonnet->total.fold = fold;
  ASSERT_TRUE(folds(e));
  EmbedOptions rbf;
  rbf.method = EmbedMethod::rbf;
  EXPECT_EQ(embed_unfolded(sphere, map, e, rbf).surface.get(), before);
  ASSERT_GT(map.triangles.size(), static_cast<std::size_t>(kUnfoldMaxTriangles));
  EXPECT_EQ(embed_unfolded(sphere, map, e, {}).surface.get(), before);
  // A regular flip (area element above kFoldAreaRatio) is no fold of this kind.
  e.gauss_bonnet->total.fold->area_ratio = 2 * kFoldAreaRatio;
  EXPECT_FALSE(folds(e));
  // Nor is a map other than a sphere's refitted, however small: a 64-triangle torus with a
  // fold recorded by hand comes back as it is, while its stiffer fit (1e-4, tried directly)
  // would hold, so the ladder would have replaced it.
  const PolygonMesh torus = torus_surface(3.0, 1.0, 8, 4).mesh;
  MeshEmbedding t = embed(torus);
  ASSERT_EQ(t.components.size(), 1u);
  ComponentEmbedding folded_torus = t.components[0];
  ASSERT_TRUE(folded_torus.surface && folded_torus.gauss_bonnet) << folded_torus.failure;
  ASSERT_LE(folded_torus.map.triangles.size(), static_cast<std::size_t>(kUnfoldMaxTriangles));
  EmbedOptions stiffer;
  stiffer.spline.smoothness = kUnfoldSmoothness[0];
  const ComponentEmbedding refit = embed(torus, stiffer).components.at(0);
  ASSERT_TRUE(refit.gauss_bonnet);
  EXPECT_TRUE(gauss_bonnet_holds(*refit.gauss_bonnet));
  EXPECT_LE(
      refit.vertex_error_max,
      std::max(kUnfoldVertexErrorGrowth * folded_torus.vertex_error_max, kRefinedVertexErrorMax));
  folded_torus.gauss_bonnet->total.fold = fold;
  ASSERT_TRUE(folds(folded_torus));
  const Embedding* torus_before = folded_torus.surface.get();
  const ComponentEmbedding kept = embed_unfolded(torus, folded_torus.map, folded_torus, {});
  EXPECT_EQ(kept.surface.get(), torus_before);
  EXPECT_EQ(kept.smoothness, 0);
}

// EmbedOptions::unfold off keeps the first fit: tetrahedron.off folds as fitted (the ladder
// unfolds it at 1e-2 by default, TetrahedraImmersed).
TEST(TotalCurvature, UnfoldOffKeepsTheFoldedFit) {
  EmbedOptions plain;
  plain.unfold = false;
  const ComponentEmbedding e = embed(cgal("tetrahedron.off"), plain).components.at(0);
  EXPECT_TRUE(folds(e));
  EXPECT_EQ(e.smoothness, 0);
}

// Surfaces with boundary have no Gauss–Bonnet figure of this kind (their boundary's geodesic
// curvature enters): the report's field is null.
TEST(TotalCurvature, NullForBoundaries) {
  const ComponentEmbedding e = embed_one(cylinder_surface(1.0, 1.0, 32, 8).mesh);
  ASSERT_TRUE(e.surface) << e.failure;
  EXPECT_EQ(closed_euler_characteristic(e.map), std::nullopt);
  EXPECT_TRUE(gauss_bonnet_json(e).is_null());
  ComponentMap capped = e.map;
  capped.manifold = ManifoldKind::sphere;
  capped.holes_capped = 2;
  EXPECT_EQ(closed_euler_characteristic(capped), std::nullopt);
}

TEST(TotalCurvature, RejectsBadOptions) {
  const ComponentEmbedding e = embed_one(icosphere(1));
  ASSERT_TRUE(e.surface) << e.failure;
  const auto expect_refused = [&](TotalCurvatureOptions o, const char* what) {
    try {
      total_curvature(*e.surface, e.map, o);
      ADD_FAILURE() << "accepted " << what;
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(what), std::string::npos) << error.what();
    }
  };
  TotalCurvatureOptions o;
  o.tolerance = 0;
  expect_refused(o, "tolerance");
  o = {};
  o.tolerance = NAN;
  expect_refused(o, "tolerance");
  o = {};
  o.max_turn = -1;
  expect_refused(o, "max_turn");
  o = {};
  o.max_depth = 13;
  expect_refused(o, "max_depth");
  o = {};
  o.max_depth = -1;
  expect_refused(o, "max_depth");
  o = {};
  o.max_cells_per_triangle = 0;
  expect_refused(o, "max_cells_per_triangle");
}

// Finer tolerances move the figure by less than the coarser bound (the bound is honest).
TEST(TotalCurvature, BoundCoversAFinerQuadrature) {
  const ComponentEmbedding e = embed_one(cgal("eight.off"));
  ASSERT_TRUE(e.surface) << e.failure;
  const TotalCurvature coarse = total_curvature(*e.surface, e.map);
  TotalCurvatureOptions o;
  o.tolerance = 1e-3;
  o.max_depth = 7;
  const TotalCurvature fine = total_curvature(*e.surface, e.map, o);
  std::printf("[ figures  ] eight.off: ∫K dA / 4π %.7f (bound %.1e), finer %.7f (bound %.1e)\n",
              coarse.integral / (4 * M_PI), coarse.error / (4 * M_PI), fine.integral / (4 * M_PI),
              fine.error / (4 * M_PI));
  EXPECT_LT(fine.error, coarse.error);
  EXPECT_LE(std::abs(fine.integral - coarse.integral), coarse.error + fine.error);
  EXPECT_NEAR(fine.integral, -4 * M_PI, fine.error + 1e-9 * 4 * M_PI);
}

}  // namespace
}  // namespace manifold_uv::testing

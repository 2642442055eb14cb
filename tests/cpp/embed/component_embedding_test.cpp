// embed() on whole meshes: outward normals, the vertex errors of each method, rbf-exact's
// interpolation and refusal, flat input staying flat, and the input checks.
#include "embed_test_support.h"
#include "manifold_uv/error.h"

namespace manifold_uv::testing {
namespace {

TEST(Embed, NormalsFollowTheWinding) {
  const AnalyticSurface s = torus_surface(3.0, 1.0, 48, 24);
  PolygonMesh inward = s.mesh;
  for (int f = 0; f < inward.face_count(); ++f)
    std::reverse(inward.corner_vertex.begin() + inward.face_start[f], inward.corner_vertex.begin() + inward.face_start[f + 1]);
  for (bool flip : {false, true}) {
    const ComponentEmbedding e = embed_with(flip ? inward : s.mesh, EmbedMethod::spline).components.at(0);
    ASSERT_TRUE(e.surface);
    const double sign = flip ? -1 : 1;
    for (int t = 0; t < static_cast<int>(e.map.triangles.size()); t += 5) {
      const SurfacePoint p = e.evaluate(t, {0.2, 0.3, 0.5});
      const Eigen::Vector3d ring = 3.0 * Eigen::Vector3d(p.position.x(), p.position.y(), 0).normalized();
      EXPECT_GT(sign * p.normal.dot((p.position - ring).normalized()), 0.95);
      EXPECT_NEAR(sign * p.mean, s.curvature(p.position).mean, 0.05);
    }
  }
}

TEST(Embed, RbfExactInterpolatesTheVertices) {
  const AnalyticSurface s = sphere_surface(1.0, 3);  // 642 vertices, within the dense limit
  const ComponentEmbedding e = embed_with(s.mesh, EmbedMethod::rbf_exact).components.at(0);
  ASSERT_TRUE(e.surface) << e.failure;
  EXPECT_LT(e.vertex_error_max, 1e-6);
  EXPECT_LE(e.vertex_error_rms, e.vertex_error_max);
  const Accuracy a = measure(e, s);
  print("sphere 642 (mapped)", "rbf-exact", a, e);
  EXPECT_LT(a.area_error, 0.05);
}

TEST(Embed, RbfVariantsOnTheIdealSphere) {
  // Both RBF variants' curvature errors (the paper's ripples) beside the spline's, on a sphere
  // of 642 vertices with the ideal map; the reduced variant keeps 100 of about 250 vertices
  // per chart as centres.
  const AnalyticSurface s = sphere_surface(1.0, 3);
  for (EmbedMethod method : {EmbedMethod::rbf_exact, EmbedMethod::rbf, EmbedMethod::spline}) {
    EmbedOptions o;
    o.method = method;
    o.rbf_centres = 100;
    const ComponentEmbedding e = embed_component(s.mesh, ideal_map(s.mesh, ManifoldKind::sphere, sphere_canonical), o);
    ASSERT_TRUE(e.surface);
    const Accuracy a = measure(e, s);
    print("sphere 642 (ideal map)", to_string(method).c_str(), a, e);
    EXPECT_LT(a.area_error, 1e-2);
    EXPECT_LT(a.mean_rms, 0.05);
    if (method == EmbedMethod::rbf_exact) EXPECT_LT(e.vertex_error_max, 1e-6);
    if (method == EmbedMethod::rbf) EXPECT_LT(e.vertex_error_max, 1e-3);
  }
}

TEST(Embed, RbfExactRefusesLargeCharts) {
  // 10242 vertices: every sphere chart holds more than kRbfExactMaxCentres.
  try {
    embed_with(icosphere(5), EmbedMethod::rbf_exact);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 3000"), std::string::npos) << e.what();
  }
}

TEST(Embed, FlatSquareStaysFlat) {
  const PolygonMesh grid = quad_grid(12, 12, false, false);
  const ComponentEmbedding e = embed_with(grid, EmbedMethod::spline).components.at(0);
  ASSERT_TRUE(e.surface);
  EXPECT_EQ(e.map.manifold, ManifoldKind::plane);
  EXPECT_NEAR(e.area, 1.0, 1e-9);
  for (int t = 0; t < static_cast<int>(e.map.triangles.size()); t += 7) {
    const SurfacePoint p = e.evaluate(t, {0.3, 0.3, 0.4});
    EXPECT_NEAR(std::abs(p.normal.z()), 1.0, 1e-9);
    EXPECT_NEAR(p.gaussian, 0.0, 1e-7);
    EXPECT_NEAR(p.mean, 0.0, 1e-7);
  }
}

TEST(Embed, InputChecks) {
  EXPECT_THROW(embed_method_from_string("nurbs"), InputError);
  EXPECT_EQ(embed_method_from_string("rbf-exact"), EmbedMethod::rbf_exact);
  const ComponentEmbedding e = embed_with(icosphere(2), EmbedMethod::spline).components.at(0);
  ASSERT_TRUE(e.surface);
  const int T = static_cast<int>(e.map.triangles.size());
  EXPECT_THROW(e.evaluate(T, {1, 0, 0}), InputError);
  EXPECT_THROW(e.evaluate(-1, {1, 0, 0}), InputError);
  EXPECT_THROW(e.evaluate(0, {NAN, 0, 0}), InputError);
  EXPECT_THROW(e.surface->point(0, {2.0, 2.0}), InputError);
  EXPECT_THROW(e.surface->point(17, {0.5, 0.5}), InputError);
  std::vector<std::unique_ptr<ChartEmbedding>> two(2);
  EXPECT_THROW(Embedding(make_atlas(ManifoldKind::sphere), std::move(two), 1), InputError);
  ComponentEmbedding none;
  none.map = e.map;
  none.failure = "the map is not bijective";
  EXPECT_THROW(none.evaluate(0, {1, 0, 0}), InputError);
}

}  // namespace
}  // namespace manifold_uv::testing

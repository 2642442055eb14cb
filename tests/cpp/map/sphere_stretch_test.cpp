#include "manifold_uv/map/sphere_stretch.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <ctime>

#include "../generated_meshes.h"
#include "manifold_uv/error.h"
#include "manifold_uv/map/convex_sphere_map.h"
#include "manifold_uv/map/symmetric_weights.h"
#include "manifold_uv/topology/topology.h"
#include "map_test_support.h"

namespace manifold_uv {
namespace {

struct Closed {
  PolygonMesh mesh;
  HalfedgeMesh he;
  std::vector<std::array<int, 3>> triangles;
};

Closed closed_surface(PolygonMesh mesh) {
  const Topology topo = analyze(mesh);
  HalfedgeMesh he(mesh, topo.flipped);
  std::vector<std::array<int, 3>> triangles(he.face_count());
  for (int f = 0; f < he.face_count(); ++f) {
    const int h = he.face_halfedge(f);
    triangles[f] = {he.tail(h), he.head(h), he.head(he.next(h))};
  }
  return {std::move(mesh), std::move(he), std::move(triangles)};
}

// A mesh whose vertices lie on the unit sphere, mapped to themselves, is stretched nowhere;
// scaled by 2 it is stretched by 2 everywhere, which the area normalisation takes out.
TEST(SphereStretch, AnalyticValuesOnAnIcosphere) {
  const Closed c = closed_surface(testing::icosphere(3));
  std::vector<Eigen::Vector3d> sphere = c.mesh.positions;
  for (auto& p : sphere) p.normalize();
  std::vector<Eigen::Vector3d> twice = sphere;
  for (auto& p : twice) p *= 2;
  for (double s : sphere_vertex_stretch(c.triangles, sphere, sphere)) EXPECT_NEAR(s, 1, 1e-12);
  for (double s : sphere_vertex_stretch(c.triangles, twice, sphere)) EXPECT_NEAR(s, 2, 1e-12);
  EXPECT_NEAR(sphere_stretch_l2(c.triangles, sphere, sphere), 1, 1e-12);
  EXPECT_NEAR(sphere_stretch_l2(c.triangles, twice, sphere), 1, 1e-12);
  EXPECT_TRUE(sphere_map_valid(c.triangles, sphere));
}

// The identity map has the least stretch there is (1), so no round can be kept and the map
// is left exactly as it was.
TEST(SphereStretch, LeavesAnUnstretchedMapAlone) {
  const Closed c = closed_surface(testing::icosphere(2));
  std::vector<Eigen::Vector3d> sphere = c.mesh.positions;
  for (auto& p : sphere) p.normalize();
  const std::vector<Eigen::Vector3d> before = sphere, positions = sphere;
  const SphereStretchStats st = minimise_sphere_stretch(
      c.he, positions, symmetric_mean_value_weights(c.he, positions), 0, {}, sphere);
  EXPECT_EQ(st.kept, 0);
  EXPECT_GT(st.rounds, 0);
  EXPECT_EQ(sphere, before);
  EXPECT_NEAR(st.stretch_after, 1, 1e-12);
}

TEST(SphereStretch, ValidityCatchesMirrorsAndFolds) {
  const Closed c = closed_surface(testing::icosphere(2));
  std::vector<Eigen::Vector3d> sphere = c.mesh.positions;
  for (auto& p : sphere) p.normalize();
  std::vector<Eigen::Vector3d> mirrored = sphere;
  for (auto& p : mirrored) p.x() = -p.x();
  EXPECT_FALSE(sphere_map_valid(c.triangles, mirrored));
  // One vertex pushed to the far side of the sphere: its star folds.
  std::vector<Eigen::Vector3d> folded = sphere;
  folded[0] = -folded[0];
  EXPECT_FALSE(sphere_map_valid(c.triangles, folded));
}

// CGAL's cow (legs, horns, tail) and camel (long legs and neck): the convex construction
// crushes them (L2 stretch 7.7e5 and 1.1e7 measured); the reweighting rounds open them up
// by more than 1000 times, and the map stays a bijection.
TEST(SphereStretch, OpensCrushedProtrusionsOnCgalMeshes) {
  const std::string dir = testing::cgal_meshes_dir();
  ASSERT_FALSE(dir.empty()) << "tests/cgal_data.py found no CGAL meshes";
  for (const char* name : {"cow.off", "camel.off"}) {
    SCOPED_TRACE(name);
    const Closed c = closed_surface(testing::read_off_for_tests(dir + "/" + name));
    const std::vector<double> w = symmetric_mean_value_weights(c.he, c.mesh.positions);
    const SphereMapResult convex = convex_sphere_map(c.he, w);
    std::vector<Eigen::Vector3d> sphere = convex.position;
    ASSERT_TRUE(sphere_map_valid(c.triangles, sphere));
    const std::clock_t t0 = std::clock();
    const SphereStretchStats st =
        minimise_sphere_stretch(c.he, c.mesh.positions, w, convex.outer_face, {}, sphere);
    const double seconds = double(std::clock() - t0) / CLOCKS_PER_SEC;  // CPU, not wall
    std::printf("%s: %d faces, L2 stretch %.4g -> %.4g in %d rounds (%d kept), %.2f s CPU\n", name,
                c.he.face_count(), st.stretch_before, st.stretch_after, st.rounds, st.kept,
                seconds);
    EXPECT_NEAR(st.stretch_before,
                sphere_stretch_l2(c.triangles, c.mesh.positions, convex.position),
                1e-9 * st.stretch_before);
    EXPECT_NEAR(st.stretch_after, sphere_stretch_l2(c.triangles, c.mesh.positions, sphere),
                1e-9 * st.stretch_after);
    EXPECT_LT(st.stretch_after * 1000, st.stretch_before);
    EXPECT_GE(st.kept, 2);
    EXPECT_TRUE(sphere_map_valid(c.triangles, sphere));
    for (const auto& p : sphere) EXPECT_NEAR(p.norm(), 1, 1e-12);
  }
}

TEST(SphereStretch, BadInputIsRefused) {
  const Closed c = closed_surface(testing::icosphere(1));
  std::vector<Eigen::Vector3d> sphere = c.mesh.positions;
  for (auto& p : sphere) p.normalize();
  const std::vector<double> w = symmetric_mean_value_weights(c.he, sphere);
  auto refuses = [&](std::vector<Eigen::Vector3d> positions, std::vector<double> weights, int outer,
                     SphereStretchOptions o, const char* message) {
    std::vector<Eigen::Vector3d> s = sphere;
    try {
      minimise_sphere_stretch(c.he, positions, weights, outer, o, s);
      ADD_FAILURE() << "accepted: " << message;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  refuses({sphere.begin(), sphere.end() - 1}, w, 0, {}, "one position and one sphere point");
  refuses(sphere, {w.begin(), w.end() - 1}, 0, {}, "one weight per halfedge");
  refuses(sphere, w, c.he.face_count(), {}, "outer face");
  refuses(sphere, w, -1, {}, "outer face");
  std::vector<double> lopsided = w;
  lopsided[5] *= 2;
  const std::string first =
      "positive symmetric weights, halfedge " + std::to_string(std::min(5, c.he.twin(5))) + " ";
  refuses(sphere, lopsided, 0, {}, first.c_str());
  std::vector<double> negative = w;
  negative[7] = negative[c.he.twin(7)] = -1;
  refuses(sphere, negative, 0, {}, "positive symmetric weights");
  SphereStretchOptions o;
  o.exponent = 0;
  refuses(sphere, w, 0, o, "exponent > 0");
  o = {};
  o.rounds = -1;
  refuses(sphere, w, 0, o, "rounds, retries and smoothing >= 0");
  o = {};
  o.clamp = 1;
  refuses(sphere, w, 0, o, "clamp > 1");
  EXPECT_THROW(sphere_vertex_stretch({{0, 1, 99}}, sphere, sphere), InputError);
  EXPECT_THROW(sphere_stretch_l2(c.triangles, sphere, {sphere.begin(), sphere.end() - 2}),
               InputError);
  // A mesh with boundary: one face of the icosphere removed.
  PolygonMesh open = testing::icosphere(1);
  open.corner_vertex.resize(open.corner_vertex.size() - 3);
  open.face_start.pop_back();
  const Closed d = closed_surface(open);
  std::vector<Eigen::Vector3d> s = d.mesh.positions;
  EXPECT_THROW(minimise_sphere_stretch(d.he, s, symmetric_mean_value_weights(d.he, s), 0, {}, s),
               InputError);
}

}  // namespace
}  // namespace manifold_uv

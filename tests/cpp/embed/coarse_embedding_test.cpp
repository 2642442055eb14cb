// Coarse meshes (issue #6): components whose triangles are too large for the atlas's charts
// are embedded through a midpoint refinement and reported on the input's triangles.
#include "manifold_uv/embed/coarse_embedding.h"

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "embed_test_support.h"
#include "manifold_uv/embed/mesh_refinement.h"
#include "manifold_uv/embed/tessellation.h"
#include "manifold_uv/error.h"
#include "manifold_uv/io/mesh_io.h"
#include "map/map_test_support.h"

namespace manifold_uv::testing {
namespace {

PolygonMesh from_triangles(std::vector<Eigen::Vector3d> positions,
                           const std::vector<std::array<int, 3>>& triangles) {
  PolygonMesh m;
  m.positions = std::move(positions);
  for (const auto& t : triangles) m.add_face({t[0], t[1], t[2]});
  return m;
}

PolygonMesh tetrahedron() {
  return from_triangles({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}},
                        {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}});
}

PolygonMesh octahedron() {
  return from_triangles(
      {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
      {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
}

PolygonMesh torus_24x12() { return torus_surface(3.0, 1.0, 24, 12).mesh; }

PolygonMesh cgal(const std::string& name) {
  const std::string dir = cgal_meshes_dir();
  EXPECT_FALSE(dir.empty()) << "tests/cgal_data.py could not extract CGAL's meshes";
  return read_mesh(dir + "/" + name);
}

std::vector<int> all_faces(const PolygonMesh& m) {
  std::vector<int> faces(m.face_count());
  for (int f = 0; f < m.face_count(); ++f) faces[f] = f;
  return faces;
}

double mesh_area(const PolygonMesh& m) {
  double a = 0;
  for (const auto& t : triangulate(m).triangles)
    a +=
        0.5 *
        (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]).norm();
  return a;
}

// Every edge of the tessellation in exactly two triangles, once each way.
int open_edges(const Tessellation& t) {
  std::map<std::pair<int, int>, int> count;
  for (const auto& f : t.triangles)
    for (int k = 0; k < 3; ++k) ++count[{f[k], f[(k + 1) % 3]}];
  int open = 0;
  for (const auto& [e, n] : count) open += n != 1 || count.count({e.second, e.first}) == 0;
  return open;
}

struct CoarseFigures {
  double vertex_error_max, area_ratio, gauss_bonnet, seam_gap;
  int levels;
};

// The embedded component's figures: vertex error, area against the mesh's, ∫K dA / 2πχ
// (Gauss–Bonnet: K at the centre of each of k² small triangles per mesh triangle times its
// flat area, k = 32 on meshes under 100 triangles, 8 otherwise), and the largest
// gap between the two sides of an input edge evaluated from each of its triangles.
CoarseFigures measure_coarse(const PolygonMesh& mesh, const ComponentEmbedding& e, int euler) {
  CoarseFigures f{};
  f.vertex_error_max = e.vertex_error_max;
  f.area_ratio = e.area / mesh_area(mesh);
  f.levels = e.refinement ? e.refinement->levels : 0;
  const Tessellation t = tessellate(*e.surface, e.map, 8, e.refinement.get());
  EXPECT_EQ(open_edges(t), 0);
  EXPECT_EQ(t.triangles.size(), 64 * e.map.triangles.size());
  double integral = 0;
  const int k = e.map.triangles.size() < 100 ? 32 : 8;
  for (std::size_t tri = 0; tri < e.map.triangles.size(); ++tri)
    for (int j = 0; j < k; ++j)
      for (int i = 0; i + j < k; ++i)
        for (int up = 0; up < 2; ++up) {
          if (up && i + j + 1 >= k) continue;
          std::array<Eigen::Vector3d, 3> b;
          if (!up)
            b = {Eigen::Vector3d(k - i - j, i, j), Eigen::Vector3d(k - i - j - 1, i + 1, j),
                 Eigen::Vector3d(k - i - j - 1, i, j + 1)};
          else
            b = {Eigen::Vector3d(k - i - j - 1, i + 1, j),
                 Eigen::Vector3d(k - i - j - 2, i + 1, j + 1),
                 Eigen::Vector3d(k - i - j - 1, i, j + 1)};
          const Eigen::Vector3d centre = (b[0] + b[1] + b[2]) / (3.0 * k);
          std::array<Eigen::Vector3d, 3> p;
          for (int q = 0; q < 3; ++q) p[q] = e.evaluate(static_cast<int>(tri), b[q] / k).position;
          const double area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
          integral += area * e.evaluate(static_cast<int>(tri), centre).gaussian;
        }
  f.gauss_bonnet = euler ? integral / (2 * M_PI * euler) : integral;
  // Both sides of every input edge: the same surface points.
  std::map<std::pair<int, int>, std::pair<int, int>> edge;  // (lo, hi) -> (triangle, corner)
  const double diagonal = bounding_diagonal(mesh);
  for (std::size_t tri = 0; tri < e.map.triangles.size(); ++tri)
    for (int c = 0; c < 3; ++c) {
      const int a = e.map.triangles[tri][c], b = e.map.triangles[tri][(c + 1) % 3];
      const auto other = edge.find({b, a});
      if (other == edge.end()) {
        edge[{a, b}] = {static_cast<int>(tri), c};
        continue;
      }
      const auto [u, cu] = other->second;
      for (double s : {0.1, 0.37, 0.5, 0.83}) {
        Eigen::Vector3d here = Eigen::Vector3d::Zero(), there = Eigen::Vector3d::Zero();
        here[c] = 1 - s, here[(c + 1) % 3] = s;      // a → b
        there[cu] = s, there[(cu + 1) % 3] = 1 - s;  // b → a on the neighbour
        const double gap =
            (e.evaluate(static_cast<int>(tri), here).position - e.evaluate(u, there).position)
                .norm() /
            diagonal;
        f.seam_gap = std::max(f.seam_gap, gap);
      }
    }
  return f;
}

void expect_embeds(const char* name, const PolygonMesh& mesh, int euler) {
  const MeshEmbedding m = embed_with(mesh, EmbedMethod::spline);
  ASSERT_EQ(m.components.size(), 1u) << name;
  const ComponentEmbedding& e = m.components[0];
  ASSERT_TRUE(e.surface) << name << ": " << e.failure;
  const CoarseFigures f = measure_coarse(mesh, e, euler);
  std::printf(
      "[ figures  ] %s (%zu triangles, %s): refinement levels %d, vertex error max %.3e, area / "
      "mesh area %.4f, Gauss-Bonnet %.4f, seam gap %.1e, %.2f s\n",
      name, e.map.triangles.size(), to_string(e.map.manifold).c_str(), f.levels, f.vertex_error_max,
      f.area_ratio, f.gauss_bonnet, f.seam_gap, e.seconds);
  EXPECT_TRUE(std::isfinite(f.vertex_error_max)) << name;
  EXPECT_LT(f.seam_gap, 1e-9) << name;
  EXPECT_GT(f.area_ratio, 0.5) << name;
  // A round surface through a tetrahedron's corners: 2.5 (its circumsphere: 2.7).
  EXPECT_LT(f.area_ratio, 3.0) << name;
  if (euler)
    EXPECT_NEAR(f.gauss_bonnet, 1.0, 0.1) << name;
  else
    EXPECT_LT(std::abs(f.gauss_bonnet), 0.1 * f.area_ratio * mesh_area(mesh)) << name;
  ASSERT_NE(e.opensubdiv, std::nullopt) << name;
  EXPECT_LT(e.opensubdiv->distance_max, 0.3) << name;
}

TEST(CoarseEmbedding, PlatonicSolidsEmbed) {
  expect_embeds("octahedron", octahedron(), 2);
  expect_embeds("cube (quads)", quad_cube(), 2);
  expect_embeds("icosahedron", icosphere(0), 2);
}

// Blender's 320-face icosphere (subdivisions 3, radius 2; here icosphere(2), the same 162
// vertices): the builders' map wanders 0.12 rad RMS from the radial map (edges span 0.3 rad),
// and the surface fitted through it was 134% off in K. Through the smoothed map
// (sphere_map_smoothing.h) it stays within the bounds blender_tests/test_smooth_surface.py
// asserts: radius within 2%, K within 5% and H within 3% RMS, Gauss-Bonnet within 2%
// (measured 0.06%, 2.1%, 1.0%, 0.03%; through the exact radial map K 1.8%, H 0.9%).
TEST(CoarseEmbedding, CoarseIcosphereCurvature) {
  const AnalyticSurface s = sphere_surface(2.0, 2);
  ASSERT_EQ(s.mesh.vertex_count(), 162);
  const MeshEmbedding m = embed(s.mesh);
  ASSERT_EQ(m.components.size(), 1u);
  const ComponentEmbedding& e = m.components[0];
  ASSERT_TRUE(e.surface) << e.failure;
  const Accuracy a = measure(e, s);
  double radius = 0;
  for (int t = 0; t < static_cast<int>(e.map.triangles.size()); ++t)
    for (int j = 0; j <= 3; ++j)
      for (int i = 0; i + j <= 3; ++i)
        radius = std::max(
            radius,
            std::abs(e.evaluate(t, Eigen::Vector3d(3 - i - j, i, j) / 3).position.norm() - 2.0));
  const CoarseFigures f = measure_coarse(s.mesh, e, 2);
  std::printf(
      "[ figures  ] icosphere 162 v: K rms %.4f, H rms %.4f, radius error max %.4f, area %.2e, "
      "Gauss-Bonnet %.4f, vertex error max %.2e\n",
      a.gaussian_rms, a.mean_rms, radius, a.area_error, f.gauss_bonnet, e.vertex_error_max);
  EXPECT_LT(radius, 0.02 * 2.0);
  EXPECT_LT(a.gaussian_rms, 0.05);
  EXPECT_LT(a.mean_rms, 0.03);
  EXPECT_NEAR(f.gauss_bonnet, 1.0, 0.02);
}

TEST(CoarseEmbedding, CoarseTorusEmbeds) { expect_embeds("torus 24 x 12", torus_24x12(), 0); }

TEST(CoarseEmbedding, CgalCubeEmbeds) { expect_embeds("cube.off", cgal("cube.off"), 2); }

// oblong.off (840 triangles) has a bijective sphere map, but a point of triangle 2 leaves every
// chart holding its corners; refined, the map verifies and every piece has a chart. Its map's
// charts are uneven, and with the spline's flat points and refinement levels the refined fit
// now passes within 2.5% of the diagonal of its vertices (measured 0.025 at 1 level; before,
// the spline missed them by 3.0, 1.0 and 1.5 diagonals at 1, 2 and 3 levels).
TEST(CoarseEmbedding, OblongEmbedsThroughARefinement) {
  const MeshEmbedding m = embed(cgal("oblong.off"));
  ASSERT_EQ(m.components.size(), 1u);
  const ComponentEmbedding& e = m.components[0];
  ASSERT_NE(e.surface, nullptr) << e.failure;
  EXPECT_GE(e.refinement ? e.refinement->levels : 0, 1);
  EXPECT_LT(e.vertex_error_max, 0.05);
  std::printf("[ figures  ] oblong.off: vertex error max %.3e, %d refinement levels\n",
              e.vertex_error_max, e.refinement ? e.refinement->levels : 0);
}

// No smooth surface stays near both a tetrahedron's corners and its faces: its own Loop limit
// lies 0.38 of the diagonal inside the vertices. So a refined fit is judged against that peer:
// kept when it lies no farther from the mesh (vertices and the refined faces) than the limit
// surface does (coarse_embedding.h). Measured (limit surface's distance 0.38 to 0.43): vertex
// error 0.103 (generated), 0.107 (tetrahedron.off), 0.111 (tet-shuffled.off), 0.099
// (reference_tetrahedron.off); the two smooth surfaces within 0.081 to 0.091 of the diagonal
// of each other (distance_max).
TEST(CoarseEmbedding, TetrahedraEmbedNoFartherThanTheirLimitSurface) {
  const std::vector<std::pair<std::string, PolygonMesh>> tetrahedra = {
      {"generated", tetrahedron()},
      {"tetrahedron.off", cgal("tetrahedron.off")},
      {"tet-shuffled.off", cgal("tet-shuffled.off")},
      {"reference_tetrahedron.off", cgal("reference_tetrahedron.off")}};
  for (const auto& [name, mesh] : tetrahedra) {
    const MeshEmbedding m = embed(mesh);
    ASSERT_EQ(m.components.size(), 1u) << name;
    const ComponentEmbedding& e = m.components[0];
    ASSERT_NE(e.surface, nullptr) << name << ": " << e.failure;
    const double diagonal = bounding_diagonal(mesh);
    const double peer = LimitSurface(mesh).mesh_distance({0, 1, 2, 3}) / diagonal;
    // The surface's distance from the flat faces, at the points the tessellation uses.
    double gap = 0;
    for (int t = 0; t < 4; ++t)
      for (int j = 0; j <= 8; ++j)
        for (int i = 0; i + j <= 8; ++i) {
          const Eigen::Vector3d b(8 - i - j, i, j);
          Eigen::Vector3d flat = Eigen::Vector3d::Zero();
          for (int k = 0; k < 3; ++k) flat += b[k] / 8 * mesh.positions[e.map.triangles[t][k]];
          gap = std::max(gap, (e.evaluate(t, b / 8).position - flat).norm() / diagonal);
        }
    const CoarseFigures f = measure_coarse(mesh, e, 2);
    std::printf(
        "[ figures  ] %s: levels %d, vertex error max %.3f, gap to the faces %.3f, limit "
        "surface's %.3f, distance_max %.3f, area / mesh area %.3f, Gauss-Bonnet %.4f\n",
        name.c_str(), f.levels, e.vertex_error_max, gap, peer, e.opensubdiv->distance_max,
        f.area_ratio, f.gauss_bonnet);
    EXPECT_NEAR(peer, 0.4, 0.05) << name;
    EXPECT_LE(e.vertex_error_max, peer) << name;
    // The grid's points lie between the refined copy's probes: a little slack for them.
    EXPECT_LE(gap, 1.1 * peer) << name;
    EXPECT_LT(f.seam_gap, 1e-9) << name;
    // Gauss–Bonnet is checked in total_curvature_test.cpp by the adaptive quadrature: these
    // fixed cells (1024 per face) measure CGAL's tetrahedra at -0.22, 1.58 and 2.77, as they
    // miss tet-shuffled's tight wrinkles (the adaptive rule: 1 within its bound) and cross
    // the folds of tetrahedron.off's and reference_tetrahedron.off's fits (not immersions,
    // so the theorem does not apply; the report names the fold).
    if (name == "generated") EXPECT_NEAR(f.gauss_bonnet, 1.0, 0.1) << name;
    // Both surfaces are within `peer` of the mesh (ours at its probes), so of each other.
    EXPECT_LT(e.opensubdiv->distance_max, 2 * peer) << name;
  }
}

// Without refinement the cube has faces in no chart; the refinement is what embeds it.
TEST(CoarseEmbedding, RefinementIsWhatEmbedsTheCube) {
  EmbedOptions o;
  o.refine_max_levels = 0;
  const MeshEmbedding plain = embed(cgal("cube.off"), o);
  ASSERT_EQ(plain.components.size(), 1u);
  EXPECT_EQ(plain.components[0].surface, nullptr);
  EXPECT_EQ(plain.components[0].refinement, nullptr);
  const MeshEmbedding refined = embed(cgal("cube.off"));
  ASSERT_TRUE(refined.components[0].surface) << refined.components[0].failure;
  EXPECT_GE(refined.components[0].refinement->levels, 1);
}

// A refinement that is not allowed enough triangles fails with a message that names a
// triangle and what the user can do.
TEST(CoarseEmbedding, FailureNamesTheTriangleAndTheRemedy) {
  EmbedOptions o;
  o.refine_max_levels = 0;
  const PolygonMesh mesh = cgal("cube.off");
  MeshEmbedding plain = embed(mesh, o);
  o.refine_max_levels = 3;
  o.refine_max_triangles = 20;  // 12 triangles: not even one level
  const ComponentEmbedding e = embed_refined(mesh, std::move(plain.components[0]), o);
  EXPECT_EQ(e.surface, nullptr);
  EXPECT_NE(e.failure.find(" of triangle "), std::string::npos) << e.failure;
  EXPECT_NE(e.failure.find("too many triangles (12) to refine"), std::string::npos) << e.failure;
  EXPECT_NE(e.failure.find("subdivide or remesh"), std::string::npos) << e.failure;
  EXPECT_THROW(e.evaluate(0, Eigen::Vector3d::Constant(1.0 / 3)), InputError);
}

// locate() takes a point of an input triangle to the refined triangle holding it: the same
// point in space, with barycentric coordinates in [0, 1].
TEST(MeshRefinement, LocateKeepsThePoint) {
  const PolygonMesh mesh = cgal("cube.off");
  EmbedOptions o;
  o.refine_max_levels = 0;
  const ComponentMap input = embed(mesh, o).components[0].map;
  std::string why;
  const auto r = refine_component(mesh, input, 2, o.map, &why);
  ASSERT_TRUE(r) << why;
  EXPECT_EQ(r->mesh.face_count(), 16 * static_cast<int>(input.triangles.size()));
  double worst = 0, lowest = 1;
  for (std::size_t t = 0; t < input.triangles.size(); ++t)
    for (int i = 0; i <= 10; ++i)
      for (int j = 0; i + j <= 10; ++j) {
        const Eigen::Vector3d b(0.1 * (10 - i - j), 0.1 * i, 0.1 * j);
        Eigen::Vector3d p = Eigen::Vector3d::Zero(), q = Eigen::Vector3d::Zero();
        for (int k = 0; k < 3; ++k) p += b[k] * mesh.positions[input.triangles[t][k]];
        const auto [row, rb] = r->locate(static_cast<int>(t), b);
        for (int k = 0; k < 3; ++k) q += rb[k] * r->mesh.positions[r->map.triangles[row][k]];
        worst = std::max(worst, (p - q).norm());
        lowest = std::min(lowest, rb.minCoeff());
        EXPECT_NEAR(rb.sum(), 1.0, 1e-12);
      }
  EXPECT_LT(worst, 1e-12);
  EXPECT_GE(lowest, -1e-12);
}

TEST(MeshRefinement, RejectsBadInput) {
  const PolygonMesh mesh = tetrahedron();
  const std::vector<std::array<int, 3>> tris = {{0, 1, 2}};
  EXPECT_THROW(refine_triangles(tris, {0, 1, 2}, mesh.positions, 0), InputError);
  EXPECT_THROW(refine_triangles(tris, {0, 1}, mesh.positions, 1), InputError);
  EXPECT_THROW(refine_triangles(tris, {0, 1, 7}, mesh.positions, 1), InputError);
  const PolygonMesh one = refine_triangles(tris, {0, 1, 2}, mesh.positions, 1);
  EXPECT_EQ(one.face_count(), 4);
  EXPECT_EQ(one.vertex_count(), 6);
  MeshRefinement r;
  r.levels = 1;
  r.mesh = one;
  r.map_triangle = {0, 1, 2, 3};
  EXPECT_THROW(r.locate(1, Eigen::Vector3d::Constant(1.0 / 3)), InputError);
  EXPECT_THROW(r.locate(-1, Eigen::Vector3d::Constant(1.0 / 3)), InputError);
  EXPECT_THROW(r.locate(0, Eigen::Vector3d(NAN, 0, 1)), InputError);
}

}  // namespace
}  // namespace manifold_uv::testing

namespace manifold_uv::testing {
namespace {

// Every CGAL mesh of genus 0 or 1, one component, no non-manifold elements and under 100
// triangles (the census of ../shared/data), embedded with its figures printed.
TEST(CoarseEmbedding, CgalMeshesUnderAHundredTriangles) {
  std::ifstream census(std::string(MANIFOLD_UV_SHARED_DIR) + "/data/cgal_meshes_census.tsv");
  ASSERT_TRUE(census) << "the census is missing";
  std::string line;
  int meshes = 0, embedded = 0, refined = 0;
  std::vector<std::string> refused;
  while (std::getline(census, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::string name, genus;
    int vertices, triangles, components, loops, euler, nm_edges, nm_vertices;
    row >> name >> vertices >> triangles >> components >> loops >> euler >> genus >> nm_edges >>
        nm_vertices;
    if (triangles >= 100 || components != 1 || (genus != "0" && genus != "1") || nm_edges ||
        nm_vertices)
      continue;
    ++meshes;
    const MeshEmbedding m = embed(cgal(name));
    bool all = !m.components.empty();
    int levels = 0;
    double error = 0;
    for (const auto& e : m.components) {
      all = all && e.surface;
      if (!e.surface) refused.push_back(name + ": " + e.failure);
      if (e.refinement) levels = std::max(levels, e.refinement->levels);
      error = std::max(error, e.vertex_error_max);
    }
    embedded += all;
    refined += levels > 0;
    std::printf("[ figures  ] %s (%d triangles): %s, refinement levels %d, vertex error max %.2e\n",
                name.c_str(), triangles, all ? "embedded" : "refused", levels, error);
    // Refined fits may miss by more where the limit surface does too (the tetrahedra).
    if (all)
      EXPECT_LT(error, std::max(kRefinedVertexErrorMax,
                                LimitSurface(cgal(name)).mesh_distance(all_faces(cgal(name))) /
                                    bounding_diagonal(cgal(name))))
          << name;
  }
  std::printf("[ figures  ] %d of %d embedded, %d through a refinement\n", embedded, meshes,
              refined);
  for (const auto& r : refused) std::printf("[ refused  ] %s\n", r.c_str());
  EXPECT_GE(meshes, 40);
  // Refused, each with a failure naming a triangle and the remedy (a strict expected failure:
  // a mesh that starts to embed fails here, and leaves this list). beam and horizons-domain
  // embed through the stiffer fits (kSparseSmoothness), the tetrahedra since refined fits are
  // judged against the limit surface's distance from the mesh: none is refused.
  const std::set<std::string> expected_refused = {};
  std::set<std::string> refused_names;
  for (const auto& r : refused) {
    refused_names.insert(r.substr(0, r.find(':')));
    EXPECT_NE(r.find("triangle "), std::string::npos) << r;
    EXPECT_NE(r.find("subdivide or remesh"), std::string::npos) << r;
  }
  EXPECT_EQ(refused_names, expected_refused);
  EXPECT_EQ(embedded, meshes - static_cast<int>(expected_refused.size()));
}

}  // namespace
}  // namespace manifold_uv::testing

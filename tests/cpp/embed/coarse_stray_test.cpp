// Coarse components whose unrefined spline strays from the mesh are fitted again through the
// refinement (coarse_embedding.h embed_unstrayed, issue #6). On main before it, the spline of
// corner_tris_with_hole.off (52 triangles, one square chart of 4 × 4 cells over 29 vertices)
// swung between its vertices to 3 diagonals off its faces, its area 21.7 times the mesh's;
// CGAL's other coarse disks ballooned to 1.26–1.66 times (cube-ouvert, open_cube,
// corner_with_hole, corner_with_sharp_edge, triangular_hole, star).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <string>

#include "embed_test_support.h"
#include "manifold_uv/embed/coarse_embedding.h"
#include "manifold_uv/embed/mesh_refinement.h"
#include "manifold_uv/io/mesh_io.h"
#include "map/map_test_support.h"

namespace manifold_uv {
namespace {

// The smooth surface's area over the flat triangles' of its component.
double area_ratio(const PolygonMesh& mesh, const ComponentEmbedding& e) {
  double flat = 0;
  for (const auto& tri : e.map.triangles)
    flat += 0.5 * (mesh.positions[tri[1]] - mesh.positions[tri[0]])
                      .cross(mesh.positions[tri[2]] - mesh.positions[tri[0]])
                      .norm();
  return e.area / flat;
}

// Measured (area ratio, stray, levels): corner_tris_with_hole 0.926, 0.062, 3; corner_with_hole
// 0.938, 0.135 (within its limit surface's 0.144), 1; corner_with_sharp_edge 0.921, 0.087, 3;
// cube-ouvert 1.022, 0.061, 3; open_cube 0.954, 0.080, 2; triangular_hole 1.036, 0.070, 3;
// hedra_open 1.084, 0.098, 1; star 0.947, 0.056, 2. Not here: P.off and corner_poly.off,
// whose first fits fold and whose stiffer refits (component_embedding.h embed_unfolded) are
// kept as they are (areas 1.49 and 1.34 × the mesh's).
TEST(CoarseStray, CoarseMeshesStayNearTheirFacesWithTheirArea) {
  for (const char* name :
       {"corner_tris_with_hole.off", "corner_with_hole.off", "corner_with_sharp_edge.off",
        "cube-ouvert.off", "open_cube.off", "triangular_hole.off", "hedra_open.off", "star.off"}) {
    SCOPED_TRACE(name);
    const PolygonMesh mesh = testing::read_cgal_mesh(name);
    const MeshEmbedding m = embed(mesh);
    ASSERT_EQ(m.components.size(), 1u);
    const ComponentEmbedding& e = m.components[0];
    ASSERT_TRUE(e.surface) << e.failure;
    ASSERT_TRUE(e.opensubdiv);
    EXPECT_NEAR(area_ratio(mesh, e), 1.0, 0.1);
    // The refined fits' own acceptance: within 0.1 of the diagonal, or no farther than the
    // input's OpenSubdiv limit surface lies from its faces.
    EXPECT_LE(mesh_stray(mesh, e, bounding_diagonal(mesh)),
              std::max(kRefinedVertexErrorMax, e.opensubdiv->mesh_distance_max));
  }
}

// The mechanism: without the refinement the spline has 29 samples for 49 control points per
// coordinate, held between them by the thin-plate term alone, and balloons.
TEST(CoarseStray, CornerTrisWithHoleBalloonsUnrefinedAndNotRefined) {
  const PolygonMesh mesh = testing::read_cgal_mesh("corner_tris_with_hole.off");
  const double diagonal = bounding_diagonal(mesh);
  EmbedOptions plain;
  plain.refine_max_levels = 0;
  const ComponentEmbedding unrefined = embed(mesh, plain).components.at(0);
  ASSERT_TRUE(unrefined.surface) << unrefined.failure;
  EXPECT_FALSE(unrefined.refinement);
  EXPECT_GT(area_ratio(mesh, unrefined), 5.0);
  EXPECT_GT(mesh_stray(mesh, unrefined, diagonal), 1.0);
  const ComponentEmbedding refined = embed(mesh).components.at(0);
  ASSERT_TRUE(refined.surface) << refined.failure;
  ASSERT_TRUE(refined.refinement);
  EXPECT_LE(mesh_stray(mesh, refined, diagonal), kRefinedVertexErrorMax);
  EXPECT_LT(area_ratio(mesh, refined), 1.1);
  // The refined surface still passes near every input vertex.
  EXPECT_LE(refined.vertex_error_max, kRefinedVertexErrorMax);
}

// mesh_stray is the distance from the facets: shifting the mesh by δ after the fit moves it
// by |δ| to within the fit's own stray.
TEST(CoarseStray, StrayMeasuresTheDistanceFromTheFacets) {
  const PolygonMesh mesh = testing::read_cgal_mesh("star.off");
  const double diagonal = bounding_diagonal(mesh);
  const ComponentEmbedding e = embed(mesh).components.at(0);
  ASSERT_TRUE(e.surface) << e.failure;
  const double own = mesh_stray(mesh, e, diagonal);
  EXPECT_GE(own, e.vertex_error_max);
  PolygonMesh shifted = mesh;
  const Eigen::Vector3d delta = Eigen::Vector3d(3, -2, 6) / 7 * (0.5 * diagonal);
  for (Eigen::Vector3d& p : shifted.positions) p += delta;
  EXPECT_NEAR(mesh_stray(shifted, e, diagonal), 0.5, own + 1e-12);
}

// Fits that stay near their mesh are left as they are (the same surface), and so are fits
// that cannot be refined.
TEST(CoarseStray, FitsNearTheirMeshAndUnrefinableOnesAreKept) {
  const PolygonMesh mesh = testing::read_cgal_mesh("sphere.off");
  EmbedOptions options;
  const ComponentEmbedding e = embed(mesh, options).components.at(0);
  ASSERT_TRUE(e.surface) << e.failure;
  EXPECT_FALSE(e.refinement);
  EXPECT_LT(mesh_stray(mesh, e, bounding_diagonal(mesh)), 0.02);
  const ComponentEmbedding kept = embed_unstrayed(mesh, e, options);
  EXPECT_EQ(kept.surface.get(), e.surface.get());

  const PolygonMesh coarse = testing::read_cgal_mesh("corner_tris_with_hole.off");
  EmbedOptions plain;
  plain.refine_max_levels = 0;
  const ComponentEmbedding balloon = embed(coarse, plain).components.at(0);
  ASSERT_TRUE(balloon.surface);
  EXPECT_EQ(embed_unstrayed(coarse, balloon, plain).surface.get(), balloon.surface.get());
  EmbedOptions small = options;
  small.refine_max_triangles = 4 * static_cast<int>(balloon.map.triangles.size()) - 1;
  EXPECT_EQ(embed_unstrayed(coarse, balloon, small).surface.get(), balloon.surface.get());
}

TEST(CoarseStray, ComponentsWithoutASurfaceStrayInfinitelyAndComeBackAsTheyWere) {
  const PolygonMesh mesh = testing::read_cgal_mesh("corner_tris_with_hole.off");
  ComponentEmbedding none;
  none.failure = "no map";
  EXPECT_TRUE(std::isinf(mesh_stray(mesh, none, bounding_diagonal(mesh))));
  const ComponentEmbedding back = embed_unstrayed(mesh, none, EmbedOptions{});
  EXPECT_FALSE(back.surface);
  EXPECT_EQ(back.failure, "no map");
}

// oblong-shuffled.off (840 triangles, plane) strays (area 2.46 × the mesh's) and its refined
// copy's map throws (multigrid's coarse matrix of level 1 loses its positive diagonal): the
// unrefined fit is kept, as it was before fits were judged against the mesh.
TEST(CoarseStray, ARefinementWhoseMapFailsKeepsTheFit) {
  const PolygonMesh mesh = testing::read_cgal_mesh("oblong-shuffled.off");
  MeshEmbedding m;
  ASSERT_NO_THROW(m = embed(mesh));
  ASSERT_EQ(m.components.size(), 1u);
  const ComponentEmbedding& e = m.components[0];
  ASSERT_TRUE(e.surface) << e.failure;
  EXPECT_FALSE(e.refinement);
  EXPECT_GT(mesh_stray(mesh, e, bounding_diagonal(mesh)), kRefinedVertexErrorMax);
}

// hand.off (2,390 triangles, sphere): its sphere map crushes the fingers, where the even
// chart's spline grid is too coarse; the refined copy's four times as many samples give it a
// finer grid. Measured: vertex_error_max 0.198 → 0.071, area 1.293 → 0.996 of the mesh's,
// stray 0.32 → 0.089; 26 s.
TEST(CoarseStray, HandFollowsItsFingersThroughTheRefinement) {
  if (std::getenv("MANIFOLD_UV_SLOW") == nullptr) GTEST_SKIP() << "set MANIFOLD_UV_SLOW=1";
  const PolygonMesh mesh = testing::read_cgal_mesh("hand.off");
  const ComponentEmbedding e = embed(mesh).components.at(0);
  ASSERT_TRUE(e.surface) << e.failure;
  EXPECT_LE(e.vertex_error_max, 0.08);
  EXPECT_NEAR(area_ratio(mesh, e), 1.0, 0.05);
  EXPECT_LE(mesh_stray(mesh, e, bounding_diagonal(mesh)), kRefinedVertexErrorMax);
}

// helmet.off (genus 3, 1,000 triangles): every fit misses its vertices by 0.42 to 0.53 of the
// diagonal (plain grid, no levels, smoothness 1e-3 alike) and no refinement strays less, so it
// is kept: the gap lies in its map (#5's chart-fit distortion), not in the spline options.
// Fails the day it closes.
TEST(CoarseStray, KnownGapHelmetMissesItsVertices) {
  if (std::getenv("MANIFOLD_UV_SLOW") == nullptr) GTEST_SKIP() << "set MANIFOLD_UV_SLOW=1";
  const PolygonMesh mesh = testing::read_cgal_mesh("helmet.off");
  const ComponentEmbedding e = embed(mesh).components.at(0);
  ASSERT_TRUE(e.surface) << e.failure;
  EXPECT_GT(e.vertex_error_max, 0.3);
}

}  // namespace
}  // namespace manifold_uv

#include "manifold_uv/map/disk_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "generated_meshes.h"
#include "manifold_uv/error.h"
#include "manifold_uv/map/edge_split.h"
#include "map/map_test_support.h"

namespace manifold_uv {
namespace {

bool has_directed_edge(const DiskMesh& disk, int a, int b) {
  for (const auto& t : disk.triangles)
    for (int k = 0; k < 3; ++k)
      if (t[k] == a && t[(k + 1) % 3] == b) return true;
  return false;
}

TEST(DiskMesh, GridHasOneLoopRunningWithTheTriangles) {
  const DiskMesh disk = testing::grid_disk(6, 0.2);
  EXPECT_EQ(disk.vertex_count(), 49);
  EXPECT_EQ(disk.triangle_count(), 72);
  ASSERT_EQ(disk.boundary.size(), 24u);
  for (std::size_t i = 0; i < disk.boundary.size(); ++i) {
    const int a = disk.boundary[i], b = disk.boundary[(i + 1) % disk.boundary.size()];
    EXPECT_TRUE(has_directed_edge(disk, a, b)) << "boundary step " << i;
    const Eigen::Vector3d& p = disk.positions[a];
    EXPECT_TRUE(p.x() == 0 || p.x() == 1 || p.y() == 0 || p.y() == 1) << "vertex " << a;
  }
}

TEST(DiskMesh, StarsListTheTrianglesAroundEachVertexInOrder) {
  const DiskMesh disk = testing::grid_disk(5, 0.2, 0.4);
  const VertexStars stars = vertex_stars(disk);
  std::vector<int> triangles_at(disk.vertex_count(), 0);
  for (const auto& t : disk.triangles)
    for (int v : t) ++triangles_at[v];
  int boundary = 0;
  for (int v = 0; v < disk.vertex_count(); ++v) {
    const int d = stars.degree(v);
    boundary += stars.on_boundary[v];
    const int wedges = stars.on_boundary[v] ? d - 1 : d;
    EXPECT_EQ(wedges, triangles_at[v]) << "vertex " << v;
    for (int j = 0; j < wedges; ++j) {
      const int a = stars.ring[stars.start[v] + j], b = stars.ring[stars.start[v] + (j + 1) % d];
      EXPECT_TRUE(has_directed_edge(disk, v, a) && has_directed_edge(disk, a, b))
          << "wedge " << j << " of vertex " << v;
    }
  }
  EXPECT_EQ(boundary, static_cast<int>(disk.boundary.size()));
}

TEST(DiskMesh, FromTopologyComponentKeepsTheInputNumbering) {
  const PolygonMesh mesh = testing::quad_grid(3, 2, false, false);
  const DiskMesh disk = testing::disk_of(mesh);
  EXPECT_EQ(disk.vertex_count(), 12);
  EXPECT_EQ(disk.triangle_count(), 12);
  EXPECT_EQ(disk.boundary.size(), 10u);
  for (int v = 0; v < disk.vertex_count(); ++v)
    EXPECT_EQ(disk.positions[v], mesh.positions[disk.vertex_input[v]]);
}

TEST(DiskMesh, RejectsWhatIsNotAnOrientedManifoldDisk) {
  const std::vector<Eigen::Vector3d> p(6, Eigen::Vector3d::Zero());
  using T = std::vector<std::array<int, 3>>;
  EXPECT_THROW(make_disk(p, T{}), InputError);
  EXPECT_THROW(make_disk(p, T{{0, 1, 7}}), InputError);             // out of range
  EXPECT_THROW(make_disk(p, T{{0, 1, -1}}), InputError);            // negative
  EXPECT_THROW(make_disk(p, T{{0, 1, 1}}), InputError);             // repeated vertex
  EXPECT_THROW(make_disk(p, T{{0, 1, 2}, {0, 1, 3}}), InputError);  // wound against each other
  EXPECT_THROW(make_disk(p, T{{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}), InputError);  // 3 faces on an edge
  EXPECT_THROW(make_disk(p, T{{0, 1, 2}, {0, 3, 4}}), InputError);  // bow tie at vertex 0
  EXPECT_THROW(make_disk(p, T{{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}}), InputError);  // closed
  std::vector<Eigen::Vector3d> nan = p;
  nan[1].x() = NAN;
  EXPECT_THROW(make_disk(nan, T{{0, 1, 2}}), InputError);
  // An annulus (two loops) and a torus with a hole (genus 1, one loop).
  const PolygonMesh annulus = testing::quad_grid(4, 2, true, false);
  const Triangulation ta = triangulate(annulus);
  EXPECT_THROW(make_disk(annulus.positions, ta.triangles), InputError);
  const PolygonMesh torus = testing::quad_grid(4, 4, true, true);
  Triangulation tt = triangulate(torus);
  tt.triangles.erase(tt.triangles.begin(), tt.triangles.begin() + 2);
  try {
    make_disk(torus.positions, tt.triangles);
    ADD_FAILURE() << "a holed torus was taken for a disk";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Euler characteristic -1"), std::string::npos) << e.what();
  }
  // Topology components that are not disks.
  const PolygonMesh sphere = testing::icosphere(1);
  EXPECT_THROW(testing::disk_of(sphere), InputError);
  const Topology topology = analyze(testing::quad_grid(2, 2, false, false));
  EXPECT_THROW(make_disk(testing::quad_grid(2, 2, false, false), topology, 1,
                         triangulate(testing::quad_grid(2, 2, false, false))),
               InputError);
}

TEST(DiskMesh, SplitVerticesExpandToTheirInputVertices) {
  const DiskMesh disk = testing::grid_disk(2, 0);
  // Split a boundary edge, then an edge from the new vertex.
  const int a = disk.boundary[0], b = disk.boundary[1];
  const DiskMesh once = split_edges(disk, {{a, b}});
  const int m = disk.vertex_count();
  EXPECT_EQ(once.boundary.size(), disk.boundary.size() + 1);
  EXPECT_EQ(once.boundary[1], m);
  const VertexStars stars = vertex_stars(once);
  const int c = stars.ring[stars.start[m] + 1];  // an interior edge of m
  const DiskMesh twice = split_edges(once, {{c, m}});
  const auto combination = input_combination(twice, m + 1);
  double total = 0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (const auto& [v, w] : combination) {
    total += w;
    p += w * disk.positions[std::find(disk.vertex_input.begin(), disk.vertex_input.end(), v) -
                            disk.vertex_input.begin()];
  }
  EXPECT_NEAR(total, 1, 1e-15);
  EXPECT_LT((p - twice.positions[m + 1]).norm(), 1e-15);
  EXPECT_EQ(combination.size(), once.vertex_input[c] >= 0 ? 3u : 4u);
  EXPECT_THROW(split_edges(disk, {{disk.boundary[0], disk.boundary[2]}}),
               InputError);  // not an edge
  EXPECT_THROW(split_edges(disk, {{0, 0}}), InputError);
  EXPECT_THROW(split_edges(disk, {{0, 99}}), InputError);
}

TEST(DiskMesh, SplitPiecesKeepTheirInputTriangle) {
  const DiskMesh disk = testing::grid_disk(3, 0.2, 0.3);
  const VertexStars stars = vertex_stars(disk);
  std::vector<std::array<int, 2>> edges;
  for (int v = 0; v < disk.vertex_count(); v += 2) edges.push_back({v, stars.ring[stars.start[v]]});
  const DiskMesh split = split_edges(disk, edges);
  EXPECT_NO_THROW(make_disk(split.positions, split.triangles));  // still a disk
  std::vector<double> area(disk.triangle_count(), 0.0);
  for (int t = 0; t < split.triangle_count(); ++t) {
    const int input = split.triangle_input[t];
    const auto& tri = disk.triangles[input];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& b = split.triangle_bary[t][k];
      const Eigen::Vector3d q = b[0] * disk.positions[tri[0]] + b[1] * disk.positions[tri[1]] +
                                b[2] * disk.positions[tri[2]];
      EXPECT_LT((q - split.positions[split.triangles[t][k]]).norm(), 1e-14);
    }
    const auto& s = split.triangles[t];
    area[input] += (split.positions[s[1]] - split.positions[s[0]])
                       .cross(split.positions[s[2]] - split.positions[s[0]])
                       .norm();
  }
  for (int t = 0; t < disk.triangle_count(); ++t) {
    const auto& s = disk.triangles[t];
    const double whole = (disk.positions[s[1]] - disk.positions[s[0]])
                             .cross(disk.positions[s[2]] - disk.positions[s[0]])
                             .norm();
    EXPECT_NEAR(area[t], whole, 1e-14) << "triangle " << t;
  }
}

}  // namespace
}  // namespace manifold_uv

#include "manifold_uv/map/shortest_path.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "manifold_uv/error.h"
#include "map/map_test_support.h"
#include "map/mesh_algorithms_support.h"

namespace manifold_uv {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Floyd–Warshall over the edges between unblocked vertices: the brute-force reference.
std::vector<std::vector<double>> all_pairs(const testing::TriangleMesh& m,
                                           const std::vector<char>& blocked) {
  const int n = static_cast<int>(m.positions.size());
  std::vector<std::vector<double>> d(n, std::vector<double>(n, kInf));
  for (int v = 0; v < n; ++v) d[v][v] = blocked[v] ? kInf : 0;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (blocked[a] || blocked[b]) continue;
      d[a][b] = d[b][a] = (m.positions[a] - m.positions[b]).norm();
    }
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
  return d;
}

bool is_edge(const testing::TriangleMesh& m, int a, int b) {
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k)
      if ((t[k] == a && t[(k + 1) % 3] == b) || (t[k] == b && t[(k + 1) % 3] == a)) return true;
  return false;
}

void check_against_brute_force(const testing::TriangleMesh& m, unsigned seed) {
  const HalfedgeMesh he = m.halfedges();
  const int n = static_cast<int>(m.positions.size());
  std::mt19937 rng(seed);
  std::bernoulli_distribution block(0.25);
  std::uniform_int_distribution<int> vertex(0, n - 1);
  int reached = 0, unreachable = 0;
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<char> blocked(n);
    for (auto& b : blocked) b = block(rng);
    const auto reference = all_pairs(m, blocked);
    for (int q = 0; q < 40; ++q) {
      const int from = vertex(rng), to = vertex(rng);
      if (blocked[from] || blocked[to]) continue;
      const std::vector<int> path = shortest_path(he, m.positions, from, to, blocked);
      if (reference[from][to] == kInf) {
        EXPECT_TRUE(path.empty());
        ++unreachable;
        continue;
      }
      ASSERT_FALSE(path.empty());
      EXPECT_EQ(path.front(), from);
      EXPECT_EQ(path.back(), to);
      double length = 0;
      for (std::size_t i = 0; i < path.size(); ++i) {
        EXPECT_FALSE(blocked[path[i]]) << "the path enters blocked vertex " << path[i];
        if (i > 0) {
          EXPECT_TRUE(is_edge(m, path[i - 1], path[i]));
          length += (m.positions[path[i]] - m.positions[path[i - 1]]).norm();
        }
      }
      EXPECT_NEAR(length, reference[from][to], 1e-12 * (1 + length));
      ++reached;
    }
  }
  EXPECT_GT(reached, 50);
  EXPECT_GT(unreachable + reached, 100);
}

TEST(ShortestPath, MatchesBruteForceOnAJitteredDisk) {
  const DiskMesh disk = testing::grid_disk(10, 0.2, 0.3);
  check_against_brute_force({disk.positions, disk.triangles}, 7);
}

TEST(ShortestPath, MatchesBruteForceOnASphereAndATorus) {
  check_against_brute_force(testing::triangle_mesh(testing::icosphere(2)), 8);
  check_against_brute_force(testing::triangle_mesh(testing::quad_grid(12, 8, true, true)), 9);
}

TEST(ShortestPath, BlockedWallSeparatesTheDisk) {
  // Blocking the column x = 1/2 of a grid cuts it in two: nothing reaches across.
  const DiskMesh disk = testing::grid_disk(8, 0);
  const testing::TriangleMesh m{disk.positions, disk.triangles};
  std::vector<char> blocked(m.positions.size(), 0);
  for (std::size_t v = 0; v < m.positions.size(); ++v)
    blocked[v] = std::abs(m.positions[v].x() - 0.5) < 1e-9;
  const VertexDistances d = vertex_distances(m.halfedges(), m.positions, {0}, blocked);
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    if (m.positions[v].x() > 0.5 + 1e-9 || blocked[v]) {
      EXPECT_EQ(d.distance[v], kInf);
    } else {
      EXPECT_LT(d.distance[v], kInf);
      // On the axis-aligned grid with diagonals the distance is at least the straight line.
      EXPECT_GE(d.distance[v] + 1e-12, m.positions[v].norm());
    }
  }
}

TEST(ShortestPath, RefusesBadInput) {
  const DiskMesh disk = testing::grid_disk(3, 0);
  const testing::TriangleMesh m{disk.positions, disk.triangles};
  const HalfedgeMesh he = m.halfedges();
  std::vector<char> blocked(m.positions.size(), 0);
  blocked[5] = 1;
  EXPECT_THROW(shortest_path(he, m.positions, 5, 0, blocked), InputError);
  EXPECT_THROW(shortest_path(he, m.positions, 0, 5, blocked), InputError);
  EXPECT_THROW(shortest_path(he, m.positions, 0, 99, blocked), InputError);
  EXPECT_THROW(shortest_path(he, m.positions, -1, 0), InputError);
  EXPECT_THROW(vertex_distances(he, {m.positions.begin(), m.positions.end() - 1}, {0}), InputError);
  EXPECT_THROW(vertex_distances(he, m.positions, {0}, std::vector<char>(3, 0)), InputError);
  try {
    shortest_path(he, m.positions, 5, 0, blocked);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 5 is blocked"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace manifold_uv

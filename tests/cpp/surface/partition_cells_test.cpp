#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "manifold_uv/error.h"
#include "manifold_uv/surface/partition_grid.h"
#include "surface/canonical_surface.h"

namespace manifold_uv {
namespace {

struct Figures {
  double total = 0, smallest = INFINITY, largest = 0, smallest_side = INFINITY, largest_side = 0;
};

Figures figures(const std::vector<PartitionCell>& cells) {
  Figures f;
  for (const PartitionCell& c : cells) {
    f.total += c.area;
    f.smallest = std::min(f.smallest, c.area);
    f.largest = std::max(f.largest, c.area);
    f.smallest_side = std::min(f.smallest_side, c.side);
    f.largest_side = std::max(f.largest_side, c.side);
  }
  return f;
}

// The adaptive partition's cells are small on the surface, not in parameter space: all below
// the bound, none far below it where the area element is smooth (a quadtree leaf holds more
// than a quarter of the bound, up to the area element's change across its parent), and
// together they tile the surface once.
void expect_adaptive(ManifoldKind kind, double area, double bound, const char* name) {
  const auto surface = testing::canonical_embedding(kind);
  const std::vector<PartitionCell> cells = partition_cells(*surface, bound);
  const Figures f = figures(cells);
  // A uniform grid with the same largest cell: its smallest cell, for comparison.
  const int n = static_cast<int>(std::ceil(1 / f.smallest_side));
  const Figures uniform = figures(partition_grid(*surface, n));
  std::printf(
      "%s: %zu cells, area %.4f of %.4f, cells %.3f..%.3f of the bound, sides 1/%.0f..1/%.0f;"
      " a %d x %d grid: cells %.3f..%.3f of the bound\n",
      name, cells.size(), f.total, area, f.smallest / bound, f.largest / bound, 1 / f.largest_side,
      1 / f.smallest_side, n, n, uniform.smallest / bound, uniform.largest / bound);
  EXPECT_LE(f.largest, bound);
  EXPECT_GT(f.smallest, 0.15 * bound);
  EXPECT_NEAR(f.total, area, 0.01 * area);
  for (const PartitionCell& c : cells) {
    EXPECT_TRUE(surface->atlas().in_partition(c.centre.home.chart, c.centre.home.st));
    EXPECT_GT(c.radius, 0);
    // Half the longer diagonal bounds half of either side: |E_s h| ≤ |E_s ± E_t| h for
    // orthogonal E_s, E_t (the canonical charts here are orthogonal).
    EXPECT_GE(c.radius * c.radius * 4, 0.99 * c.area);
  }
}

TEST(PartitionCells, SphereCellsBelowTheBound) {
  expect_adaptive(ManifoldKind::sphere, 4 * M_PI, 0.002, "sphere");
}

// The torus charts stretch the outer equator 2.5 / 0.5 = 5 times the inner one: a uniform
// grid's cells differ five-fold in area, the partition's cells do not.
TEST(PartitionCells, TorusCellsAreEvenOnTheSurface) {
  expect_adaptive(ManifoldKind::torus, 6 * M_PI * M_PI, 0.01, "torus");
}

TEST(PartitionCells, SameInputSameCells) {
  const auto surface = testing::canonical_embedding(ManifoldKind::torus);
  const auto a = partition_cells(*surface, 0.02), b = partition_cells(*surface, 0.02);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].centre.home.chart, b[k].centre.home.chart);
    EXPECT_EQ(a[k].centre.position, b[k].centre.position);
    EXPECT_EQ(a[k].area, b[k].area);
  }
}

TEST(PartitionCells, RejectsBadArguments) {
  const auto surface = testing::canonical_embedding(ManifoldKind::sphere);
  EXPECT_THROW(partition_cells(*surface, 0), InputError);
  EXPECT_THROW(partition_cells(*surface, -1), InputError);
  EXPECT_THROW(partition_cells(*surface, NAN), InputError);
  EXPECT_THROW(partition_cells(*surface, 0.1, 1), InputError);
  EXPECT_THROW(partition_cells(*surface, 0.1, 2, 0), InputError);
  EXPECT_THROW(partition_cells(*surface, 0.1, 2, 17), InputError);
}

}  // namespace
}  // namespace manifold_uv

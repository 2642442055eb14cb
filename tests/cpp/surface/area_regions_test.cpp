#include "manifold_uv/surface/area_regions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "manifold_uv/error.h"
#include "surface/canonical_surface.h"

namespace manifold_uv {
namespace {

// `within_count` false: the count is known to exceed area / disk · 1.2 (grown seeds), and the
// test says so until it does not.
void expect_regions(const Embedding& surface, double d, double area, const char* name,
                    RegionSeeding seeding = RegionSeeding::spaced, bool within_count = true) {
  RegionOptions o;
  o.spacing = d;
  o.seeding = seeding;
  const AreaRegions r = area_regions(surface, o);
  const int regions = static_cast<int>(r.centre.size());
  double total = 0, largest_cell = 0, reach = 0;
  for (const auto& c : r.cells) {
    total += c.area;
    largest_cell = std::max(largest_cell, c.area);
  }
  for (std::size_t c = 0; c < r.cells.size(); ++c) {
    ASSERT_GE(r.cell_region[c], 0);
    ASSERT_LT(r.cell_region[c], regions);
    const auto& centre = r.cells[r.centre[r.cell_region[c]]].centre.position;
    reach = std::max(reach, (r.cells[c].centre.position - centre).norm());
  }
  const double disk = M_PI * d * d / 4;
  std::printf(
      "%s (%s seeds): d %.2f, %zu cells (largest %.3f of pi d^2/10), %d regions "
      "(area / disk %.1f), area mean %.3f disk, spread (max-min)/mean %.2f, cv %.2f, "
      "farthest cell %.2f d\n",
      name, seeding == RegionSeeding::grown ? "grown" : "spaced", d, r.cells.size(),
      largest_cell / (M_PI * d * d / 10), regions, area / disk, total / regions / disk,
      r.area_spread, r.area_cv, reach / d);
  EXPECT_LT(largest_cell, M_PI * d * d / 10);
  EXPECT_NEAR(total, area, 0.06 * area);  // the cells tile the surface once (midpoint areas)
  EXPECT_LT(r.area_cv, 0.35);
  EXPECT_LT(reach, 1.2 * d);  // roughly circular: no cell far beyond the radius d/2
  EXPECT_GE(regions, area / (2 * disk));
  if (within_count)
    EXPECT_LE(regions, area / disk * 1.2);
  else
    EXPECT_GT(regions, area / disk * 1.2);
}

TEST(AreaRegions, CanonicalSphere) {
  expect_regions(*testing::canonical_embedding(ManifoldKind::sphere), 0.5, 4 * M_PI, "sphere");
}

TEST(AreaRegions, CanonicalTorus) {
  expect_regions(*testing::canonical_embedding(ManifoldKind::torus), 0.8, 6 * M_PI * M_PI, "torus");
}

// The paper's greedy seeding: more even areas, the same shape bounds; on the torus its
// leftover pieces stay regions of about 0.65 of a disk, 181 of them where the bound is 141.
TEST(AreaRegions, GrownSeedsOnTheCanonicalSphere) {
  expect_regions(*testing::canonical_embedding(ManifoldKind::sphere), 0.5, 4 * M_PI, "sphere",
                 RegionSeeding::grown, false);
}

TEST(AreaRegions, GrownSeedsOnTheCanonicalTorus) {
  expect_regions(*testing::canonical_embedding(ManifoldKind::torus), 0.8, 6 * M_PI * M_PI, "torus",
                 RegionSeeding::grown, false);
}

// Without relaxation the regions are the greedy step's alone: disks of radius d/2 around
// their centres, so no cell lies beyond d/2 of its centre by more than a cell.
TEST(AreaRegions, GrownSeedsAreDisks) {
  auto torus = testing::canonical_embedding(ManifoldKind::torus);
  RegionOptions o;
  o.spacing = 0.8;
  o.iterations = 0;
  o.seeding = RegionSeeding::grown;
  const AreaRegions r = area_regions(*torus, o);
  double largest_side = 0, reach = 0;
  for (const auto& c : r.cells) largest_side = std::max(largest_side, std::sqrt(c.area));
  for (std::size_t c = 0; c < r.cells.size(); ++c)
    reach = std::max(
        reach,
        (r.cells[c].centre.position - r.cells[r.centre[r.cell_region[c]]].centre.position).norm());
  std::printf("torus grown seeds only: %zu regions, cv %.2f, farthest cell %.2f d\n",
              r.centre.size(), r.area_cv, reach / o.spacing);
  EXPECT_LT(reach, o.spacing / 2 + 2 * largest_side);
}

TEST(AreaRegions, FacePointsFindTheirRegion) {
  auto sphere = testing::canonical_embedding(ManifoldKind::sphere);
  RegionOptions o;
  o.spacing = 0.6;
  const AreaRegions r = area_regions(*sphere, o);
  std::vector<Eigen::Vector3d> points;
  for (const auto& c : r.cells) points.push_back(c.centre.position * 1.001);
  const std::vector<int> ids = region_of(r, points);
  EXPECT_EQ(ids, r.cell_region);
}

TEST(AreaRegions, RejectsBadOptions) {
  auto sphere = testing::canonical_embedding(ManifoldKind::sphere);
  RegionOptions o;
  EXPECT_THROW(area_regions(*sphere, o), InputError);  // spacing 0
  o.spacing = 0.5;
  o.iterations = -1;
  EXPECT_THROW(area_regions(*sphere, o), InputError);
  o.iterations = 10;
  o.drop_fraction = 0.9;  // not below new_fraction
  EXPECT_THROW(area_regions(*sphere, o), InputError);
}

}  // namespace
}  // namespace manifold_uv

#include "manifold_uv/surface/area_regions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "manifold_uv/error.h"
#include "surface/canonical_surface.h"

namespace manifold_uv {
namespace {

void expect_regions(const Embedding& surface, double d, double area, const char* name) {
  RegionOptions o;
  o.spacing = d;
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
      "%s: d %.2f, %zu cells (largest %.3f of pi d^2/10), %d regions (area / disk %.1f), "
      "area mean %.3f disk, spread (max-min)/mean %.2f, cv %.2f, farthest cell %.2f d\n",
      name, d, r.cells.size(), largest_cell / (M_PI * d * d / 10), regions, area / disk,
      total / regions / disk, r.area_spread, r.area_cv, reach / d);
  EXPECT_LT(largest_cell, M_PI * d * d / 10);
  EXPECT_NEAR(total, area, 0.06 * area);  // the cells tile the surface once (midpoint areas)
  EXPECT_LT(r.area_cv, 0.35);
  EXPECT_LT(reach, 1.2 * d);  // roughly circular: no cell far beyond the radius d/2
  EXPECT_GE(regions, area / (2 * disk));
  EXPECT_LE(regions, area / disk * 1.2);
}

TEST(AreaRegions, CanonicalSphere) {
  expect_regions(*testing::canonical_embedding(ManifoldKind::sphere), 0.5, 4 * M_PI, "sphere");
}

TEST(AreaRegions, CanonicalTorus) {
  expect_regions(*testing::canonical_embedding(ManifoldKind::torus), 0.8, 6 * M_PI * M_PI, "torus");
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

#include "manifold_uv/surface/area_regions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "generated_meshes.h"
#include "manifold_uv/embed/component_embedding.h"
#include "manifold_uv/error.h"
#include "surface/canonical_surface.h"

namespace manifold_uv {
namespace {

// What a region may be: its area's spread (cv, and min/max in disks π(d/2)²), its roundness
// (AreaRegions::roundness: 1 for a disk, 1.155 for a regular hexagon, 1.414 for a square, about
// 3.2 for the 3:1 strips of the earlier uniform grid), the farthest cell from its centre, and
// the count against area / π(d/2)² (touching disks of diameter d in a hexagonal packing give
// 0.907 of it; 1.2 allows centres about 0.87 d apart).
struct Bounds {
  double cv, roundness_median, roundness_p90, reach, count_low;
};
// The grown (default) seeds measured cv 0.089-0.116, roundness median 1.37-1.42 and p90
// 1.55-1.69, farthest cell 0.65-0.71 d, 1.07-1.11 regions per disk of area, areas 0.68-1.27
// disks on the sphere, the torus and the two embedded quad tori.
constexpr Bounds kGrown{0.15, 1.55, 1.8, 0.75, 0.75};

AreaRegions expect_regions(const Embedding& surface, double d, double area, const char* name,
                           const Bounds& bounds, RegionSeeding seeding = RegionSeeding::grown) {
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
    EXPECT_GE(r.cell_region[c], 0);
    EXPECT_LT(r.cell_region[c], regions);
    const auto& centre = r.cells[r.centre[r.cell_region[c]]].centre.position;
    reach = std::max(reach, (r.cells[c].centre.position - centre).norm());
  }
  const double disk = M_PI * d * d / 4;
  const auto [lo, hi] = std::minmax_element(r.area.begin(), r.area.end());
  std::printf(
      "%s (%s seeds): d %.2f, %zu cells (largest %.4f of pi d^2/10), %d regions "
      "(area / disk %.1f), area mean %.3f disk, min %.2f max %.2f disk, spread %.2f, cv %.3f, "
      "roundness median %.3f p90 %.3f max %.3f, farthest cell %.2f d\n",
      name, seeding == RegionSeeding::grown ? "grown" : "spaced", d, r.cells.size(),
      largest_cell / (M_PI * d * d / 10), regions, area / disk, total / regions / disk, *lo / disk,
      *hi / disk, r.area_spread, r.area_cv, r.roundness_median, r.roundness_p90,
      *std::max_element(r.roundness.begin(), r.roundness.end()), reach / d);
  EXPECT_LT(largest_cell, M_PI * d * d / 10);
  EXPECT_NEAR(total, area, 0.02 * area);  // the cells tile the surface once (midpoint areas)
  EXPECT_LT(r.area_cv, bounds.cv);
  EXPECT_LT(r.roundness_median, bounds.roundness_median);
  EXPECT_LT(r.roundness_p90, bounds.roundness_p90);
  EXPECT_LT(reach, bounds.reach * d);
  EXPECT_GE(regions, bounds.count_low * area / disk);
  EXPECT_LE(regions, 1.2 * area / disk);
  if (seeding == RegionSeeding::grown) {
    EXPECT_GT(*lo, 0.5 * disk);
    EXPECT_LT(*hi, 1.5 * disk);
  }
  return r;
}

TEST(AreaRegions, CanonicalSphere) {
  expect_regions(*testing::canonical_embedding(ManifoldKind::sphere), 0.5, 4 * M_PI, "sphere",
                 kGrown);
}

TEST(AreaRegions, CanonicalTorus) {
  expect_regions(*testing::canonical_embedding(ManifoldKind::torus), 0.8, 6 * M_PI * M_PI, "torus",
                 kGrown);
}

// Seeds d apart make fewer, larger regions, less even on the torus (measured cv 0.09 and 0.19,
// 1.25 and 1.44 disks on average, farthest cell 0.74 and 0.97 d), as round.
constexpr Bounds kSpaced{0.25, 1.55, 1.8, 1.05, 0.5};

TEST(AreaRegions, SpacedSeedsOnTheCanonicalSphere) {
  expect_regions(*testing::canonical_embedding(ManifoldKind::sphere), 0.5, 4 * M_PI, "sphere",
                 kSpaced, RegionSeeding::spaced);
}

TEST(AreaRegions, SpacedSeedsOnTheCanonicalTorus) {
  expect_regions(*testing::canonical_embedding(ManifoldKind::torus), 0.8, 6 * M_PI * M_PI, "torus",
                 kSpaced, RegionSeeding::spaced);
}

// The whole pipeline: a quad torus of radii 3/2 and 1, its map and its spline embedding.
void expect_on_quad_torus(int nu, int nv, double d, const Bounds& bounds) {
  const PolygonMesh mesh = testing::quad_grid(nu, nv, true, true);
  EmbedOptions eo;
  eo.compare_limit = false;
  const MeshEmbedding e = embed(mesh, eo);
  ASSERT_EQ(e.components.size(), 1u);
  ASSERT_TRUE(e.components[0].surface) << e.components[0].failure;
  const std::string name = std::to_string(nu) + " x " + std::to_string(nv) + " quad torus";
  expect_regions(*e.components[0].surface, d, e.components[0].area, name.c_str(), bounds);
}

TEST(AreaRegions, QuadTorus24x12) { expect_on_quad_torus(24, 12, 0.8, kGrown); }
TEST(AreaRegions, QuadTorus48x24) { expect_on_quad_torus(48, 24, 0.8, kGrown); }

// Without relaxation the regions are the greedy step's alone: disks of radius d/2 around
// their centres, so no cell lies beyond d/2 of its centre by more than a cell.
TEST(AreaRegions, GrownSeedsAreDisks) {
  auto torus = testing::canonical_embedding(ManifoldKind::torus);
  RegionOptions o;
  o.spacing = 0.8;
  o.iterations = 0;
  o.centroid_rounds = 0;
  const AreaRegions r = area_regions(*torus, o);
  double widest = 0, reach = 0;
  for (const auto& c : r.cells) widest = std::max(widest, c.radius);
  for (std::size_t c = 0; c < r.cells.size(); ++c)
    reach = std::max(
        reach,
        (r.cells[c].centre.position - r.cells[r.centre[r.cell_region[c]]].centre.position).norm());
  std::printf("torus grown seeds only: %zu regions, cv %.2f, farthest cell %.2f d\n",
              r.centre.size(), r.area_cv, reach / o.spacing);
  EXPECT_LT(reach, o.spacing / 2 + 4 * widest);
}

// The relaxation is what makes the areas even: without it the greedy leftovers stay.
TEST(AreaRegions, RelaxationEvensTheAreas) {
  auto sphere = testing::canonical_embedding(ManifoldKind::sphere);
  RegionOptions o;
  o.spacing = 0.5;
  o.iterations = 0;
  o.centroid_rounds = 0;
  const AreaRegions greedy = area_regions(*sphere, o);
  o.iterations = 20;
  o.centroid_rounds = 5;
  const AreaRegions relaxed = area_regions(*sphere, o);
  std::printf("sphere: greedy %zu regions cv %.3f, relaxed %zu regions cv %.3f\n",
              greedy.centre.size(), greedy.area_cv, relaxed.centre.size(), relaxed.area_cv);
  EXPECT_LT(relaxed.area_cv, 0.5 * greedy.area_cv);
}

TEST(AreaRegions, SameInputSameRegions) {
  auto torus = testing::canonical_embedding(ManifoldKind::torus);
  RegionOptions o;
  o.spacing = 1.2;
  const AreaRegions a = area_regions(*torus, o), b = area_regions(*torus, o);
  EXPECT_EQ(a.cell_region, b.cell_region);
  EXPECT_EQ(a.centre, b.centre);
  EXPECT_EQ(a.area, b.area);
  EXPECT_EQ(a.roundness, b.roundness);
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

TEST(AreaRegions, MedianAndP90) {
  EXPECT_EQ(median_and_p90({}), std::make_pair(0.0, 0.0));
  EXPECT_EQ(median_and_p90({3, 1, 2}), std::make_pair(2.0, 3.0));
  std::vector<double> ten;
  for (int k = 10; k >= 1; --k) ten.push_back(k);
  EXPECT_EQ(median_and_p90(ten), std::make_pair(5.0, 9.0));
}

void expect_refused(const RegionOptions& o, const char* words) {
  auto sphere = testing::canonical_embedding(ManifoldKind::sphere);
  try {
    area_regions(*sphere, o);
    ADD_FAILURE() << "no error for " << words;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(AreaRegions, RejectsBadOptions) {
  RegionOptions o;
  expect_refused(o, "diameter must be positive");  // spacing 0
  o.spacing = -0.5;
  expect_refused(o, "diameter must be positive");
  o.spacing = NAN;
  expect_refused(o, "diameter must be positive");
  // A disk of diameter 4.1 (area 13.2) is larger than the unit sphere (4π = 12.57).
  o.spacing = 4.1;
  expect_refused(o, "larger than the whole surface");
  o.spacing = 0.5;
  o.iterations = -1;
  expect_refused(o, "must not be negative");
  o.iterations = 10;
  o.centroid_rounds = -1;
  expect_refused(o, "must not be negative");
  o.centroid_rounds = 5;
  o.drop_fraction = 0.9;  // not below new_fraction
  expect_refused(o, "drop_fraction < new_fraction");
  o.drop_fraction = 0.7;
  o.cells_per_disk = 2;
  expect_refused(o, "cells_per_disk");
  o.cells_per_disk = 40;
  o.max_cells = 0;
  expect_refused(o, "max_cells");
}

// A diameter the surface only just holds still gives regions.
TEST(AreaRegions, LargestDiameterGivesARegion) {
  auto sphere = testing::canonical_embedding(ManifoldKind::sphere);
  RegionOptions o;
  o.spacing = 3.9;
  const AreaRegions r = area_regions(*sphere, o);
  EXPECT_GE(r.centre.size(), 1u);
  double total = 0;
  for (double a : r.area) total += a;
  EXPECT_NEAR(total, 4 * M_PI, 0.02 * 4 * M_PI);
}

}  // namespace
}  // namespace manifold_uv

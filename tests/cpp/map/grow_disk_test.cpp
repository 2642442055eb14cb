#include "manifold_uv/map/grow_disk.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "manifold_uv/error.h"
#include "map/map_test_support.h"
#include "map/mesh_algorithms_support.h"

namespace manifold_uv {
namespace {

double total_area(const testing::TriangleMesh& m) {
  double a = 0;
  for (const auto& t : m.triangles)
    a +=
        0.5 *
        (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]).norm();
  return a;
}

// Region faces with two edges on the region's boundary against real outside faces (fins),
// and outside faces with two edges on it (chinks).
std::array<int, 2> fins_and_chinks(const HalfedgeMesh& he, const std::vector<char>& in) {
  std::array<int, 2> out{0, 0};
  for (int f = 0; f < he.face_count(); ++f) {
    int across = 0;
    for (int h = he.face_halfedge(f), k = 0; k < 3; h = he.next(h), ++k) {
      const int g = he.face(he.twin(h));
      across += g >= 0 && in[g] != in[f];
    }
    if (across == 2) ++out[in[f] ? 0 : 1];
  }
  return out;
}

void check_disks(const testing::TriangleMesh& m, const std::vector<int>& seeds) {
  const HalfedgeMesh he = m.halfedges();
  const double area = total_area(m);
  for (int seed : seeds)
    for (double fraction : {1.0 / 6, 0.5, 0.97})
      for (bool clean : {false, true}) {
        GrowDiskOptions options;
        options.target_area = fraction * area;
        options.clean_up = clean;
        const GrownDisk disk = grow_disk(he, m.positions, seed, options);
        SCOPED_TRACE(::testing::Message()
                     << "seed " << seed << ", fraction " << fraction << ", clean-up " << clean);
        const RegionTopology topo = region_topology(he, disk.in_disk);
        EXPECT_EQ(topo.euler_characteristic, 1);
        EXPECT_EQ(topo.boundary_loops, 1);
        EXPECT_EQ(topo.pinched_vertices, 0);
        EXPECT_EQ(static_cast<int>(disk.faces.size()),
                  std::count(disk.in_disk.begin(), disk.in_disk.end(), 1));
        double a = 0;
        for (int f : disk.faces) {
          const auto& t = m.triangles[f];
          a += 0.5 * (m.positions[t[1]] - m.positions[t[0]])
                         .cross(m.positions[t[2]] - m.positions[t[0]])
                         .norm();
        }
        EXPECT_NEAR(a, disk.area, 1e-9 * area);
        // The target is reached, less what the clean-up took off (a few faces).
        if (fraction < 0.9) EXPECT_GT(disk.area, 0.9 * options.target_area);
        if (clean) {
          const auto fc = fins_and_chinks(he, disk.in_disk);
          EXPECT_EQ(fc[0], 0) << "fins left";
          EXPECT_EQ(fc[1], 0) << "chinks left";
        }
      }
}

TEST(GrowDisk, StaysADiskOnASphere) {
  check_disks(testing::triangle_mesh(testing::icosphere(3)), {0, 17, 1000});
}

TEST(GrowDisk, StaysADiskOnATorusThoughItWrapsRound) {
  // Grown to nearly all of a torus, a region that closed round a handle would be an annulus.
  check_disks(testing::triangle_mesh(testing::quad_grid(30, 12, true, true)), {0, 200});
}

TEST(GrowDisk, StaysADiskOnAJitteredDiskMesh) {
  const DiskMesh d = testing::grid_disk(16, 0.2, 0.4);
  check_disks({d.positions, d.triangles}, {0, 250});
}

TEST(GrowDisk, FaceTargetAndNearestFirst) {
  const testing::TriangleMesh m = testing::triangle_mesh(testing::icosphere(3));
  GrowDiskOptions options;
  options.target_faces = 100;
  options.clean_up = false;
  const GrownDisk disk = grow_disk(m.halfedges(), m.positions, 0, options);
  EXPECT_EQ(disk.faces.size(), 100u);
  // Grown nearest first on a round sphere: the region is a cap, so every face of it is
  // nearer the seed than the farthest quarter of the region's radius would allow otherwise.
  const Eigen::Vector3d seed = (m.positions[m.triangles[0][0]] + m.positions[m.triangles[0][1]] +
                                m.positions[m.triangles[0][2]]) /
                               3;
  double inside = 0, outside = 1e9;
  for (int f = 0; f < static_cast<int>(m.triangles.size()); ++f) {
    const auto& t = m.triangles[f];
    const double d =
        ((m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3 - seed).norm();
    if (disk.in_disk[f])
      inside = std::max(inside, d);
    else
      outside = std::min(outside, d);
  }
  EXPECT_LT(inside, 2.5 * outside);
}

TEST(GrowDisk, CleanUpRemovesFinsAndFillsChinks) {
  // Small regions of a jittered grid grown without the clean-up have fins or chinks; with it,
  // none, and each count says what was done.
  const DiskMesh d = testing::grid_disk(12, 0.2, 0.3);
  const testing::TriangleMesh m{d.positions, d.triangles};
  const HalfedgeMesh he = m.halfedges();
  int raw_with = 0, removed = 0, filled = 0;
  for (int seed = 20; seed < 260; seed += 7)
    for (int faces : {5, 9, 14, 23, 40}) {
      GrowDiskOptions options;
      options.target_faces = faces;
      options.clean_up = false;
      const GrownDisk raw = grow_disk(he, m.positions, seed, options);
      options.clean_up = true;
      const GrownDisk clean = grow_disk(he, m.positions, seed, options);
      const auto before = fins_and_chinks(he, raw.in_disk),
                 after = fins_and_chinks(he, clean.in_disk);
      raw_with += before[0] + before[1] > 0;
      EXPECT_EQ(after[0] + after[1], 0);
      EXPECT_EQ(clean.fins_removed > 0 || clean.chinks_filled > 0, before[0] + before[1] > 0);
      EXPECT_EQ(static_cast<int>(clean.faces.size()),
                static_cast<int>(raw.faces.size()) + clean.chinks_filled - clean.fins_removed);
      EXPECT_TRUE(clean.in_disk[seed]);
      removed += clean.fins_removed, filled += clean.chinks_filled;
    }
  EXPECT_GT(raw_with, 10);
  EXPECT_GT(removed, 0);
  EXPECT_GT(filled, 0);
}

TEST(GrowDisk, RegionTopologyNamesAnAnnulusAndAPinch) {
  // The whole torus grid minus one row of faces is an annulus: chi 0, two loops.
  const testing::TriangleMesh m = testing::triangle_mesh(testing::quad_grid(8, 6, true, true));
  const HalfedgeMesh he = m.halfedges();
  std::vector<char> in(m.triangles.size(), 1);
  for (int i = 0; i < 16; ++i) in[i] = 0;  // the first row of 8 quads, 2 triangles each
  const RegionTopology t = region_topology(he, in);
  EXPECT_EQ(t.euler_characteristic, 0);
  EXPECT_EQ(t.boundary_loops, 2);
  // Two faces meeting at one vertex only: a pinch.
  std::vector<char> two(m.triangles.size(), 0);
  two[0] = 1;
  for (std::size_t f = 1; f < m.triangles.size(); ++f) {
    int common = 0;
    for (int a : m.triangles[0])
      for (int b : m.triangles[f]) common += a == b;
    if (common == 1) {
      two[f] = 1;
      break;
    }
  }
  EXPECT_EQ(region_topology(he, two).pinched_vertices, 1);
}

TEST(GrowDisk, RefusesBadInput) {
  const DiskMesh d = testing::grid_disk(3, 0);
  const testing::TriangleMesh m{d.positions, d.triangles};
  const HalfedgeMesh he = m.halfedges();
  EXPECT_THROW(grow_disk(he, m.positions, -1), InputError);
  EXPECT_THROW(grow_disk(he, m.positions, 18), InputError);
  EXPECT_THROW(grow_disk(he, {m.positions.begin(), m.positions.end() - 1}, 0), InputError);
  EXPECT_THROW(region_topology(he, std::vector<char>(3, 1)), InputError);
  const HalfedgeMesh quads(testing::quad_grid(2, 2, false, false), std::vector<char>(4, 0));
  EXPECT_THROW(grow_disk(quads, testing::quad_grid(2, 2, false, false).positions, 0), InputError);
}

}  // namespace
}  // namespace manifold_uv

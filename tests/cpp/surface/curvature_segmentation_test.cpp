#include "manifold_uv/surface/curvature_segmentation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "generated_meshes.h"
#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

struct FaceData {
  std::vector<double> K, area;
  std::vector<Eigen::Vector3d> centroid;
};

// Analytic K of the torus of radii 3/2 and 1 at each quad's centroid, and the quad's area.
FaceData torus_faces(const PolygonMesh& m) {
  FaceData d;
  for (int f = 0; f < m.face_count(); ++f) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k = m.face_start[f]; k < m.face_start[f + 1]; ++k)
      c += m.positions[m.corner_vertex[k]];
    c /= m.face_size(f);
    const double cos_theta = std::cos(std::atan2(c.z(), std::hypot(c.x(), c.y()) - 1.5));
    d.K.push_back(cos_theta / (1.5 + cos_theta));
    const auto& p = m.positions;
    const int* v = &m.corner_vertex[m.face_start[f]];
    d.area.push_back(0.5 * ((p[v[2]] - p[v[0]]).cross(p[v[3]] - p[v[1]])).norm());
    d.centroid.push_back(c);
  }
  return d;
}

// Each segment's faces are connected over shared edges.
void expect_connected(const PolygonMesh& m, const Segmentation& s) {
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  for (int f = 0; f < m.face_count(); ++f)
    for (int k = m.face_start[f]; k < m.face_start[f + 1]; ++k) {
      const int n = k + 1 < m.face_start[f + 1] ? k + 1 : m.face_start[f];
      edge_faces[std::minmax(m.corner_vertex[k], m.corner_vertex[n])].push_back(f);
    }
  std::vector<std::vector<int>> adj(m.face_count());
  for (auto& [e, fs] : edge_faces)
    for (int a : fs)
      for (int b : fs)
        if (a != b) adj[a].push_back(b);
  for (int seg = 0; seg < s.segments; ++seg) {
    int start = -1, size = 0;
    for (int f = 0; f < m.face_count(); ++f)
      if (s.face_segment[f] == seg) {
        ++size;
        if (start < 0) start = f;
      }
    ASSERT_GE(start, 0) << "segment " << seg << " is empty";
    std::vector<char> seen(m.face_count(), 0);
    std::vector<int> stack{start};
    seen[start] = 1;
    int reached = 0;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      ++reached;
      for (int g : adj[f])
        if (!seen[g] && s.face_segment[g] == seg) {
          seen[g] = 1;
          stack.push_back(g);
        }
    }
    EXPECT_EQ(reached, size) << "segment " << seg << " is not connected";
  }
}

TEST(CurvatureSegmentation, TorusSplitsOuterFromInner) {
  const PolygonMesh m = testing::quad_grid(48, 24, true, true);
  const FaceData d = torus_faces(m);
  const Segmentation s = segment_by_curvature(m, d.K, d.area);
  std::printf("torus: %d segments, thresholds", s.segments);
  for (double t : s.thresholds) std::printf(" %.3f", t);
  std::printf("\n");
  expect_connected(m, s);
  // Elliptic and hyperbolic faces never share a segment.
  std::vector<int> sign(s.segments, 0);
  for (int f = 0; f < m.face_count(); ++f) {
    const int g = d.K[f] > 0 ? 1 : -1;
    if (sign[s.face_segment[f]] == 0) sign[s.face_segment[f]] = g;
    EXPECT_EQ(sign[s.face_segment[f]], g) << "face " << f;
  }
  // The outer equator (K = 0.4) and the inner one (K = -2) lie in different segments, and each
  // is a whole ring: one segment.
  std::set<int> outer, inner;
  for (int f = 0; f < m.face_count(); ++f) {
    const double rho = std::hypot(d.centroid[f].x(), d.centroid[f].y());
    if (std::abs(d.centroid[f].z()) < 0.15) (rho > 1.5 ? outer : inner).insert(s.face_segment[f]);
  }
  EXPECT_EQ(outer.size(), 1u);
  EXPECT_EQ(inner.size(), 1u);
  EXPECT_NE(*outer.begin(), *inner.begin());
  // Segment means follow their faces: the segment means are ordered like the rings' K.
  EXPECT_GT(s.segment_gaussian[*outer.begin()], 0.3);
  EXPECT_LT(s.segment_gaussian[*inner.begin()], -0.5);
}

// Tiny regions are merged away: no segment below the area fraction.
TEST(CurvatureSegmentation, SmallRegionsAreMerged) {
  const PolygonMesh m = testing::quad_grid(48, 24, true, true);
  FaceData d = torus_faces(m);
  d.K[100] = 50;  // one outlier face would make a segment of its own
  SegmentOptions o;
  o.min_area_fraction = 0.02;
  const Segmentation s = segment_by_curvature(m, d.K, d.area, o);
  double total = 0;
  for (double a : d.area) total += a;
  for (int r = 0; r < s.segments; ++r)
    EXPECT_GE(s.segment_area[r], 0.02 * total) << "segment " << r;
  // Face 100 (ring 2 of the 48 x 24 grid) joined one of its edge neighbours' segments.
  const int seg = s.face_segment[100];
  EXPECT_TRUE(seg == s.face_segment[99] || seg == s.face_segment[101] ||
              seg == s.face_segment[52] || seg == s.face_segment[148]);
  expect_connected(m, s);
}

// Noise on a constant K makes one segment: the unit sphere's K = 1 with ±2% noise.
TEST(CurvatureSegmentation, NoiseOnConstantCurvatureIsOneSegment) {
  const PolygonMesh m = testing::icosphere(3);
  std::vector<double> K, area;
  for (int f = 0; f < m.face_count(); ++f) {
    K.push_back(1 + 0.02 * std::sin(37.0 * f));
    const auto& p = m.positions;
    const int* v = &m.corner_vertex[m.face_start[f]];
    area.push_back(0.5 * (p[v[1]] - p[v[0]]).cross(p[v[2]] - p[v[0]]).norm());
  }
  const Segmentation s = segment_by_curvature(m, K, area);
  EXPECT_EQ(s.segments, 1);
  EXPECT_TRUE(s.thresholds.empty());
}

TEST(CurvatureSegmentation, RejectsBadInput) {
  const PolygonMesh m = testing::quad_grid(8, 4, true, true);
  FaceData d = torus_faces(m);
  std::vector<double> short_K(d.K.begin(), d.K.end() - 1);
  EXPECT_THROW(segment_by_curvature(m, short_K, d.area), InputError);
  auto nan_K = d.K;
  nan_K[3] = NAN;
  EXPECT_THROW(segment_by_curvature(m, nan_K, d.area), InputError);
  auto bad_area = d.area;
  bad_area[2] = -1;
  EXPECT_THROW(segment_by_curvature(m, d.K, bad_area), InputError);
  SegmentOptions o;
  o.classes = 0;
  EXPECT_THROW(segment_by_curvature(m, d.K, d.area, o), InputError);
  o.classes = 4;
  o.contrast = -1;
  EXPECT_THROW(segment_by_curvature(m, d.K, d.area, o), InputError);
  o.contrast = 0.25;
  o.min_area_fraction = 1;
  EXPECT_THROW(segment_by_curvature(m, d.K, d.area, o), InputError);
}

}  // namespace
}  // namespace manifold_uv

#include "manifold_uv/topology/topology.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

#include "generated_meshes.h"
#include "manifold_uv/error.h"
#include "manifold_uv/mesh/triangulation.h"
#include "manifold_uv/topology/hole_capping.h"

namespace manifold_uv {
namespace {

const ComponentTopology& only(const Topology& t) {
  EXPECT_EQ(t.components.size(), 1u);
  return t.components.front();
}

TEST(Topology, SphereTorusAndHigherGenus) {
  const ComponentTopology s = only(analyze(testing::icosphere(2)));
  EXPECT_EQ(s.euler_characteristic, 2);
  EXPECT_EQ(*s.genus, 0);
  EXPECT_EQ(*s.manifold, ManifoldKind::sphere);

  const ComponentTopology t = only(analyze(testing::quad_grid(12, 8, true, true)));
  EXPECT_EQ(t.euler_characteristic, 0);
  EXPECT_EQ(*t.genus, 1);
  EXPECT_EQ(*t.manifold, ManifoldKind::torus);
  EXPECT_EQ(t.faces, 96);
  EXPECT_EQ(t.triangles, 192);
  EXPECT_EQ(t.edges, 192);

  for (int n = 2; n <= 6; ++n) {
    const ComponentTopology c = only(analyze(testing::holed_slab(n)));
    EXPECT_EQ(*c.genus, n);
    EXPECT_EQ(c.euler_characteristic, 2 - 2 * n);
    EXPECT_EQ(*c.manifold, ManifoldKind::n_torus);
    EXPECT_EQ(c.boundary_loops, 0);
  }
}

TEST(Topology, DiskAndCylinder) {
  const ComponentTopology d = only(analyze(testing::quad_grid(5, 4, false, false)));
  EXPECT_EQ(d.boundary_loops, 1);
  EXPECT_EQ(*d.manifold, ManifoldKind::plane);
  EXPECT_EQ(d.loops[0].size(), 18u);
  const ComponentTopology c = only(analyze(testing::quad_grid(8, 3, true, false)));
  EXPECT_EQ(c.boundary_loops, 2);
  EXPECT_EQ(*c.genus, 0);
  EXPECT_EQ(*c.manifold, ManifoldKind::cylinder);
  EXPECT_EQ(c.holes_capped, 0);
  // Capping every loop turns the cylinder into a sphere.
  const ComponentTopology all = only(analyze(testing::quad_grid(8, 3, true, false), CapHoles::all));
  EXPECT_EQ(*all.manifold, ManifoldKind::sphere);
  EXPECT_EQ(all.holes_capped, 2);
}

TEST(Topology, ThreeHolesAreCappedIntoASphere) {
  // A grid with two interior cells removed: genus 0, three loops.
  PolygonMesh m = testing::quad_grid(7, 3, false, false);
  PolygonMesh holed;
  holed.positions = m.positions;
  for (int f = 0; f < m.face_count(); ++f) {
    if (f == 8 || f == 12) continue;  // cells (1,1) and (5,1)
    holed.add_face(std::vector<int>(m.corner_vertex.begin() + m.face_start[f],
                                    m.corner_vertex.begin() + m.face_start[f + 1]));
  }
  const ComponentTopology c = only(analyze(holed));
  EXPECT_EQ(c.boundary_loops, 3);
  EXPECT_EQ(*c.genus, 0);
  EXPECT_EQ(c.holes_capped, 3);
  EXPECT_EQ(*c.manifold, ManifoldKind::sphere);
}

TEST(Topology, MoebiusBandIsReportedNotOrientable) {
  const Topology t = analyze(testing::quad_grid(9, 3, true, false, true));
  const ComponentTopology& c = only(t);
  EXPECT_FALSE(c.orientable);
  EXPECT_FALSE(c.genus.has_value());
  EXPECT_FALSE(c.manifold.has_value());
  EXPECT_EQ(c.boundary_loops, 1);
  EXPECT_EQ(c.euler_characteristic, 0);
  EXPECT_EQ(t.reoriented_faces, 0);
}

TEST(Topology, InconsistentWindingIsRepairedFlippingTheFewerFaces) {
  const PolygonMesh base = testing::icosphere(1);  // 80 faces
  for (int flips : {1, 7, 50}) {
    PolygonMesh m = base;
    for (int f = 0; f < flips; ++f)
      std::reverse(m.corner_vertex.begin() + m.face_start[f],
                   m.corner_vertex.begin() + m.face_start[f + 1]);
    const Topology t = analyze(m);
    EXPECT_EQ(t.reoriented_faces, std::min(flips, 80 - flips));
    EXPECT_EQ(*only(t).genus, 0);
    // After the flips every interior edge is run once each way.
    int count = 0;
    for (int f = 0; f < 80; ++f) count += (t.flipped[f] != (f < flips));
    EXPECT_TRUE(count == 0 || count == 80);
  }
}

TEST(Topology, SeveralComponentsUnreferencedAndZeroAreaFaces) {
  PolygonMesh m = testing::icosphere(0);
  const PolygonMesh torus = testing::quad_grid(6, 4, true, true);
  const int offset = m.vertex_count();
  m.positions.insert(m.positions.end(), torus.positions.begin(), torus.positions.end());
  for (int f = 0; f < torus.face_count(); ++f) {
    std::vector<int> face;
    for (int k = torus.face_start[f]; k < torus.face_start[f + 1]; ++k)
      face.push_back(torus.corner_vertex[k] + offset);
    m.add_face(face);
  }
  m.positions.push_back({9, 9, 9});  // unreferenced
  // A separate sliver: a triangle with collinear corners is a disk of zero area.
  const int s = m.vertex_count();
  m.positions.insert(m.positions.end(), {{0, 0, 5}, {1, 0, 5}, {2, 0, 5}});
  m.add_face({s, s + 1, s + 2});
  const Topology t = analyze(m);
  ASSERT_EQ(t.components.size(), 3u);
  EXPECT_EQ(*t.components[0].genus, 0);
  EXPECT_EQ(*t.components[1].genus, 1);
  EXPECT_EQ(*t.components[2].manifold, ManifoldKind::plane);
  EXPECT_EQ(t.unreferenced_vertices, 1);
  EXPECT_EQ(t.zero_area_faces, 1);
  EXPECT_EQ(t.vertices, m.vertex_count() - 1);
  for (int f = 0; f < m.face_count(); ++f)
    EXPECT_EQ(t.face_component[f], f < 20 ? 0 : f < 44 ? 1 : 2);
}

TEST(Topology, CappedSurfaceIsClosedWithTheSameGenus) {
  for (const PolygonMesh& m :
       {testing::quad_grid(8, 3, true, false), testing::quad_grid(5, 5, false, false)}) {
    const Topology t = analyze(m, CapHoles::all);
    const Triangulation tri = triangulate(m);
    const CappedComponent capped = cap_holes(m, t, 0, tri);
    ASSERT_EQ(capped.virtual_positions.size(),
              static_cast<std::size_t>(t.components[0].boundary_loops));
    // Closed and consistently oriented: every directed edge once, its reverse once.
    std::map<std::pair<int, int>, int> directed;
    for (const auto& tr : capped.triangles)
      for (int k = 0; k < 3; ++k) ++directed[{tr[k], tr[(k + 1) % 3]}];
    for (const auto& [e, n] : directed) {
      EXPECT_EQ(n, 1);
      EXPECT_EQ(directed.count({e.second, e.first}), 1u)
          << "edge " << e.first << "-" << e.second << " is open";
    }
    const long long V = m.vertex_count() + capped.virtual_positions.size();
    const long long E = directed.size() / 2, F = capped.triangles.size();
    EXPECT_EQ(V - E + F, 2);  // genus 0 once capped
  }
}

TEST(Topology, AnalysisIsDeterministic) {
  const PolygonMesh m = testing::holed_slab(3);
  const Topology a = analyze(m), b = analyze(m);
  EXPECT_EQ(a.face_component, b.face_component);
  EXPECT_EQ(a.flipped, b.flipped);
  EXPECT_EQ(a.components[0].loops, b.components[0].loops);
}

// ---- Bad input: each class of error names the offending element.

std::string error_of(const PolygonMesh& m) {
  try {
    analyze(m);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TopologyErrors, NonManifoldEdge) {
  PolygonMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  m.add_face({0, 1, 2});
  m.add_face({1, 0, 3});
  m.add_face({0, 1, 4});
  const std::string e = error_of(m);
  EXPECT_NE(e.find("shared by more than two faces"), std::string::npos) << e;
  EXPECT_NE(e.find("vertices 0 and 1"), std::string::npos) << e;
}

TEST(TopologyErrors, NonManifoldVertex) {
  PolygonMesh m;  // two triangles touching at vertex 0 only (a bow tie)
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  m.add_face({0, 1, 2});
  m.add_face({0, 3, 4});
  const std::string e = error_of(m);
  EXPECT_NE(e.find("more than one fan"), std::string::npos) << e;
  EXPECT_NE(e.find("vertex 0 joins 2"), std::string::npos) << e;
}

TEST(TopologyErrors, RepeatedIndexOutOfRangeNanEmptyAndShortFaces) {
  PolygonMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_NE(error_of(m).find("empty"), std::string::npos);

  PolygonMesh r = m;
  r.add_face({0, 1, 1});
  EXPECT_NE(error_of(r).find("face 0 uses vertex 1 twice"), std::string::npos) << error_of(r);

  PolygonMesh o = m;
  o.add_face({0, 1, 7});
  EXPECT_NE(error_of(o).find("face 0 uses vertex 7, expected 0 <= index < 3"), std::string::npos)
      << error_of(o);
  PolygonMesh neg = m;
  neg.add_face({0, -1, 2});
  EXPECT_NE(error_of(neg).find("out of range"), std::string::npos);

  PolygonMesh n = m;
  n.add_face({0, 1, 2});
  n.positions[2].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of(n).find("NaN or infinite coordinates: 1 (first: 2)"), std::string::npos)
      << error_of(n);
  n.positions[2].y() = std::numeric_limits<double>::infinity();
  EXPECT_NE(error_of(n).find("NaN or infinite"), std::string::npos);

  EXPECT_THROW(PolygonMesh::from_loops(m.positions, {0, 1}, {2}), InputError);
  EXPECT_THROW(PolygonMesh::from_loops(m.positions, {0, 1, 2}, {4}), InputError);
  EXPECT_THROW(cap_holes_from_string("some"), InputError);
}

}  // namespace
}  // namespace manifold_uv

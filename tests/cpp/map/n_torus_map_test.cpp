#include "manifold_uv/map/n_torus_map.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <ctime>

#include "generated_meshes.h"
#include "manifold_uv/atlas/fundamental_polygon.h"
#include "manifold_uv/atlas/n_torus.h"
#include "manifold_uv/error.h"
#include "manifold_uv/map/inverse_map.h"
#include "manifold_uv/map/parameterization.h"
#include "manifold_uv/topology/topology.h"
#include "map/map_test_support.h"

namespace manifold_uv {
namespace {

using testing::triangle_list;

TEST(HyperbolicTriangle, AreaAndOrientation) {
  // The triangle of three corners of the regular 4n-gon round its centre... simpler: an
  // ideal-like check: a tiny triangle's area is ~ 4x its Euclidean area at the origin, and
  // the whole polygon split into 4n triangles from its centre sums to 4π(n − 1).
  for (int n = 2; n <= 4; ++n) {
    const FundamentalPolygon p(n);
    double sum = 0;
    for (int i = 0; i < p.edge_count(); ++i)
      sum += hyperbolic_triangle_area(0.0, p.corner(i), p.corner((i + 1) % p.edge_count()));
    EXPECT_NEAR(sum, p.area(), 1e-12 * p.area());
  }
  const double e = 1e-4;
  EXPECT_NEAR(hyperbolic_triangle_area(0.0, e, Complex(0, e)), 4 * 0.5 * e * e, 1e-12);
  EXPECT_LT(hyperbolic_triangle_area(0.0, Complex(0, e), e), 0);
  EXPECT_GT(klein_signed_area2(0.0, e, Complex(0, e)), 0);
  // Crowded far from the origin (femur's shaft: sides of 1e-10): the area form there is
  // 4 / (1 − |z|²)² times the Euclidean one, to the triangle's relative size; π minus the
  // angle sum would cancel to round-off (1e-16 absolute against an area of 1e-20).
  const Complex z0(0.5, 0.3125);  // dyadic, so the corners below are exact
  const double h = std::ldexp(1.0, -33), scale = 4 / std::pow(1 - std::norm(z0), 2);
  const double tiny = hyperbolic_triangle_area(z0, z0 + h, z0 + Complex(0, h));
  EXPECT_NEAR(tiny, scale * 0.5 * h * h, 1e-8 * scale * h * h);
  EXPECT_LT(hyperbolic_triangle_area(z0, z0 + Complex(0, h), z0 + h), 0);
  // Agrees with π minus the Poincaré angles on a large triangle.
  const Complex a(0.1, -0.6), b(0.7, 0.2), c(-0.4, 0.5);
  auto angle = [](Complex p, Complex q, Complex r) {
    const Complex mq = (q - p) / (1.0 - std::conj(p) * q), mr = (r - p) / (1.0 - std::conj(p) * r);
    return std::abs(std::arg(mr / mq));
  };
  EXPECT_NEAR(hyperbolic_triangle_area(a, b, c),
              M_PI - angle(a, b, c) - angle(b, c, a) - angle(c, a, b), 1e-13);
}

TEST(NTorusMap, GeneratedGenus2To6) {
  for (int genus = 2; genus <= 6; ++genus) {
    const PolygonMesh m = testing::subdivided_slab(genus, 2);
    const auto t0 = std::chrono::steady_clock::now();
    const NTorusMap map = n_torus_map(m.positions, triangle_list(m));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const FundamentalPolygon polygon(genus);
    // Tutte's guarantee on the refined disk, for every genus; the input triangles after the
    // relaxation (the equivariant harmonic map, converged), for every genus too.
    EXPECT_EQ(map.refined_flipped, 0) << "genus " << genus;
    EXPECT_TRUE(map.relax_converged) << "genus " << genus;
    EXPECT_EQ(map.flipped, 0) << "genus " << genus;
    EXPECT_LE(map.area_rms, map.area_rms_before) << "genus " << genus;
    EXPECT_TRUE(map.relaxed) << "genus " << genus;
    EXPECT_NEAR(map.area, polygon.area(), 1e-8 * polygon.area()) << "genus " << genus;
    if (genus == 6) {
      // The cut's lifts are far there (the two halves of an input edge disagree by 3e-6, past
      // kNTorusFarLiftError: refined chains cross the loops up to 6 times), so the harmonic
      // map is solved on the refined surface first with every vertex kept in the central
      // polygon; it was 38 folds before that (measured: 0 now).
      EXPECT_GT(map.lift_error, kNTorusFarLiftError);
      EXPECT_GT(map.refined_relax_iterations, 0);
      EXPECT_TRUE(map.refined_relax_converged);
    } else {
      EXPECT_EQ(map.refined_relax_iterations, 0) << "genus " << genus;
    }
    EXPECT_LT(map.seam_error, 1e-9);
    // Canonical points inside the central polygon.
    for (int v = 0; v < m.vertex_count(); ++v)
      ASSERT_TRUE(polygon.contains(map.vertex[v], 1e-9)) << v;
    // Twin seam copies: deck(position) is the vertex's canonical point.
    for (std::size_t x = 0; x < map.disk.vertex_of.size(); ++x)
      ASSERT_LT(
          std::abs(map.deck[x](map.disk_position[x]) - map.disk_position[map.disk.vertex_of[x]]),
          1e-9);
    std::printf(
        "genus %d: flipped after Tutte %d, relaxed %d (%d Newton steps), final %d; %d triangles "
        "-> %zu refined, %d dividing edges, %d+%d moves, area %.12f / %.12f, seam %.2e, lift %.2e, "
        "area rms %.3f -> %.3f (%d of %d rounds), %.3f s\n",
        genus, map.tutte_flipped, map.relaxed_flipped, map.relax_iterations, map.flipped,
        m.face_count(), map.schema.triangles.size(), map.dividing_edges, map.schema.vertex_moves,
        map.schema.word_moves, map.area, polygon.area(), map.seam_error, map.lift_error,
        map.area_rms_before, map.area_rms, map.area_rounds_kept, map.area_rounds_tried, seconds);
  }
}

// Genus 7 and 8: the loops' vertex moves used to hand corners back and forth between two
// vertices on genus 8 (no result within 200 s); now both map bijectively in seconds.
TEST(NTorusMap, GeneratedGenus7And8) {
  for (int genus = 7; genus <= 8; ++genus) {
    const PolygonMesh m = testing::subdivided_slab(genus, 2);
    const std::clock_t c0 = std::clock();
    const NTorusMap map = n_torus_map(m.positions, triangle_list(m));
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const FundamentalPolygon polygon(genus);
    EXPECT_EQ(map.schema.genus, genus);
    EXPECT_EQ(map.refined_flipped, 0) << "genus " << genus;
    EXPECT_TRUE(map.relax_converged) << "genus " << genus;
    EXPECT_EQ(map.flipped, 0) << "genus " << genus;
    EXPECT_NEAR(map.area, polygon.area(), 1e-8 * polygon.area()) << "genus " << genus;
    EXPECT_LT(map.seam_error, 1e-9) << "genus " << genus;
    for (int v = 0; v < m.vertex_count(); ++v)
      ASSERT_TRUE(polygon.contains(map.vertex[v], 1e-9)) << "genus " << genus << " vertex " << v;
    for (std::size_t x = 0; x < map.disk.vertex_of.size(); ++x)
      ASSERT_LT(
          std::abs(map.deck[x](map.disk_position[x]) - map.disk_position[map.disk.vertex_of[x]]),
          1e-9);
    // Well under a minute of CPU (measured 4-7 s); the cycling moves never finished.
    EXPECT_LT(cpu, 60) << "genus " << genus;
    std::printf(
        "genus %d: %d triangles -> %zu refined, %d+%d moves, flipped after Tutte %d, final %d, "
        "area %.12f / %.12f, seam %.2e, lift %.2e, %.2f s CPU\n",
        genus, m.face_count(), map.schema.triangles.size(), map.schema.vertex_moves,
        map.schema.word_moves, map.tutte_flipped, map.flipped, map.area, polygon.area(),
        map.seam_error, map.lift_error, cpu);
  }
}

PolygonMesh cgal_mesh(const std::string& name) {
  const std::string dir = testing::cgal_meshes_dir();
  if (dir.empty()) throw std::runtime_error("tests/cgal_data.py could not extract CGAL's meshes");
  return testing::read_off_for_tests(dir + "/" + name);
}

// Smallest ratio of an input triangle's hyperbolic area to its share of the polygon (its mesh
// area over the mesh's, times 4π(n − 1)), from the final connected copies.
double smallest_area_ratio(const PolygonMesh& m, const NTorusMap& map, int& which) {
  const auto tris = triangle_list(m);
  double total = 0;
  std::vector<double> mesh(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const auto& v = tris[t];
    mesh[t] =
        0.5 *
        (m.positions[v[1]] - m.positions[v[0]]).cross(m.positions[v[2]] - m.positions[v[0]]).norm();
    total += mesh[t];
  }
  const double polygon_area = FundamentalPolygon(map.schema.genus).area();
  double smallest = INFINITY;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const auto& z = map.corners[t];
    const double r = hyperbolic_triangle_area(z[0], z[1], z[2]) / (mesh[t] / total * polygon_area);
    if (r < smallest) smallest = r, which = static_cast<int>(t);
  }
  return smallest;
}

TEST(NTorusMap, FemurShaftIsSpreadByTheAreaReweighting) {
  const PolygonMesh m = testing::triangulated(cgal_mesh("femur.off"));
  const NTorusMap map = n_torus_map(m.positions, triangle_list(m));
  int which = -1;
  const double smallest = smallest_area_ratio(m, map, which);
  std::printf(
      "femur: flipped Tutte %d, relaxed %d, final %d; area rms %.3f -> %.3f, max |log r| %.2f -> "
      "%.2f, rounds %d of %d kept, %d Newton steps; smallest area ratio %.3e (triangle %d); "
      "area %.12f, seam %.2e, lift %.2e\n",
      map.tutte_flipped, map.relaxed_flipped, map.flipped, map.area_rms_before, map.area_rms,
      map.area_log_max_before, map.area_log_max, map.area_rounds_kept, map.area_rounds_tried,
      map.relax_iterations, smallest, which, map.area, map.seam_error, map.lift_error);
  // Every triangle positive (the crowded shaft included: the area from exact differences), the
  // areas summing to 4π, the seams and the two halves of every edge agreeing.
  EXPECT_EQ(map.flipped, 0);
  EXPECT_GT(smallest, 0);
  EXPECT_NEAR(map.area, 4 * M_PI, 1e-9 * 4 * M_PI);
  EXPECT_LT(map.seam_error, 1e-9);
  EXPECT_LT(map.lift_error, 1e-9);
  // The re-weighting lowered the area RMS (measured 9.53 -> 6.20); the figure is recomputed
  // here from the final copies. The shaft is still crowded (smallest ratio 1.5e-19).
  const auto tris = triangle_list(m);
  double sum = 0, weight = 0, total = 0;
  std::vector<double> mesh(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const auto& v = tris[t];
    mesh[t] =
        0.5 *
        (m.positions[v[1]] - m.positions[v[0]]).cross(m.positions[v[2]] - m.positions[v[0]]).norm();
    total += mesh[t];
  }
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const auto& z = map.corners[t];
    const double share = mesh[t] / total * 4 * M_PI;
    const double l = std::log(hyperbolic_triangle_area(z[0], z[1], z[2]) / share);
    sum += share * l * l;
    weight += share;
  }
  EXPECT_NEAR(std::sqrt(sum / weight), map.area_rms, 1e-6 * map.area_rms);
  EXPECT_GT(map.area_rounds_kept, 0);
  EXPECT_LT(map.area_rms, 0.7 * map.area_rms_before);
}

TEST(NTorusMap, RejectsGenusBelowTwo) {
  const PolygonMesh torus = testing::triangulated(testing::quad_grid(8, 6, true, true));
  EXPECT_THROW(n_torus_map(torus.positions, triangle_list(torus)), InputError);
}

TEST(NTorusMap, RejectsNonFinitePositions) {
  PolygonMesh m = testing::subdivided_slab(2, 1);
  m.positions[5].y() = std::nan("");
  try {
    n_torus_map(m.positions, triangle_list(m));
    ADD_FAILURE() << "a NaN position was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 5 "), std::string::npos) << e.what();
  }
}

TEST(NTorusMap, SaysWhichPointIsNotFinite) {
  // No NaN leaves the map silently (couplingdown's overflowing lifts gave one): the last check
  // names the vertex or the triangle corner.
  const PolygonMesh m = testing::subdivided_slab(2, 1);
  const NTorusMap map = n_torus_map(m.positions, triangle_list(m));
  EXPECT_NO_THROW(check_finite_map(map));
  auto message = [](const NTorusMap& broken) {
    try {
      check_finite_map(broken);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  NTorusMap a = map;
  a.vertex[7] = Complex(std::nan(""), 0);
  EXPECT_NE(message(a).find("vertex 7 "), std::string::npos) << message(a);
  NTorusMap b = map;
  b.corners[11][2] = Complex(0, INFINITY);
  EXPECT_NE(message(b).find("corner 2 of triangle 11 "), std::string::npos) << message(b);
}

TEST(NTorusParameterize, Genus2EndToEnd) {
  const PolygonMesh m = testing::subdivided_slab(2, 2);
  const Parameterization r = parameterize(m);
  ASSERT_EQ(r.components.size(), 1u);
  const ComponentMap& c = r.components[0];
  EXPECT_EQ(c.manifold, ManifoldKind::n_torus);
  EXPECT_TRUE(c.bijective) << c.failure;
  EXPECT_EQ(c.flipped_faces, 0);
  EXPECT_EQ(c.faces_without_chart, 0);
  ASSERT_TRUE(c.loops_length);
  EXPECT_GT(*c.loops_length, 0);
  const NTorusAtlas atlas(2);
  // Orientation in the Klein model; chart positions agree with the canonical points.
  for (std::size_t t = 0; t < c.triangles.size(); ++t) {
    const auto& z = c.corner_canonical[t];
    EXPECT_GT(klein_signed_area2({z[0].x(), z[0].y()}, {z[1].x(), z[1].y()}, {z[2].x(), z[2].y()}),
              0);
    const int ch = c.triangle_chart[t];
    ASSERT_GE(ch, 0);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d P = atlas.chart_to_canonical(ch, c.corner_st[t][k]).value;
      const Complex want(z[k].x(), z[k].y());
      const Complex rep = atlas.polygon().reduction(want)(want);
      EXPECT_LT(std::abs(Complex(P.x(), P.y()) - rep), 1e-9);
    }
  }
  // Locate round trip: each vertex's canonical point and triangle centroids (Klein).
  int found = 0;
  for (std::size_t t = 0; t < c.triangles.size(); t += 7) {
    Complex k(0.0);
    for (int i = 0; i < 3; ++i)
      k += poincare_to_klein({c.corner_canonical[t][i].x(), c.corner_canonical[t][i].y()});
    const Complex p = klein_to_poincare(k / 3.0);
    const auto [tri, bary] = c.inverse->locate({p.real(), p.imag(), 0});
    ASSERT_EQ(tri, static_cast<int>(t));
    EXPECT_NEAR(bary.x(), 1.0 / 3, 1e-9);
    EXPECT_NEAR(bary.y(), 1.0 / 3, 1e-9);
    ++found;
  }
  EXPECT_GT(found, 10);
  EXPECT_GT(c.distortion.conformal_mean, 1);
  EXPECT_TRUE(std::isfinite(c.distortion.area_rms));
}

}  // namespace
}  // namespace manifold_uv

namespace manifold_uv {
namespace {

TEST(HyperbolicDistortion, IsometricTriangleIsIdeal) {
  // A small triangle at the origin of the Poincaré disk and the mesh triangle of its hyperbolic
  // side lengths: no distortion. An image corner on the unit circle is refused.
  const double e = 1e-3;
  const std::array<Eigen::Vector3d, 3> image{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(e, 0, 0),
                                             Eigen::Vector3d(0, e, 0)};
  const double a = hyperbolic_distance(0.0, e);
  const std::array<Eigen::Vector3d, 3> mesh{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(a, 0, 0),
                                            Eigen::Vector3d(0, a, 0)};
  const Distortion d = hyperbolic_distortion({mesh}, {image}, 0);
  EXPECT_NEAR(d.conformal_max, 1, 1e-5);
  EXPECT_NEAR(d.area_max, 1, 1e-12);
  const std::array<Eigen::Vector3d, 3> outside{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0),
                                               Eigen::Vector3d(0, e, 0)};
  EXPECT_THROW(hyperbolic_distortion({mesh}, {outside}, 0), InputError);
}

TEST(HyperbolicDistortion, ANeedleKeepsItsArea) {
  // Crowded like turbine's triangles: sides of about 5, area 1e-13, where b² − x² is below the
  // round-off of b². The flat stand-in takes its height from the exact area, so the figures
  // stay finite (they were NaN).
  const Complex z0(0.0), z1(0.98), z2 = Complex(0.98, 1e-15) + 0.5 * (z0 - Complex(0.98));
  const double area = hyperbolic_triangle_area(z0, z1, z2);
  ASSERT_GT(area, 0);
  ASSERT_LT(area, 1e-12);
  const std::array<Eigen::Vector3d, 3> mesh{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0),
                                            Eigen::Vector3d(0, 1, 0)};
  const std::array<Eigen::Vector3d, 3> image{Eigen::Vector3d(z0.real(), z0.imag(), 0),
                                             Eigen::Vector3d(z1.real(), z1.imag(), 0),
                                             Eigen::Vector3d(z2.real(), z2.imag(), 0)};
  const Distortion d = hyperbolic_distortion({mesh, mesh}, {image, image}, 0);
  EXPECT_TRUE(std::isfinite(d.conformal_mean)) << d.conformal_mean;
  EXPECT_TRUE(std::isfinite(d.conformal_max));
  EXPECT_TRUE(std::isfinite(d.stretch_l2));
  EXPECT_GT(d.conformal_max, 1e6);  // a needle is far from conformal
}

}  // namespace
}  // namespace manifold_uv

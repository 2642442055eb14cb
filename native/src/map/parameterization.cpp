#include "manifold_uv/map/parameterization.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <random>
#include <cmath>
#include <limits>

#include "manifold_uv/error.h"
#include "manifold_uv/map/convex_sphere_map.h"
#include "manifold_uv/map/inverse_map.h"
#include "manifold_uv/map/edge_split.h"
#include "manifold_uv/map/periodic_harmonic_map.h"
#include "manifold_uv/map/periodic_strip_map.h"
#include "manifold_uv/map/plane_builder.h"
#include "manifold_uv/map/symmetric_weights.h"
#include "manifold_uv/map/validity.h"
#include "manifold_uv/mesh/triangulation.h"
#include "manifold_uv/topology/hole_capping.h"
#include "manifold_uv/topology/homology_basis.h"

namespace manifold_uv {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double signed_area(const std::array<Eigen::Vector2d, 3>& t) {
  const Eigen::Vector2d a = t[1] - t[0], b = t[2] - t[0];
  return 0.5 * (a.x() * b.y() - a.y() * b.x());
}

// The capped triangles of one component over compact local vertices (the component's input
// vertices first, in order of first use, then the virtual cap vertices).
struct LocalSurface {
  PolygonMesh mesh;
  std::vector<int> input_vertex;  // local -> input vertex, -1 for a virtual one
  CappedComponent capped;
};

LocalSurface local_surface(const PolygonMesh& mesh, const Topology& topo, int component,
                           const Triangulation& triangulation) {
  LocalSurface s;
  s.capped = cap_holes(mesh, topo, component, triangulation);
  std::vector<int> local(mesh.vertex_count() + s.capped.virtual_positions.size(), -1);
  for (const auto& t : s.capped.triangles) {
    std::vector<int> face(3);
    for (int k = 0; k < 3; ++k) {
      int& l = local[t[k]];
      if (l < 0) {
        l = static_cast<int>(s.input_vertex.size());
        const bool real = t[k] < mesh.vertex_count();
        s.input_vertex.push_back(real ? t[k] : -1);
        s.mesh.positions.push_back(real ? mesh.positions[t[k]] : s.capped.virtual_positions[t[k] - mesh.vertex_count()]);
      }
      face[k] = l;
    }
    s.mesh.add_face(face);
  }
  return s;
}

// The local surface's triangles are already wound as their component's orientation says.
HalfedgeMesh oriented_halfedges(const PolygonMesh& mesh) {
  return HalfedgeMesh(mesh, std::vector<char>(mesh.face_count(), 0));
}

// Per capped triangle, its corners as one connected copy in the map's coordinates: chart
// (u, v) for plane, cylinder and torus (the cover, so possibly outside [0,1)), points on the
// sphere for the sphere.
struct Images {
  std::vector<std::array<Eigen::Vector3d, 3>> corners;
  std::vector<Eigen::Vector3d> vertex;  // per local vertex, canonical
};

Eigen::Vector3d torus_point(double u, double v) {
  const double th = 2 * M_PI * u, ph = 2 * M_PI * v;
  return {(1.5 + std::cos(th)) * std::cos(ph), (1.5 + std::cos(th)) * std::sin(ph), std::sin(th)};
}

// Chart c of the 3 x 3 torus atlas (or the 3 cylinder charts, with wrap_t false) holding a
// connected cover triangle, with its corners' (s, t); the most central chart wins.
bool periodic_chart(const std::array<Eigen::Vector3d, 3>& cover, int c, bool wrap_t,
                    std::array<Eigen::Vector2d, 3>& st, double& margin) {
  const double a = (c % 3) / 3.0, b = (c / 3) / 3.0;
  double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
  for (const auto& p : cover) umin = std::min(umin, p.x()), umax = std::max(umax, p.x()), vmin = std::min(vmin, p.y()), vmax = std::max(vmax, p.y());
  // The window [a + n, a + n + 2/3] holding [umin, umax]: n from the triangle's middle.
  const double n = std::floor(0.5 * (umin + umax) - a - 1.0 / 3 + 0.5);
  const double m = wrap_t ? std::floor(0.5 * (vmin + vmax) - b - 1.0 / 3 + 0.5) : 0;
  const double tb = wrap_t ? b + m : 0, tscale = wrap_t ? 1.5 : 1.0;
  margin = 1e300;
  for (int k = 0; k < 3; ++k) {
    st[k] = {1.5 * (cover[k].x() - a - n), tscale * (cover[k].y() - tb)};
    margin = std::min({margin, st[k].x(), 1 - st[k].x()});
    if (wrap_t) margin = std::min({margin, st[k].y(), 1 - st[k].y()});
  }
  return margin >= 0;
}

struct Built {
  Images images;
  std::vector<int> triangle_chart;
  std::vector<std::array<Eigen::Vector2d, 3>> corner_st;
  bool valid = false;
  int flipped = 0;
  std::string failure;
  std::optional<double> loops_length;
};

void assign_periodic_charts(const Atlas& atlas, bool wrap_t, Built& b) {
  const int T = static_cast<int>(b.images.corners.size());
  b.triangle_chart.assign(T, -1);
  b.corner_st.assign(T, {});
  for (int t = 0; t < T; ++t) {
    double best = -1;
    for (int c = 0; c < atlas.chart_count(); ++c) {
      std::array<Eigen::Vector2d, 3> st;
      double margin;
      if (periodic_chart(b.images.corners[t], c, wrap_t, st, margin) && margin > best)
        best = margin, b.triangle_chart[t] = c, b.corner_st[t] = st;
    }
  }
}

void assign_sphere_charts(const Atlas& atlas, Built& b) {
  const int T = static_cast<int>(b.images.corners.size());
  b.triangle_chart.assign(T, -1);
  b.corner_st.assign(T, {});
  for (int t = 0; t < T; ++t) {
    double best = -1;
    for (int c = 0; c < atlas.chart_count(); ++c) {
      std::array<Eigen::Vector2d, 3> st;
      double margin = 1e300;
      bool held = true;
      for (int k = 0; k < 3 && held; ++k) {
        const auto jet = atlas.canonical_to_chart(c, b.images.corners[t][k]);
        if (!jet) held = false;
        else st[k] = jet->value, margin = std::min({margin, st[k].x(), 1 - st[k].x(), st[k].y(), 1 - st[k].y()});
      }
      if (held && margin > best) best = margin, b.triangle_chart[t] = c, b.corner_st[t] = st;
    }
  }
}

Built build_torus(const LocalSurface& s, const Atlas& atlas, double diagonal) {
  Built b;
  const HalfedgeMesh he = oriented_halfedges(s.mesh);
  const HomologyBasis basis = homology_basis(he, s.mesh.positions);
  const PeriodicMap map = periodic_harmonic_map(he, basis, symmetric_mean_value_weights(he, s.mesh.positions));
  b.loops_length = basis.total_length / diagonal;
  b.images.vertex.resize(s.mesh.vertex_count());
  for (int v = 0; v < s.mesh.vertex_count(); ++v) b.images.vertex[v] = torus_point(map.position[v].x(), map.position[v].y());
  double area = 0;
  for (int f = 0; f < he.face_count(); ++f) {
    // The face's corners in its own order (face f of s.mesh starts at corner 3f).
    const auto cover = cover_triangle(he, map, f);
    const int first = he.face_halfedge(f) - s.mesh.face_start[f];
    std::array<Eigen::Vector3d, 3> corners;
    for (int k = 0; k < 3; ++k) corners[(first + k) % 3] = {cover[k].x(), cover[k].y(), 0};
    b.images.corners.push_back(corners);
    const double a = signed_area(cover);
    if (!(a > 0)) ++b.flipped;
    area += a;
  }
  assign_periodic_charts(atlas, true, b);
  b.valid = b.flipped == 0 && std::abs(area - 1) < 1e-9;
  if (!b.valid)
    b.failure = std::to_string(b.flipped) + " faces not positive in the torus's cover, area " + std::to_string(area);
  return b;
}

// The annulus onto the flat cylinder; same-rim edges are split first (their midpoints become
// interior vertices of the solve only: outputs stay on the input triangles).
Built build_cylinder(const LocalSurface& s, const Atlas& atlas) {
  Built b;
  DiskMesh annulus;
  annulus.positions = s.mesh.positions;
  for (int f = 0; f < s.mesh.face_count(); ++f)
    annulus.triangles.push_back({s.mesh.corner_vertex[3 * f], s.mesh.corner_vertex[3 * f + 1], s.mesh.corner_vertex[3 * f + 2]});
  for (int v = 0; v < annulus.vertex_count(); ++v) annulus.vertex_input.push_back(v), annulus.vertex_parents.push_back({-1, -1});
  for (int t = 0; t < annulus.triangle_count(); ++t) {
    annulus.triangle_input.push_back(t);
    annulus.triangle_bary.push_back({Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()});
  }
  {
    const HalfedgeMesh he = oriented_halfedges(s.mesh);
    std::vector<std::array<int, 2>> split;
    for (int h : same_rim_edges(he)) split.push_back({he.tail(h), he.head(h)});
    if (!split.empty()) annulus = split_edges(annulus, split);
  }
  PolygonMesh solve_mesh;
  solve_mesh.positions = annulus.positions;
  for (const auto& t : annulus.triangles) solve_mesh.add_face({t[0], t[1], t[2]});
  const HalfedgeMesh he = oriented_halfedges(solve_mesh);
  PeriodicMap map = periodic_strip_map(he, solve_mesh.positions, symmetric_mean_value_weights(he, solve_mesh.positions));
  double area = 0;
  for (int f = 0; f < he.face_count(); ++f) area += signed_area(cover_triangle(he, map, f));
  if (area < 0) {  // mirror s so that the map keeps the orientation, then wrap into [0,1)
    std::vector<int> cell(map.position.size(), 0);
    for (std::size_t v = 0; v < map.position.size(); ++v) {
      double& x = map.position[v].x();
      x = -x;
      if (x < 0) x += 1, cell[v] = -1;
    }
    for (int h = 0; h < he.halfedge_count(); ++h)
      map.shift[h].x() = -map.shift[h].x() + cell[he.head(h)] - cell[he.tail(h)];
    area = -area;
  }
  for (int f = 0; f < he.face_count(); ++f)
    if (!(signed_area(cover_triangle(he, map, f)) > 0)) ++b.flipped;
  // Outputs on the input triangles: the corners' nearest copies in the cover.
  b.images.vertex.resize(s.mesh.vertex_count());
  for (int v = 0; v < s.mesh.vertex_count(); ++v) {
    const Eigen::Vector2d& p = map.position[v];
    b.images.vertex[v] = {std::cos(2 * M_PI * p.x()), p.y() - 0.5, std::sin(2 * M_PI * p.x())};
  }
  for (int f = 0; f < s.mesh.face_count(); ++f) {
    std::array<Eigen::Vector3d, 3> c;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d& p = map.position[s.mesh.corner_vertex[3 * f + k]];
      c[k] = {p.x(), p.y(), 0};
      if (k > 0) c[k].x() -= std::round(c[k].x() - c[0].x());
    }
    b.images.corners.push_back(c);
  }
  assign_periodic_charts(atlas, false, b);
  b.valid = b.flipped == 0 && std::abs(area - 1) < 1e-9;
  if (!b.valid)
    b.failure = std::to_string(b.flipped) + " faces not positive in the cylinder's cover, area " + std::to_string(area);
  return b;
}

Built build_sphere(const LocalSurface& s, const Atlas& atlas) {
  Built b;
  const HalfedgeMesh he = oriented_halfedges(s.mesh);
  const SphereMapResult map = convex_sphere_map(he, symmetric_mean_value_weights(he, s.mesh.positions));
  b.images.vertex = map.position;
  double solid = 0;
  for (int f = 0; f < s.mesh.face_count(); ++f) {
    std::array<Eigen::Vector3d, 3> p;
    for (int k = 0; k < 3; ++k) p[k] = map.position[s.mesh.corner_vertex[3 * f + k]];
    b.images.corners.push_back(p);
    // Orientation in difference form, exact enough for tiny triangles.
    if (!(p[0].dot((p[1] - p[0]).cross(p[2] - p[0])) > 0)) ++b.flipped;
    solid += 2 * std::atan2(p[0].dot(p[1].cross(p[2])), 1 + p[0].dot(p[1]) + p[1].dot(p[2]) + p[2].dot(p[0]));
  }
  assign_sphere_charts(atlas, b);
  // On a coarse mesh a triangle's corners can be too far apart for any one chart; a rotation
  // of the sphere keeps the map valid, so try a fixed sequence of them and keep the best.
  auto without_chart = [](const Built& x) { return std::count(x.triangle_chart.begin(), x.triangle_chart.end(), -1); };
  if (without_chart(b) > 0 && b.images.corners.size() <= 20000) {
    std::mt19937_64 rng(20030512);
    std::normal_distribution<double> normal;
    Built best = b;
    const int trials = static_cast<int>(std::clamp<std::size_t>(2000000 / b.images.corners.size(), 64, 8192));
    for (int trial = 0; trial < trials && without_chart(best) > 0; ++trial) {
      const Eigen::Matrix3d R = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized().toRotationMatrix();
      Built r = b;
      for (auto& v : r.images.vertex) v = R * v;
      for (auto& t : r.images.corners)
        for (auto& p : t) p = R * p;
      assign_sphere_charts(atlas, r);
      if (without_chart(r) < without_chart(best)) best = std::move(r);
    }
    b = std::move(best);
  }
  b.valid = b.flipped == 0 && std::abs(solid - 4 * M_PI) < 1e-9;
  if (!b.valid)
    b.failure = std::to_string(b.flipped) + " faces fold on the sphere (solid angles sum to " +
                std::to_string(solid / M_PI) + "π); the convex map lost precision (long limbs?)";
  return b;
}

}  // namespace

Parameterization parameterize(const PolygonMesh& mesh, const MapOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const Topology topo = analyze(mesh, options.cap_holes);
  for (std::size_t c = 0; c < topo.components.size(); ++c)
    if (!topo.components[c].orientable)
      throw InputError("component " + std::to_string(c) + " is not orientable: no manifold of this library fits it");
  const Triangulation triangulation = triangulate(mesh);
  const double diagonal = bounding_diagonal(mesh);
  const double zero_area = kZeroAreaTolerance * diagonal * diagonal;

  Parameterization result;
  result.face_component = topo.face_component;
  result.face_partition.assign(mesh.face_count(), -1);
  std::vector<Eigen::Vector2d> corner_chart_uv(mesh.corner_count(), Eigen::Vector2d::Zero());
  std::vector<int> face_group(mesh.face_count(), -1);
  int group_base = 0;

  for (std::size_t ci = 0; ci < topo.components.size(); ++ci) {
    const auto t0 = std::chrono::steady_clock::now();
    const ComponentTopology& ct = topo.components[ci];
    ComponentMap cm;
    cm.manifold = *ct.manifold;
    cm.genus = *ct.genus;
    cm.holes_capped = ct.holes_capped;
    const std::unique_ptr<Atlas> atlas = make_atlas(cm.manifold, cm.genus);
    cm.charts = atlas->chart_count();
    const LocalSurface s = local_surface(mesh, topo, static_cast<int>(ci), triangulation);

    Built b;
    if (cm.manifold == ManifoldKind::plane) {
      const PlaneMap plane = build_plane_map(make_disk(mesh, topo, static_cast<int>(ci), triangulation));
      const PlanarValidity validity = check_unit_square_map(plane.disk, plane.uv);
      std::vector<int> disk_of_input(mesh.vertex_count(), -1);
      for (int d = 0; d < plane.disk.vertex_count(); ++d)
        if (plane.disk.vertex_input[d] >= 0) disk_of_input[plane.disk.vertex_input[d]] = d;
      b.images.vertex.resize(s.mesh.vertex_count());
      for (int v = 0; v < s.mesh.vertex_count(); ++v) {
        const int d = disk_of_input[s.input_vertex[v]];
        b.images.vertex[v] = {plane.uv(d, 0), plane.uv(d, 1), 0};
      }
      for (int f = 0; f < s.mesh.face_count(); ++f) {
        std::array<Eigen::Vector3d, 3> p;
        for (int k = 0; k < 3; ++k) p[k] = b.images.vertex[s.mesh.corner_vertex[3 * f + k]];
        b.images.corners.push_back(p);
      }
      b.triangle_chart.assign(b.images.corners.size(), 0);
      for (const auto& p : b.images.corners) b.corner_st.push_back({p[0].head<2>(), p[1].head<2>(), p[2].head<2>()});
      b.valid = validity.bijective;
      if (!b.valid)
        b.failure = std::to_string(validity.flipped_faces) + " faces flipped in the square, area error " +
                    std::to_string(validity.area_error);
    } else if (cm.manifold == ManifoldKind::torus) {
      b = build_torus(s, *atlas, diagonal);
    } else if (cm.manifold == ManifoldKind::sphere) {
      b = build_sphere(s, *atlas);
    } else if (cm.manifold == ManifoldKind::cylinder) {
      b = build_cylinder(s, *atlas);
    } else {
      b.failure = std::string("no map builder for the ") + to_string(cm.manifold) + " in this version";
    }

    // Outputs for the input triangles (virtual caps left out).
    const int C = cm.charts;
    std::vector<std::array<Eigen::Vector3d, 3>> connected;  // per output triangle
    for (std::size_t t = 0; t < s.capped.triangles.size() && !b.images.corners.empty(); ++t) {
      if (s.capped.triangle_face[t] < 0) continue;
      cm.triangles.push_back(s.capped.triangles[t]);
      cm.triangle_face.push_back(s.capped.triangle_face[t]);
      cm.triangle_corner.push_back(s.capped.triangle_corner[t]);
      cm.triangle_chart.push_back(b.triangle_chart[t]);
      cm.corner_st.push_back(b.corner_st[t]);
      connected.push_back(b.images.corners[t]);
      std::array<Eigen::Vector3d, 3> canonical;
      for (int k = 0; k < 3; ++k) canonical[k] = b.images.vertex[s.mesh.corner_vertex[3 * t + k]];
      cm.corner_canonical.push_back(canonical);
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < C; ++c) {
          std::optional<Eigen::Vector2d> st;
          if (c == b.triangle_chart[t]) {
            st = b.corner_st[t][k];
          } else if (b.triangle_chart[t] >= 0) {
            const auto psi = atlas->transition(b.triangle_chart[t], c, b.corner_st[t][k]);
            if (psi) st = psi->value;
          }
          cm.chart_st.push_back(st ? st->x() : kNaN);
          cm.chart_st.push_back(st ? st->y() : kNaN);
        }
      if (b.triangle_chart[t] < 0) ++cm.faces_without_chart;
    }
    // A chart holds the whole triangle only if it holds all three corners.
    for (std::size_t t = 0; t < cm.triangles.size(); ++t)
      for (int c = 0; c < C; ++c) {
        bool all = true;
        for (int k = 0; k < 3; ++k) all = all && !std::isnan(cm.chart_st[((t * 3 + k) * C + c) * 2]);
        if (!all)
          for (int k = 0; k < 3; ++k) cm.chart_st[((t * 3 + k) * C + c) * 2] = cm.chart_st[((t * 3 + k) * C + c) * 2 + 1] = kNaN;
      }
    for (int v = 0; v < s.mesh.vertex_count() && !b.images.vertex.empty(); ++v)
      if (s.input_vertex[v] >= 0) cm.vertex_ids.push_back(s.input_vertex[v]), cm.vertex_canonical.push_back(b.images.vertex[v]);

    // Orientation of the input triangles where the measure is planar (INTERFACES "Words").
    cm.flipped_faces = b.flipped;
    if (cm.manifold == ManifoldKind::plane) {
      cm.flipped_faces = 0;
      for (const auto& st : cm.corner_st) cm.flipped_faces += signed_area(st) < 0;
    }
    // Bijectivity is the map's (orientation and area, §5.3); a face whose corners share no
    // chart (only on very coarse meshes) is still mapped, as a Gnomonic or cover triangle,
    // and reported in faces_without_chart.
    cm.bijective = b.valid;
    cm.failure = b.failure;
    cm.loops_length = b.loops_length;

    if (!cm.triangles.empty()) {
      std::vector<std::array<Eigen::Vector3d, 3>> mesh_tris, image_tris;
      for (std::size_t t = 0; t < cm.triangles.size(); ++t) {
        mesh_tris.push_back({mesh.positions[cm.triangles[t][0]], mesh.positions[cm.triangles[t][1]], mesh.positions[cm.triangles[t][2]]});
        image_tris.push_back(cm.corner_canonical[t]);
      }
      cm.distortion = distortion(mesh_tris, image_tris, zero_area);
      cm.inverse = make_inverse_map(cm.manifold, connected);

      // The partition chart of each polygon: that of its first triangle's centroid; the
      // polygon's corners go into the atlas in that chart's coordinates.
      for (std::size_t t = 0; t < cm.triangles.size(); ++t) {
        const int f = cm.triangle_face[t];
        if (result.face_partition[f] >= 0) continue;
        Eigen::Vector3d centroid = (cm.corner_canonical[t][0] + cm.corner_canonical[t][1] + cm.corner_canonical[t][2]) / 3;
        if (cm.manifold == ManifoldKind::sphere) centroid.normalize();
        int p = atlas->partition_chart(centroid);
        if (std::isnan(cm.chart_st[((t * 3) * C + p) * 2])) p = cm.triangle_chart[t];
        if (p < 0) continue;
        result.face_partition[f] = p;
        face_group[f] = group_base + p;
      }
      for (std::size_t t = 0; t < cm.triangles.size(); ++t) {
        const int f = cm.triangle_face[t], p = result.face_partition[f];
        if (p < 0) continue;
        for (int k = 0; k < 3; ++k) {
          const double* st = &cm.chart_st[((t * 3 + k) * C + p) * 2];
          corner_chart_uv[cm.triangle_corner[t][k]] = {st[0], st[1]};
        }
      }
    }
    group_base += C;
    cm.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.components.push_back(std::move(cm));
  }
  // Polygons whose corners did not all get a chart position stay out of the atlas.
  for (int f = 0; f < mesh.face_count(); ++f)
    for (int k = mesh.face_start[f]; k < mesh.face_start[f + 1]; ++k)
      if (!corner_chart_uv[k].allFinite()) face_group[f] = -1;
  const PackedAtlas packed = pack_atlas(mesh, corner_chart_uv, face_group, options.pack);
  result.corner_atlas_uv = packed.corner_uv;
  result.islands = packed.islands;
  result.utilisation = packed.utilisation;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace manifold_uv

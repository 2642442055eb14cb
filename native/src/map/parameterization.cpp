#include "manifold_uv/map/parameterization.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "component_builders.h"
#include "manifold_uv/error.h"
#include "manifold_uv/map/atlas_packing.h"
#include "manifold_uv/map/inverse_map.h"
#include "manifold_uv/mesh/triangulation.h"

namespace manifold_uv {

using namespace detail;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

bool in_extended_frame(const ComponentMap& map, int t) {
  const int C = map.charts, c = map.triangle_chart[t];
  return map.manifold == ManifoldKind::n_torus && c >= 0 &&
         map.chart_st.size() == map.triangles.size() * 3 * C * 2 &&
         std::isnan(map.chart_st[(static_cast<std::size_t>(t) * 3 * C + c) * 2]);
}

Parameterization parameterize(const PolygonMesh& mesh, const MapOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (options.relax_resolves < 0 || options.relax_sweeps < 0)
    throw InputError("relax needs non-negative re-projections and sweeps, got " +
                     std::to_string(options.relax_resolves) + " and " +
                     std::to_string(options.relax_sweeps));
  if (options.periodic_relax_rounds < 0)
    throw InputError("the torus and cylinder relax needs non-negative rounds, got " +
                     std::to_string(options.periodic_relax_rounds));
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
  std::vector<char> face_mapped(mesh.face_count(), 0);  // a face of a component with a map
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

    ComponentImage b;
    if (cm.manifold == ManifoldKind::plane) {
      b = build_plane(mesh, topo, static_cast<int>(ci), triangulation, s, options);
    } else if (cm.manifold == ManifoldKind::torus) {
      b = build_torus(s, *atlas, diagonal, options);
    } else if (cm.manifold == ManifoldKind::sphere) {
      b = build_sphere(s, *atlas, options);
    } else if (cm.manifold == ManifoldKind::cylinder) {
      b = build_cylinder(s, *atlas, diagonal, options);
    } else {
      b = build_n_torus(s, *atlas, diagonal);
    }

    // Outputs for the input triangles (virtual caps left out).
    const int C = cm.charts;
    std::vector<std::array<Eigen::Vector3d, 3>> connected;  // per output triangle
    std::vector<std::array<Eigen::Vector3d, 3>> anchors;    // n-holed torus: corners' vertices
    // Reserved once: grown by doubling, these arrays (about 250 bytes a triangle) touched
    // twice their size in fresh pages on large meshes (README "Speed notes").
    const std::size_t nt = s.capped.triangles.size();
    cm.triangles.reserve(nt);
    cm.triangle_face.reserve(nt);
    cm.triangle_corner.reserve(nt);
    cm.triangle_chart.reserve(nt);
    cm.corner_canonical.reserve(nt);
    cm.chart_st.reserve(nt * 3 * C * 2);
    std::vector<char> may_hold(C);
    for (std::size_t t = 0; t < s.capped.triangles.size() && !b.corners.empty(); ++t) {
      if (s.capped.triangle_face[t] < 0) continue;
      cm.triangles.push_back(s.capped.triangles[t]);
      cm.triangle_face.push_back(s.capped.triangle_face[t]);
      cm.triangle_corner.push_back(s.capped.triangle_corner[t]);
      cm.triangle_chart.push_back(b.triangle_chart[t]);
      // A triangle held only by its chart's extended frame gets no window coordinates.
      const bool extended = !b.triangle_extended.empty() && b.triangle_extended[t];
      const int window_chart = extended ? -1 : b.triangle_chart[t];
      std::array<Eigen::Vector3d, 3> canonical;
      for (int k = 0; k < 3; ++k) canonical[k] = b.vertex[s.mesh.corner_vertex[3 * t + k]];
      // The n-holed torus gives one connected copy, which may reach past the polygon.
      if (cm.manifold == ManifoldKind::n_torus)
        anchors.push_back(canonical), canonical = b.corners[t];
      cm.corner_canonical.push_back(canonical);
      // Torus and cylinder: a transition (trigonometry per corner) only into the charts whose
      // window can hold the triangle; the others cannot hold all three corners.
      may_hold.assign(C, 1);
      if (cm.manifold == ManifoldKind::torus || cm.manifold == ManifoldKind::cylinder)
        for (int c = 0; c < C; ++c)
          may_hold[c] = periodic_chart_may_hold(b.corners[t], c, cm.manifold == ManifoldKind::torus);
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < C; ++c) {
          std::optional<Eigen::Vector2d> st;
          if (c == window_chart) {
            st = b.corner_st[t][k];
          } else if (window_chart >= 0 && may_hold[c]) {
            const auto psi = atlas->transition(b.triangle_chart[t], c, b.corner_st[t][k]);
            if (psi) st = psi->value;
          }
          cm.chart_st.push_back(st ? st->x() : kNaN);
          cm.chart_st.push_back(st ? st->y() : kNaN);
        }
      if (window_chart < 0) ++cm.faces_without_chart;
    }
    // The corners and their chart positions are the builder's where no cap was left out,
    // moved rather than copied (120 bytes a triangle).
    if (cm.triangles.size() == b.corners.size() && b.corner_st.size() == b.corners.size()) {
      cm.corner_st = std::move(b.corner_st);
      connected = std::move(b.corners);
    } else {
      cm.corner_st.reserve(cm.triangles.size());
      connected.reserve(cm.triangles.size());
      for (std::size_t t = 0; t < s.capped.triangles.size() && !b.corners.empty(); ++t)
        if (s.capped.triangle_face[t] >= 0)
          cm.corner_st.push_back(b.corner_st[t]), connected.push_back(b.corners[t]);
    }
    // A chart holds the whole triangle only if it holds all three corners.
    for (std::size_t t = 0; t < cm.triangles.size(); ++t)
      for (int c = 0; c < C; ++c) {
        bool all = true;
        for (int k = 0; k < 3; ++k) all = all && !std::isnan(cm.chart_st[((t * 3 + k) * C + c) * 2]);
        if (!all)
          for (int k = 0; k < 3; ++k) cm.chart_st[((t * 3 + k) * C + c) * 2] = cm.chart_st[((t * 3 + k) * C + c) * 2 + 1] = kNaN;
      }
    cm.vertex_ids.reserve(s.mesh.vertex_count());
    cm.vertex_canonical.reserve(s.mesh.vertex_count());
    for (int v = 0; v < s.mesh.vertex_count() && !b.vertex.empty(); ++v)
      if (s.input_vertex[v] >= 0) cm.vertex_ids.push_back(s.input_vertex[v]), cm.vertex_canonical.push_back(b.vertex[v]);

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
    cm.construction = b.construction;
    cm.repaired_faces = b.repaired;

    if (!cm.triangles.empty()) {
      const bool hyperbolic = cm.manifold == ManifoldKind::n_torus;
      if (hyperbolic) {
        std::vector<std::array<Eigen::Vector3d, 3>> mesh_tris;
        mesh_tris.reserve(cm.triangles.size());
        for (const auto& f : cm.triangles)
          mesh_tris.push_back({mesh.positions[f[0]], mesh.positions[f[1]], mesh.positions[f[2]]});
        cm.distortion = hyperbolic_distortion(mesh_tris, cm.corner_canonical, zero_area);
      } else {
        cm.distortion = distortion(mesh.positions, cm.triangles, cm.corner_canonical, zero_area);
      }
      cm.inverse = hyperbolic ? make_hyperbolic_inverse_map(cm.genus, connected, anchors)
                              : make_inverse_map(cm.manifold, std::move(connected));

      // The partition chart of each polygon: that of its first triangle's centroid; the
      // polygon's corners go into the atlas in that chart's coordinates.
      for (std::size_t t = 0; t < cm.triangles.size(); ++t) {
        const int f = cm.triangle_face[t];
        face_mapped[f] = 1;
        if (result.face_partition[f] >= 0) continue;
        Eigen::Vector3d centroid = (cm.corner_canonical[t][0] + cm.corner_canonical[t][1] + cm.corner_canonical[t][2]) / 3;
        if (cm.manifold == ManifoldKind::sphere) centroid.normalize();
        int p = atlas->partition_chart(centroid);
        if (std::isnan(cm.chart_st[((t * 3) * C + p) * 2]))
          p = in_extended_frame(cm, static_cast<int>(t)) ? -1 : cm.triangle_chart[t];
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
  // Polygons whose corners did not all get a chart position stay out of the atlas...
  for (int f = 0; f < mesh.face_count(); ++f)
    for (int k = mesh.face_start[f]; k < mesh.face_start[f + 1]; ++k)
      if (!corner_chart_uv[k].allFinite()) face_group[f] = -1;
  // ...unless their component is mapped: a polygon no chart holds whole (larger than the
  // charts' overlap, as on 3torus, couplingdown, turbine) gets an island of its own, laid flat,
  // so a game engine still has texels for it.
  for (int f = 0; f < mesh.face_count(); ++f) {
    if (face_group[f] >= 0 || !face_mapped[f]) continue;
    const std::vector<Eigen::Vector2d> flat = lay_flat(mesh, f);
    std::copy(flat.begin(), flat.end(), corner_chart_uv.begin() + mesh.face_start[f]);
    face_group[f] = group_base++;
  }
  const PackedAtlas packed = pack_atlas(mesh, corner_chart_uv, face_group, options.pack);
  result.corner_atlas_uv = packed.corner_uv;
  result.islands = packed.islands;
  result.utilisation = packed.utilisation;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace manifold_uv

#pragma once
// The builders of parameterize(), one per manifold, and what they share: the component's
// capped surface over compact local vertices, and its image (internal to src/map).
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "manifold_uv/atlas/atlas.h"
#include "manifold_uv/map/parameterization.h"
#include "manifold_uv/mesh/halfedge_mesh.h"
#include "manifold_uv/mesh/triangulation.h"
#include "manifold_uv/topology/hole_capping.h"
#include "manifold_uv/topology/topology.h"

namespace manifold_uv::detail {

// The capped triangles of one component over compact local vertices (the component's input
// vertices first, in order of first use, then the virtual cap vertices).
struct LocalSurface {
  PolygonMesh mesh;
  std::vector<int> input_vertex;  // local -> input vertex, -1 for a virtual one
  CappedComponent capped;
};

LocalSurface local_surface(const PolygonMesh& mesh, const Topology& topo, int component,
                           const Triangulation& triangulation);

// The local surface's triangles are already wound as their component's orientation says.
HalfedgeMesh oriented_halfedges(const PolygonMesh& mesh);

// A builder's result: per capped triangle its corners as one connected copy in the map's
// coordinates (chart (u, v) for plane, cylinder and torus, in the cover, so possibly outside
// [0,1); points on the sphere for the sphere), each vertex's canonical point, a chart holding
// each triangle with the corners there, and the verdict of the builder's checks.
struct ComponentImage {
  std::vector<std::array<Eigen::Vector3d, 3>> corners;
  std::vector<Eigen::Vector3d> vertex;
  std::vector<int> triangle_chart;
  std::vector<std::array<Eigen::Vector2d, 3>> corner_st;
  // n-holed torus: 1 where no chart's window holds the triangle whole, so that triangle_chart
  // is the chart missing it least and corner_st lie in that chart's extended frame (empty for
  // the other manifolds: none).
  std::vector<char> triangle_extended;
  bool valid = false;
  int flipped = 0;
  std::string failure;
  std::optional<double> loops_length;
  std::string construction;
  int repaired = 0;
};

double signed_area(const std::array<Eigen::Vector2d, 3>& t);
// Charts for cover triangles of the torus (wrap_t) or the cylinder; the most central wins.
void assign_periodic_charts(const Atlas& atlas, bool wrap_t, ComponentImage& b);
// Whether chart c of the torus (wrap_t) or cylinder atlas may hold a connected cover triangle:
// false only where its copy in the chart's window leaves the chart by more than rounding and
// the triangle is small enough (under 1/3 across) for no other copy to fit.
bool periodic_chart_may_hold(const std::array<Eigen::Vector3d, 3>& cover, int c, bool wrap_t);
// Charts for sphere triangles through the atlas; the most central wins.
void assign_sphere_charts(const Atlas& atlas, ComponentImage& b);

ComponentImage build_plane(const PolygonMesh& mesh, const Topology& topo, int component,
                           const Triangulation& triangulation, const LocalSurface& s,
                           const MapOptions& options);
ComponentImage build_cylinder(const LocalSurface& s, const Atlas& atlas, double diagonal,
                              const MapOptions& options);
ComponentImage build_torus(const LocalSurface& s, const Atlas& atlas, double diagonal,
                           const MapOptions& options);
ComponentImage build_sphere(const LocalSurface& s, const Atlas& atlas, const MapOptions& options);
// The n-holed torus through a canonical loop system and Tutte in the Klein model; corners are
// Poincaré points (x, y, 0) of one connected copy per triangle.
ComponentImage build_n_torus(const LocalSurface& s, const Atlas& atlas, double diagonal);

}  // namespace manifold_uv::detail

// Connectivity and topology analysis of a 1.6M-triangle torus: prints seconds per stage.
// Target (issue 2): analysis well under a second on a 2-core machine.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "manifold_uv/huge_pages.h"
#include "manifold_uv/mesh/halfedge_mesh.h"
#include "manifold_uv/mesh/triangulation.h"
#include "manifold_uv/topology/topology.h"

using namespace manifold_uv;

static double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int main(int argc, char** argv) {
  const int nu = argc > 1 ? std::atoi(argv[1]) : 1000, nv = argc > 2 ? std::atoi(argv[2]) : 800;
  PolygonMesh mesh;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double th = 2 * M_PI * j / nv, ph = 2 * M_PI * i / nu;
      mesh.positions.push_back({(1.5 + std::cos(th)) * std::cos(ph), (1.5 + std::cos(th)) * std::sin(ph), std::sin(th)});
    }
  mesh.corner_vertex.reserve(6ull * nu * nv);
  mesh.face_start.reserve(2ull * nu * nv + 1);
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const int a = j * nu + i, b = j * nu + (i + 1) % nu, c = ((j + 1) % nv) * nu + (i + 1) % nu,
                d = ((j + 1) % nv) * nu + i;
      mesh.add_face({a, b, c});
      mesh.add_face({a, c, d});
    }
  use_huge_pages(argv);
  std::printf("mesh: %d vertices, %d triangles\n", mesh.vertex_count(), mesh.face_count());

  // Run 0 touches fresh memory (page faults dominate on a VM); later runs reuse the heap, as
  // the stages of one process do.
  for (int run = 0; run < 3; ++run) {
    auto t0 = std::chrono::steady_clock::now();
    validate(mesh);
    const EdgeTable edges = build_edge_table(mesh);
    const double t_edges = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const Topology topo = analyze(mesh, edges, CapHoles::automatic);
    const double t_analyze = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const HalfedgeMesh he(mesh, topo.flipped, edges);
    const double t_halfedge = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const Triangulation tri = triangulate(mesh);
    const double t_tri = seconds_since(t0);
    std::printf("run %d: edges %.3f s, analysis %.3f s (genus %d), halfedges %.3f s (%d), "
                "triangulation %.3f s (%zu); connectivity + analysis %.3f s\n",
                run, t_edges, t_analyze, *topo.components[0].genus, t_halfedge, he.halfedge_count(),
                t_tri, tri.triangles.size(), t_edges + t_analyze + t_halfedge);
  }
  return 0;
}

// The loops stage of the n-holed torus map alone (issue 5): canonical_schema() on each mesh
// given (holes capped), one line each: genus, input and refined triangles, moves, loops'
// length in bounding diagonals, CPU and wall seconds (CPU is the figure on a shared machine).
//   build/bin/bench_canonical_schema tests/data/cgal/data/meshes/anchor.off ...
#include <chrono>
#include <cstdio>
#include <ctime>

#include "manifold_uv/io/mesh_io.h"
#include "manifold_uv/mesh/triangulation.h"
#include "manifold_uv/topology/canonical_schema.h"
#include "manifold_uv/topology/hole_capping.h"
#include "manifold_uv/topology/topology.h"

using namespace manifold_uv;

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const PolygonMesh mesh = read_mesh(argv[i]);
    const Topology topo = analyze(mesh);
    const Triangulation tri = triangulate(mesh);
    const CappedComponent cap = cap_holes(mesh, topo, 0, tri);
    std::vector<Eigen::Vector3d> positions = capped_positions(mesh, cap);
    Eigen::Vector3d lo = positions[0], hi = positions[0];
    for (const auto& p : positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const CanonicalSchema s = canonical_schema(positions, cap.triangles);
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf(
        "%s\tgenus %d\ttriangles %zu\trefined %zu\tmoves %d+%d\tloops %.2f\tcpu %.2f\twall %.2f\n",
        argv[i], s.genus, cap.triangles.size(), s.triangles.size(), s.vertex_moves, s.word_moves,
        s.loops_length / (hi - lo).norm(), cpu, seconds);
    std::fflush(stdout);
  }
  return 0;
}

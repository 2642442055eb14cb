// The map stage of the n-holed torus map (issue 5) on each mesh given (holes capped): one line
// each with the figures of every stage of n_torus_map(): refined triangles, the loops' vertex
// and word moves, dividing edges, input triangles not positive after the Tutte map, the
// refined harmonic map (far lifts only; -1 when not run), the relaxation and in the final
// map, Newton steps, area sum against 4π(n − 1), seam and lift errors, the area re-weighting
// (RMS of log(area / share), rounds kept of tried), CPU seconds.
//   build/bin/bench_n_torus_map tests/data/cgal/data/meshes/turbine.off ...
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>

#include "manifold_uv/io/mesh_io.h"
#include "manifold_uv/map/n_torus_map.h"
#include "manifold_uv/mesh/triangulation.h"
#include "manifold_uv/topology/hole_capping.h"
#include "manifold_uv/topology/topology.h"

using namespace manifold_uv;

int main(int argc, char** argv) {
  int status = 0;
  for (int i = 1; i < argc; ++i) {
    const PolygonMesh mesh = read_mesh(argv[i]);
    const Topology topo = analyze(mesh);
    const Triangulation tri = triangulate(mesh);
    const CappedComponent cap = cap_holes(mesh, topo, 0, tri);
    std::vector<Eigen::Vector3d> positions = capped_positions(mesh, cap);
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    try {
      const NTorusMap m = n_torus_map(positions, cap.triangles);
      const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf(
          "%s\tgenus %d\ttriangles %zu\trefined %zu\tmoves %d+%d\tdividing %d\t"
          "refined_flipped %d\ttutte_flipped %d\trefined_relax %d steps%s, flipped %d\t"
          "relaxed_flipped %d\tflipped %d\trelaxed %d\tnewton %d%s\t"
          "area %.12g of %.12g\tseam %.2e\tlift %.2e\tarea_rms %.3f -> %.3f (%d of %d rounds)\t"
          "cpu %.2f\twall %.2f\n",
          argv[i], m.schema.genus, cap.triangles.size(), m.schema.triangles.size(),
          m.schema.vertex_moves, m.schema.word_moves, m.dividing_edges, m.refined_flipped,
          m.tutte_flipped, m.refined_relax_iterations,
          m.refined_relax_converged || m.refined_relax_iterations == 0 ? "" : " (not converged)",
          m.refined_relax_flipped, m.relaxed_flipped, m.flipped, m.relaxed, m.relax_iterations,
          m.relax_converged ? "" : " (not converged)", m.area, 4 * M_PI * (m.schema.genus - 1),
          m.seam_error, m.lift_error, m.area_rms_before, m.area_rms, m.area_rounds_kept,
          m.area_rounds_tried, cpu, wall);
    } catch (const std::exception& e) {
      std::printf("%s\terror: %s\n", argv[i], e.what());
      status = 1;
    }
    std::fflush(stdout);
  }
  return status;
}

// The plane map of each given disk (OBJ, OFF or PLY, one component with one boundary loop)
// with UMFPACK's LU and with the multigrid BiCGSTAB: CPU seconds of build_plane_map (the
// least of `repeats` runs), the largest |uv| difference between the two, and both maps'
// validity. Usage: bench_map_solvers REPEATS MESH...  (README "Speed notes").
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "manifold_uv/huge_pages.h"
#include "manifold_uv/io/mesh_io.h"
#include "manifold_uv/map/disk_mesh.h"
#include "manifold_uv/map/plane_builder.h"
#include "manifold_uv/map/validity.h"
#include "manifold_uv/mesh/triangulation.h"
#include "manifold_uv/topology/topology.h"

using namespace manifold_uv;

static double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
         1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

int main(int argc, char** argv) {
  use_huge_pages(argv);
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s REPEATS MESH...\n", argv[0]);
    return 2;
  }
  const int repeats = std::max(1, std::atoi(argv[1]));
  std::printf("%-28s %9s %10s %10s %7s %9s %9s\n", "mesh", "unknowns", "umfpack s", "mg s",
              "ratio", "max |duv|", "bij/flip");
  int worse = 0, total = 0;
  for (int i = 2; i < argc; ++i) {
    const std::string path = argv[i];
    const std::string name = path.substr(path.find_last_of('/') + 1);
    try {
      const PolygonMesh mesh = read_mesh(path);
      const DiskMesh disk = make_disk(mesh, analyze(mesh), 0, triangulate(mesh));
      double best[2] = {1e300, 1e300};
      PlaneMap maps[2];
      const LinearSolver solvers[2] = {LinearSolver::umfpack, LinearSolver::multigrid};
      for (int r = 0; r < repeats; ++r)
        for (int s = 0; s < 2; ++s) {
          const double start = cpu_seconds();
          maps[s] = build_plane_map(disk, solvers[s]);
          best[s] = std::min(best[s], cpu_seconds() - start);
        }
      const PlanarValidity a = check_unit_square_map(maps[0].disk, maps[0].uv);
      const PlanarValidity b = check_unit_square_map(maps[1].disk, maps[1].uv);
      const int unknowns = static_cast<int>(maps[0].disk.vertex_count() - maps[0].disk.boundary.size());
      std::printf("%-28s %9d %10.4f %10.4f %7.2f %9.1e %d%d/%d,%d\n", name.c_str(), unknowns,
                  best[0], best[1], best[0] / std::max(best[1], 1e-9),
                  (maps[1].uv - maps[0].uv).cwiseAbs().maxCoeff(), a.bijective, b.bijective,
                  a.flipped_faces, b.flipped_faces);
      worse += best[1] > best[0];
      ++total;
    } catch (const std::exception& e) {
      std::printf("%-28s failed: %s\n", name.c_str(), e.what());
    }
  }
  std::printf("multigrid slower on %d of %d disks\n", worse, total);
  return 0;
}

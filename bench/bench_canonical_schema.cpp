// The loops stage of the n-holed torus map alone (issue 5): canonical_schema() on each mesh
// given (holes capped), one line each: genus, input and refined triangles, moves (vertex,
// word, handle slides, tightening), and in three stages (the moves alone → slide_handles →
// tighten_loops): the loops' length in bounding diagonals, the largest number of loop
// vertices on one input edge's refined chain (the crossings that make the map's lifts far)
// and CPU seconds (the figure on a shared machine); wall seconds; then each final loop's
// length in diagonals.
//   build/bin/bench_canonical_schema tests/data/cgal/data/meshes/anchor.off ...
// With --fingerprint first, canonical_schema alone with its default options, one line per
// mesh: refined vertex and triangle counts, moves, loops_length to 17 digits, an FNV-1a hash
// of the sides, triangles and positions (bit-identical loops give the same line), CPU
// seconds and the process's peak resident memory. With --strands first, one_vertex_loops alone
// through the vertex nearest the centroid: refined triangles, loop vertices, CPU seconds.
// "slab:G:L" names the generated genus-G slab subdivided L times (the tests' generated surfaces).
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <set>
#include <string>

#include "../tests/cpp/generated_meshes.h"
#include "manifold_uv/io/mesh_io.h"
#include "manifold_uv/mesh/halfedge_mesh.h"
#include "manifold_uv/mesh/triangulation.h"
#include "manifold_uv/topology/canonical_schema.h"
#include "manifold_uv/topology/hole_capping.h"
#include "manifold_uv/topology/homology_basis.h"
#include "manifold_uv/topology/one_vertex_system.h"
#include "manifold_uv/topology/topology.h"

using namespace manifold_uv;

namespace {

PolygonMesh load(const std::string& name) {
  int genus = 0, levels = 0;
  if (std::sscanf(name.c_str(), "slab:%d:%d", &genus, &levels) == 2)
    return testing::subdivided_slab(genus, levels);
  return read_mesh(name);
}

struct Fnv {
  unsigned long long h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k)
      h = (h ^ static_cast<const unsigned char*>(p)[k]) * 1099511628211ull;
  }
  void integer(long long v) { bytes(&v, sizeof v); }
};

int fingerprint(int argc, char** argv) {
  for (int i = 2; i < argc; ++i) {
    const PolygonMesh mesh = load(argv[i]);
    const Topology topo = analyze(mesh);
    const CappedComponent cap = cap_holes(mesh, topo, 0, triangulate(mesh));
    const std::vector<Eigen::Vector3d> positions = capped_positions(mesh, cap);
    const std::clock_t c0 = std::clock();
    const CanonicalSchema s = canonical_schema(positions, cap.triangles);
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    Fnv f;
    f.integer(s.base_vertex);
    for (const auto& side : s.sides) {
      f.integer(static_cast<long long>(side.size()));
      for (int v : side) f.integer(v);
    }
    for (const auto& t : s.triangles) f.bytes(t.data(), sizeof t);
    for (const auto& p : s.positions) f.bytes(p.data(), 3 * sizeof(double));
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf(
        "%s\tgenus %d\ttriangles %zu\trefined %zu vertices %zu triangles\tmoves %d+%d+%d+%d\t"
        "loops %.17g\thash %016llx\tcpu %.2f\tpeak %.0f MB\n",
        argv[i], s.genus, cap.triangles.size(), s.positions.size(), s.triangles.size(),
        s.vertex_moves, s.word_moves, s.slide_moves, s.tighten_moves, s.loops_length, f.h, cpu,
        usage.ru_maxrss / 1024.0);
    std::fflush(stdout);
  }
  return 0;
}

int strands(int argc, char** argv) {
  for (int i = 2; i < argc; ++i) {
    const PolygonMesh mesh = load(argv[i]);
    const Topology topo = analyze(mesh);
    const CappedComponent cap = cap_holes(mesh, topo, 0, triangulate(mesh));
    CanonicalSchema s;
    s.positions = capped_positions(mesh, cap);
    s.triangles = cap.triangles;
    for (std::size_t t = 0; t < s.triangles.size(); ++t)
      s.triangle_origin.push_back(static_cast<int>(t));
    PolygonMesh pm;
    pm.positions = s.positions;
    for (const auto& t : s.triangles) pm.add_face({t[0], t[1], t[2]});
    const HalfedgeMesh he(pm, std::vector<char>(pm.face_count(), 0));
    s.base_vertex = homology_loops(he, s.positions).base_vertex;
    const std::clock_t c0 = std::clock();
    const std::vector<std::vector<int>> loops = one_vertex_loops(s);
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    std::size_t on_loops = 0;
    for (const auto& loop : loops) on_loops += loop.size() - 2;
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf(
        "%s	loops %zu	triangles %zu -> %zu	loop vertices %zu	cpu %.2f	"
        "peak %.0f MB\n",
        argv[i], loops.size(), cap.triangles.size(), s.triangles.size(), on_loops, cpu,
        usage.ru_maxrss / 1024.0);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--fingerprint") == 0) return fingerprint(argc, argv);
  if (argc > 1 && std::strcmp(argv[1], "--strands") == 0) return strands(argc, argv);
  for (int i = 1; i < argc; ++i) {
    const PolygonMesh mesh = load(argv[i]);
    const Topology topo = analyze(mesh);
    const Triangulation tri = triangulate(mesh);
    const CappedComponent cap = cap_holes(mesh, topo, 0, tri);
    std::vector<Eigen::Vector3d> positions = capped_positions(mesh, cap);
    Eigen::Vector3d lo = positions[0], hi = positions[0];
    for (const auto& p : positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const double diagonal = (hi - lo).norm();
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    CanonicalSchemaOptions moves_only;
    moves_only.slide_moves = moves_only.tighten_passes = 0;
    const int slides_per_handle = 8;  // the bench measures the slides, off in canonical_schema
    CanonicalSchema s = canonical_schema(positions, cap.triangles, moves_only);
    const double cpu_moves = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const CanonicalSchema before = s;
    const std::clock_t c1 = std::clock();
    slide_handles(s, slides_per_handle * s.genus);
    const double cpu_slides = static_cast<double>(std::clock() - c1) / CLOCKS_PER_SEC;
    const CanonicalSchema slid = s;
    const std::clock_t c2 = std::clock();
    tighten_loops(s);
    const double cpu_tighten = static_cast<double>(std::clock() - c2) / CLOCKS_PER_SEC;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Loop vertices on an input edge's refined chain, the most over the input edges.
    auto crossings = [&](const CanonicalSchema& x) {
      std::set<int> on_loop;
      for (const auto& side : x.sides) on_loop.insert(side.begin(), side.end());
      std::set<std::pair<int, int>> edges;
      for (const auto& t : cap.triangles)
        for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
      std::size_t most = 0;
      for (const auto& [a, b] : edges) {
        const std::vector<int> chain = edge_chain(x, a, b);
        most =
            std::max<std::size_t>(most, std::count_if(chain.begin() + 1, chain.end() - 1,
                                                      [&](int v) { return on_loop.count(v) > 0; }));
      }
      return most;
    };
    std::printf(
        "%s\tgenus %d\ttriangles %zu\trefined %zu -> %zu\tmoves %d+%d+%d+%d\t"
        "loops %.2f -> %.2f -> %.2f\tcrossings %zu -> %zu -> %zu\tcpu %.2f + %.2f + %.2f\t"
        "wall %.2f\n",
        argv[i], s.genus, cap.triangles.size(), before.triangles.size(), s.triangles.size(),
        s.vertex_moves, s.word_moves, s.slide_moves, s.tighten_moves,
        before.loops_length / diagonal, slid.loops_length / diagonal, s.loops_length / diagonal,
        crossings(before), crossings(slid), crossings(s), cpu_moves, cpu_slides, cpu_tighten,
        seconds);
    {
      // The greedy shortest system through the same base on the final surface: a reference
      // for what loops of those classes could cost (it is no canonical system).
      PolygonMesh pm;
      pm.positions = s.positions;
      for (const auto& t : s.triangles) pm.add_face({t[0], t[1], t[2]});
      const HalfedgeMesh he(pm, std::vector<char>(pm.face_count(), 0));
      std::printf("  greedy system through the base %.2f\n",
                  homology_loops(he, s.positions, s.base_vertex).total_length / diagonal);
    }
    std::string loops = "  loops";
    for (int k = 0; k < 4 * s.genus; ++k)
      if (k % 4 < 2) {
        auto length = [&](const std::vector<int>& side) {
          double l = 0;
          for (std::size_t j = 0; j + 1 < side.size(); ++j)
            l += (s.positions[side[j + 1]] - s.positions[side[j]]).norm();
          return l / diagonal;
        };
        char buf[64];
        std::snprintf(buf, sizeof buf, " %.2f", length(s.sides[k]));
        loops += buf;
      }
    std::printf("%s\n", loops.c_str());
    std::fflush(stdout);
  }
  return 0;
}

// The spline embedding on a ~100k-vertex mesh (issue #6, item 6): map and fit seconds, and the
// evaluation rate of position + normal + curvature at mesh points, beside OpenSubdiv Bfr's
// limit evaluation (LimitSurface::evaluate, with second derivatives and curvature) on the
// same mesh in the same run. Both evaluations run on one thread (neither uses threads), and
// their rates are per CPU second of it; the fit is timed in wall clock and in CPU seconds
// (CHOLMOD's BLAS may use both cores). Prints figures; not a test.
//   bench_embed            a 448 x 224 quad torus (100,352 vertices), generated
//   bench_embed MESH       the given OBJ / OFF / PLY file instead
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "manifold_uv/embed/component_embedding.h"
#include "manifold_uv/embed/surface_area.h"
#include "manifold_uv/io/mesh_io.h"

using namespace manifold_uv;

namespace {

double cpu_now() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

PolygonMesh torus(int nu, int nv) {
  PolygonMesh mesh;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double th = 2 * M_PI * j / nv, ph = 2 * M_PI * i / nu;
      mesh.positions.push_back(
          {(1.5 + std::cos(th)) * std::cos(ph), (1.5 + std::cos(th)) * std::sin(ph), std::sin(th)});
    }
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i)
      mesh.add_face({j * nu + i, j * nu + (i + 1) % nu, ((j + 1) % nv) * nu + (i + 1) % nu,
                     ((j + 1) % nv) * nu + i});
  return mesh;
}

}  // namespace

int main(int argc, char** argv) {
  const PolygonMesh mesh = argc > 1 ? read_mesh(argv[1]) : torus(448, 224);
  std::printf("mesh: %s, %d vertices, %d faces\n", argc > 1 ? argv[1] : "generated torus",
              mesh.vertex_count(), mesh.face_count());

  double t0 = wall_now();
  Parameterization p = parameterize(mesh);
  std::printf("map: %.2f s\n", wall_now() - t0);
  const ComponentMap& map = p.components.at(0);
  if (!map.bijective) {
    std::printf("the map is not bijective: %s\n", map.failure.c_str());
    return 1;
  }
  t0 = wall_now();
  const double f0 = cpu_now();
  ComponentEmbedding e;
  e.map = map;
  e.surface = fit_embedding(map, mesh.positions, EmbedMethod::spline);
  std::printf("spline fit: %.2f s wall, %.2f s CPU (all threads; %d charts)\n", wall_now() - t0,
              cpu_now() - f0, map.charts);

  const int count = 1000000;
  std::mt19937 random(1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<int> triangle(count);
  std::vector<Eigen::Vector3d> bary(count);
  for (int k = 0; k < count; ++k) {
    triangle[k] = static_cast<int>(random() % map.triangles.size());
    double a = unit(random), b = unit(random);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    bary[k] = {1 - a - b, a, b};
  }
  double checksum = 0;
  double c0 = cpu_now();
  for (int k = 0; k < count; ++k) checksum += e.evaluate(triangle[k], bary[k]).gaussian;
  const double embed_rate = count / (cpu_now() - c0);
  std::printf(
      "embedding evaluation (position, normal, curvature at mesh points, one thread): %.3g "
      "points/s\n",
      embed_rate);

  const LimitSurface limit(mesh);
  std::vector<int> face(count);
  for (int k = 0; k < count; ++k) face[k] = static_cast<int>(random() % mesh.face_count());
  for (int f = 0; f < mesh.face_count(); ++f)
    checksum += limit.evaluate(f, 0.5, 0.5).gaussian;  // warm the cache
  c0 = cpu_now();
  for (int k = 0; k < count; ++k)
    checksum += limit.evaluate(face[k], bary[k].y(), bary[k].z()).gaussian;
  const double limit_rate = count / (cpu_now() - c0);
  std::printf("OpenSubdiv Bfr limit evaluation (%s, with curvature, one thread): %.3g points/s\n",
              limit.scheme().c_str(), limit_rate);
  std::printf("ratio embedding / Bfr: %.2f\n", embed_rate / limit_rate);

  t0 = wall_now();
  const double area = surface_area(*e.surface, map);
  std::printf("area by quadrature: %.6f (%.2f s)\n", area, wall_now() - t0);
  std::printf("(checksum %g)\n", checksum);
  return 0;
}

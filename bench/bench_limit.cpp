// OpenSubdiv limit surfaces on ~100k-face meshes: Bfr's own evaluation rate (position and first
// derivatives, the figure issue 6 quotes: 2.7M points/s), LimitSurface's rate with second
// derivatives and curvature, and closest-point queries per second, all per CPU second of one
// thread. Prints figures; not a test.
//   bench_limit            a 400 x 250 quad torus (Catmull-Clark) and a 320 x 160 x 2 triangle
//                          torus (Loop), both generated
//   bench_limit MESH...    the given OBJ / OFF / PLY files instead (e.g. CGAL's meshes)
#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/surface.h>
#include <opensubdiv/bfr/tessellation.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>
#include <time.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "manifold_uv/embed/limit_surface.h"
#include "manifold_uv/io/mesh_io.h"

using namespace manifold_uv;
namespace osd = OpenSubdiv;

namespace {

constexpr int kTessellationRate = 5;  // 36 points per quad, 21 per triangle

// CPU seconds of this process: the machine is shared, and wall-clock rates would measure the
// neighbours' load as much as this code.
struct CpuClock {
  using time_point = double;
  static double now() {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
  }
};

double seconds_since(double t0) { return CpuClock::now() - t0; }

PolygonMesh torus(int nu, int nv, bool triangles) {
  PolygonMesh mesh;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double th = 2 * M_PI * j / nv, ph = 2 * M_PI * i / nu;
      mesh.positions.push_back(
          {(1.5 + std::cos(th)) * std::cos(ph), (1.5 + std::cos(th)) * std::sin(ph), std::sin(th)});
    }
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const int a = j * nu + i, b = j * nu + (i + 1) % nu, c = ((j + 1) % nv) * nu + (i + 1) % nu,
                d = ((j + 1) % nv) * nu + i;
      if (triangles) {
        mesh.add_face({a, b, c});
        mesh.add_face({a, c, d});
      } else {
        mesh.add_face({a, b, c, d});
      }
    }
  return mesh;
}

// Bfr as its tutorials use it, default options: one Surface per face, patch points, a uniform
// tessellation's coordinates, position and first derivatives.
void bench_bfr(const PolygonMesh& mesh, bool loop) {
  std::vector<int> sizes(mesh.face_count());
  for (int f = 0; f < mesh.face_count(); ++f) sizes[f] = mesh.face_size(f);
  osd::Far::TopologyDescriptor desc;
  desc.numVertices = mesh.vertex_count();
  desc.numFaces = mesh.face_count();
  desc.numVertsPerFace = sizes.data();
  desc.vertIndicesPerFace = mesh.corner_vertex.data();
  osd::Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(osd::Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  const osd::Sdc::SchemeType scheme = loop ? osd::Sdc::SCHEME_LOOP : osd::Sdc::SCHEME_CATMARK;
  using Factory = osd::Far::TopologyRefinerFactory<osd::Far::TopologyDescriptor>;
  auto t0 = CpuClock::now();
  std::unique_ptr<osd::Far::TopologyRefiner> refiner(
      Factory::Create(desc, Factory::Options(scheme, sdc)));
  osd::Bfr::RefinerSurfaceFactory<> factory(*refiner);
  const double t_setup = seconds_since(t0);

  std::vector<double> control(3 * mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    for (int k = 0; k < 3; ++k) control[3 * v + k] = mesh.positions[v][k];
  osd::Bfr::Surface<double> surface;
  std::vector<double> patch, coords;
  long long points = 0;
  double checksum = 0, t_eval = 0;
  t0 = CpuClock::now();
  for (int f = 0; f < mesh.face_count(); ++f) {
    factory.InitVertexSurface(f, &surface);
    patch.resize(3 * surface.GetNumPatchPoints());
    surface.PreparePatchPoints(control.data(), 3, patch.data(), 3);
    osd::Bfr::Tessellation tess(surface.GetParameterization(), kTessellationRate);
    coords.resize(2 * tess.GetNumCoords());
    tess.GetCoords(coords.data());
    const auto e0 = CpuClock::now();
    for (int i = 0; i < tess.GetNumCoords(); ++i) {
      double p[3], du[3], dv[3];
      surface.Evaluate(&coords[2 * i], patch.data(), 3, p, du, dv);
      checksum += p[0] + du[1] + dv[2];
    }
    t_eval += seconds_since(e0);
    points += tess.GetNumCoords();
  }
  const double t_all = seconds_since(t0);
  std::printf(
      "  Bfr (default options): refiner + factory %.3f s; %lld points (rate %d), "
      "position + Du + Dv: %.2fM points/s including surface set-up, %.2fM points/s "
      "evaluation alone [checksum %.3g]\n",
      t_setup, points, kTessellationRate, points / t_all * 1e-6, points / t_eval * 1e-6, checksum);
}

void bench_limit_surface(const PolygonMesh& mesh) {
  auto t0 = CpuClock::now();
  const LimitSurface limit(mesh);
  const double t_build = seconds_since(t0);

  // The same tessellation coordinates as above, from the face's Bfr parameterization.
  const osd::Sdc::SchemeType scheme =
      limit.scheme() == "loop" ? osd::Sdc::SCHEME_LOOP : osd::Sdc::SCHEME_CATMARK;
  std::vector<int> face;
  std::vector<double> uv;
  for (int f = 0; f < mesh.face_count(); ++f) {
    osd::Bfr::Tessellation tess(osd::Bfr::Parameterization(scheme, mesh.face_size(f)),
                                kTessellationRate);
    std::vector<double> c(2 * tess.GetNumCoords());
    tess.GetCoords(c.data());
    face.insert(face.end(), tess.GetNumCoords(), f);
    uv.insert(uv.end(), c.begin(), c.end());
  }
  double checksum = 0;
  t0 = CpuClock::now();
  for (int f = 0; f < mesh.face_count(); ++f) checksum += limit.evaluate(f, 0, 0).gaussian;
  const double t_patches = seconds_since(t0);
  t0 = CpuClock::now();
  for (std::size_t i = 0; i < face.size(); ++i)
    checksum += limit.evaluate(face[i], uv[2 * i], uv[2 * i + 1]).mean;
  const double t_eval = seconds_since(t0);
  std::printf(
      "  LimitSurface (%s): construction %.3f s, first evaluation of every face (patch "
      "build) %.3f s; position, 1st and 2nd derivatives, normal, K, H: %.2fM points/s "
      "[checksum %.3g]\n",
      limit.scheme().c_str(), t_build, t_patches, face.size() / t_eval * 1e-6, checksum);

  // Queries: limit points pushed off along the normal by up to 0.5% of the diagonal, at random
  // (u, v): blends of two tessellation points of one face (convex domains), or for n-gons'
  // sub-face tiles a tessellation point itself.
  const double diagonal = bounding_diagonal(mesh);
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, face.size() - 1);
  std::uniform_real_distribution<double> offset(-0.005 * diagonal, 0.005 * diagonal), unit(0, 1);
  std::vector<Eigen::Vector3d> queries;
  const int nq = 100000;
  for (int i = 0; i < nq; ++i) {
    const std::size_t k = pick(rng);
    std::size_t l = k;
    while (l > 0 && face[l - 1] == face[k]) --l;
    std::size_t end = k;
    while (end < face.size() && face[end] == face[k]) ++end;
    const std::size_t m = l + static_cast<std::size_t>(unit(rng) * (end - l - 1));
    const double t = mesh.face_size(face[k]) <= 4 ? unit(rng) : 0;
    const double u = (1 - t) * uv[2 * k] + t * uv[2 * m],
                 v = (1 - t) * uv[2 * k + 1] + t * uv[2 * m + 1];
    const LimitPoint p = limit.evaluate(face[k], u, v);
    queries.push_back(p.position + offset(rng) * p.normal);
  }
  t0 = CpuClock::now();
  limit.closest_points({queries.front()});
  const double t_index = seconds_since(t0);
  t0 = CpuClock::now();
  const std::vector<ClosestPoint> feet = limit.closest_points(queries);
  const double t_query = seconds_since(t0);
  double worst = 0, total = 0;
  for (int i = 0; i < nq; ++i) {
    total += feet[i].distance;
    const Eigen::Vector3d foot = limit.evaluate(feet[i].face, feet[i].u, feet[i].v).position;
    worst = std::max(worst, std::abs((queries[i] - foot).norm() - feet[i].distance));
  }
  std::printf(
      "  closest points: index %.3f s, %d queries at %.0f queries/s (distance "
      "consistency %.1e, mean distance %.12g)\n",
      t_index, nq, nq / t_query, worst, total / nq);
}

void bench(const std::string& name, const PolygonMesh& mesh) {
  bool loop = true;
  for (int f = 0; f < mesh.face_count(); ++f) loop &= mesh.face_size(f) == 3;
  std::printf("%s: %d vertices, %d faces\n", name.c_str(), mesh.vertex_count(), mesh.face_count());
  bench_bfr(mesh, loop);
  bench_limit_surface(mesh);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1) {
    for (int i = 1; i < argc; ++i) bench(argv[i], read_mesh(argv[i]));
  } else {
    bench("quad torus 400 x 250", torus(400, 250, false));
    bench("triangle torus 320 x 160 x 2", torus(320, 160, true));
  }
  return 0;
}

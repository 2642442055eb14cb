// Why ∫K dA misses 2πχ on a closed embedding (issue #6): the total curvature by quadrature at
// several densities, the degree of the Gauss map, the smallest area element against the
// median, the share of points whose normal opposes the flat triangle's, and the largest |K|·area
// cells with where they lie. Prints figures; not a test.
//   bench_embed_gauss_bonnet MESH [STEPS...]
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "manifold_uv/embed/component_embedding.h"
#include "manifold_uv/embed/mesh_point.h"
#include "manifold_uv/embed/mesh_refinement.h"
#include "manifold_uv/embed/surface_area.h"
#include "manifold_uv/embed/total_curvature.h"
#include "manifold_uv/io/mesh_io.h"

using namespace manifold_uv;

namespace {

struct Sample {
  SurfacePoint p;
  double jacobian;  // signed det ∂(s, t)/∂(bary u, v)
  int chart;
};

Sample sample(const Embedding& s, const ComponentMap& map, int t, double u, double v) {
  const MeshPointChart p = mesh_point_chart(s.atlas(), map, t, {1 - u - v, u, v});
  const double h = 1e-6;
  auto at = [&](double a, double b) {
    return s.atlas().triangle_point(p.chart, p.corners, {1 - a - b, a, b});
  };
  const Eigen::Vector2d du = (at(u + h, v) - at(u - h, v)) / (2 * h);
  const Eigen::Vector2d dv = (at(u, v + h) - at(u, v - h)) / (2 * h);
  return {s.point(p.chart, p.st), du.x() * dv.y() - du.y() * dv.x(), p.chart};
}

// Signed solid angle of the spherical triangle (a, b, c) (Van Oosterom and Strackee).
double solid_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return 2 * std::atan2(a.dot(b.cross(c)), 1 + a.dot(b) + b.dot(c) + c.dot(a));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_embed_gauss_bonnet MESH [STEPS...]\n");
    return 2;
  }
  std::vector<int> steps;
  for (int i = 2; i < argc; ++i) steps.push_back(std::atoi(argv[i]));
  if (steps.empty()) steps = {1, 2, 4, 8, 16};
  const PolygonMesh mesh = read_mesh(argv[1]);
  const MeshEmbedding m = embed(mesh);
  for (const ComponentEmbedding& e : m.components) {
    if (!e.surface) {
      std::printf("no surface: %s\n", e.failure.c_str());
      continue;
    }
    const Embedding& s = *e.surface;
    const ComponentMap& map = e.refinement ? e.refinement->map : e.map;
    const std::vector<Eigen::Vector3d>& positions =
        e.refinement ? e.refinement->mesh.positions : mesh.positions;
    std::printf("%s: %s genus %d, %zu fitted triangles (levels %d), orientation %d, area %.6f\n",
                argv[1], to_string(e.map.manifold).c_str(), e.map.genus, map.triangles.size(),
                e.refinement ? e.refinement->levels : 0, s.orientation(), e.area);
    {
      // Chart independence (item 2) at every node of a 6-step grid per fitted triangle.
      double dp = 0, dn = 0, dk = 0;
      int compared = 0;
      const Atlas& atlas = s.atlas();
      for (int t = 0; t < static_cast<int>(map.triangles.size()); ++t) {
        if (map.triangle_chart[t] < 0) continue;
        for (int j = 0; j <= 6; ++j)
          for (int i = 0; i + j <= 6; ++i) {
            const MeshPointChart h =
                mesh_point_chart(atlas, map, t, {double(6 - i - j) / 6, i / 6.0, j / 6.0});
            const SurfacePoint p = s.point(h.chart, h.st);
            for (int k = 0; k < atlas.chart_count(); ++k) {
              if (k == h.chart) continue;
              const auto psi = atlas.transition(h.chart, k, h.st);
              if (!psi) continue;
              const SurfacePoint q = s.point(k, psi->value);
              ++compared;
              dp = std::max(dp, (p.position - q.position).norm());
              dn = std::max(dn, (p.normal - q.normal).norm());
              dk = std::max(dk, std::abs(p.gaussian - q.gaussian) / (1 + std::abs(p.gaussian)));
            }
          }
      }
      std::printf("  chart independence: %d pairs, position %.2e, normal %.2e, K rel %.2e\n",
                  compared, dp, dn, dk);
    }
    {
      const auto start = std::chrono::steady_clock::now();
      TotalCurvatureOptions o;
      if (getenv("TOL")) o.tolerance = atof(getenv("TOL"));
      if (getenv("DEPTH")) o.max_depth = atoi(getenv("DEPTH"));
      if (getenv("TURN")) o.max_turn = atof(getenv("TURN"));
      const TotalCurvature tc = total_curvature(s, map, o);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::printf(
          "  total_curvature: ∫K dA / 4π %.9f (error bound %.2e), ∫|K| dA / 4π %.4f, %lld "
          "quadrature cells (%.1f per "
          "triangle), %lld unresolved, %.2f s\n",
          tc.integral / (4 * M_PI), tc.error / (4 * M_PI), tc.absolute / (4 * M_PI), tc.cells,
          double(tc.cells) / map.triangles.size(), tc.unresolved, seconds);
      if (tc.fold)
        std::printf(
            "  fold: triangle %d bary (%.4f %.4f %.4f) at (%.4f, %.4f, %.4f), turn %.3f, "
            "area ratio %.3e, gap %.3e, step %.3e\n",
            tc.fold->triangle, tc.fold->bary.x(), tc.fold->bary.y(), tc.fold->bary.z(),
            tc.fold->position.x(), tc.fold->position.y(), tc.fold->position.z(), tc.fold->turn,
            tc.fold->area_ratio, tc.fold->gap, tc.fold->step);
    }
    for (int k : steps) {
      int turn_t = -1;
      Eigen::Vector2d turn_a, turn_b;
      double turn = 0, integral = 0, absolute = 0, gauss_map = 0, smallest = 1e300;
      long long opposed = 0, count = 0, nan = 0;
      std::vector<double> elements;
      struct Cell {
        double weight;
        int t, i, j;
        Eigen::Vector3d where;
      };
      std::vector<Cell> cells;
      for (int t = 0; t < static_cast<int>(map.triangles.size()); ++t) {
        if (map.triangle_chart[t] < 0) continue;
        const auto& tri = map.triangles[t];
        const Eigen::Vector3d flat = (positions[tri[1]] - positions[tri[0]])
                                         .cross(positions[tri[2]] - positions[tri[0]])
                                         .normalized();
        // Grid normals for the Gauss map.
        std::vector<Eigen::Vector3d> n((k + 1) * (k + 1));
        for (int j = 0; j <= k; ++j)
          for (int i = 0; i + j <= k; ++i)
            n[j * (k + 1) + i] = sample(s, map, t, double(i) / k, double(j) / k).p.normal;
        for (int j = 0; j < k; ++j)
          for (int i = 0; i + j < k; ++i)
            for (int up = 0; up < 2; ++up) {
              if (up && i + j + 1 >= k) continue;
              const Eigen::Vector3d &a = up ? n[j * (k + 1) + i + 1] : n[j * (k + 1) + i],
                                    &b = up ? n[(j + 1) * (k + 1) + i + 1] : n[j * (k + 1) + i + 1],
                                    &c = n[(j + 1) * (k + 1) + i];
              gauss_map += solid_angle(a, b, c);
              {
                const double angle = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
                if (angle > turn) {
                  turn = angle;
                  turn_t = t;
                  turn_a = up ? Eigen::Vector2d(i + 1, j) : Eigen::Vector2d(i, j);
                  turn_b = up ? Eigen::Vector2d(i + 1, j + 1) : Eigen::Vector2d(i + 1, j);
                  turn_a /= k, turn_b /= k;
                }
              }
              // 3-point midpoint-of-edges rule (degree 2) on the cell.
              Eigen::Vector2d corner[3];
              if (!up)
                corner[0] = {i, j}, corner[1] = {i + 1, j}, corner[2] = {i, j + 1};
              else
                corner[0] = {i + 1, j}, corner[1] = {i + 1, j + 1}, corner[2] = {i, j + 1};
              double cell = 0;
              Eigen::Vector3d where = Eigen::Vector3d::Zero();
              for (int q = 0; q < 3; ++q) {
                const Eigen::Vector2d mid = (corner[q] + corner[(q + 1) % 3]) / (2.0 * k);
                const Sample x = sample(s, map, t, mid.x(), mid.y());
                const double dA = x.p.area_element * std::abs(x.jacobian) / (2.0 * k * k) / 3;
                if (!std::isfinite(x.p.gaussian)) {
                  ++nan;
                  continue;
                }
                cell += x.p.gaussian * dA;
                absolute += std::abs(x.p.gaussian) * dA;
                elements.push_back(x.p.area_element * std::abs(x.jacobian));
                smallest = std::min(smallest, elements.back());
                opposed += x.p.normal.dot(flat) < 0;
                ++count;
                where = x.p.position;
              }
              integral += cell;
              cells.push_back({cell, t, i, j, where});
            }
      }
      std::sort(elements.begin(), elements.end());
      const double median = elements.empty() ? NAN : elements[elements.size() / 2];
      std::printf(
          "  k %3d: ∫K dA/2πχ-ref: %.6f (∫K dA = %.6f, /4π %.6f), ∫|K| dA/4π %.4f, Gauss map "
          "degree %.6f, min dA/median %.3e, opposed normals %lld of %lld, NaN %lld, largest normal "
          "turn between grid neighbours %.3f rad\n",
          k, integral / (4 * M_PI), integral, integral / (4 * M_PI), absolute / (4 * M_PI),
          gauss_map / (4 * M_PI), smallest / median, opposed, count, nan, turn);
      if (turn_t >= 0) {
        // Along the segment where the normal turns most: the area element and the normal.
        double least = 1e300, at = 0;
        Eigen::Vector3d n0 = sample(s, map, turn_t, turn_a.x(), turn_a.y()).p.normal;
        for (int r = 0; r <= 2000; ++r) {
          const Eigen::Vector2d x = turn_a + (turn_b - turn_a) * (r / 2000.0);
          const Sample q = sample(s, map, turn_t, x.x(), x.y());
          const double dA = q.p.area_element * std::abs(q.jacobian);
          if (dA < least) least = dA, at = r / 2000.0;
        }
        const Eigen::Vector2d x = turn_a + (turn_b - turn_a) * at;
        const Sample q = sample(s, map, turn_t, x.x(), x.y());
        std::printf(
            "    largest turn in t %d between (%.4f, %.4f) and (%.4f, %.4f): least dA/median %.3e "
            "at "
            "%.4f of it, position (%.4f, %.4f, %.4f), K %.3e, n0.n %.3f, chart %d\n",
            turn_t, turn_a.x(), turn_a.y(), turn_b.x(), turn_b.y(), least / median, at,
            q.p.position.x(), q.p.position.y(), q.p.position.z(), q.p.gaussian,
            n0.dot(sample(s, map, turn_t, turn_b.x(), turn_b.y()).p.normal), q.chart);
      }
      std::sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) {
        return std::abs(a.weight) > std::abs(b.weight);
      });
      for (int r = 0; r < 4 && r < static_cast<int>(cells.size()); ++r)
        std::printf("    cell t %d (%d, %d): K dA %.4e at (%.3f, %.3f, %.3f)\n", cells[r].t,
                    cells[r].i, cells[r].j, cells[r].weight, cells[r].where.x(), cells[r].where.y(),
                    cells[r].where.z());
    }
  }
  return 0;
}

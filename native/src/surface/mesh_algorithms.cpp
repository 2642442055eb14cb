#include "manifold_uv/surface/mesh_algorithms.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>

#include "manifold_uv/error.h"

namespace manifold_uv {

namespace {

double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void require_positive(double spacing, const char* what) {
  if (!(spacing > 0))
    throw InputError(std::string("the ") + what +
                     " spacing (relative to the bounding diagonal) must be positive, got " +
                     std::to_string(spacing));
}

}  // namespace

void require_surfaces(const MeshEmbedding& embedding) {
  for (std::size_t c = 0; c < embedding.components.size(); ++c)
    if (!embedding.components[c].surface)
      throw InputError("component " + std::to_string(c) +
                       " has no smooth surface: " + embedding.components[c].failure);
}

MeshPoints mesh_points(const PolygonMesh& mesh, const MeshEmbedding& embedding, PointOptions o) {
  const auto start = std::chrono::steady_clock::now();
  require_positive(o.spacing, "point");
  require_surfaces(embedding);
  MeshPoints r;
  r.spacing = o.spacing;
  o.spacing *= bounding_diagonal(mesh);
  r.closest = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < embedding.components.size(); ++c) {
    const PointDistribution p = distribute_points(*embedding.components[c].surface, o);
    for (const auto& s : p.points) {
      const SurfacePoint q = embedding.components[c].surface->point(s.home.chart, s.home.st);
      r.positions.push_back(s.position);
      r.normals.push_back(q.normal);
      r.gaussian.push_back(q.gaussian);
      r.mean.push_back(q.mean);
      r.component.push_back(static_cast<int>(c));
    }
    r.iterations += p.iterations;
    r.added += p.added;
    r.deleted += p.deleted;
    r.closest = std::min(r.closest, p.closest);
  }
  if (!std::isfinite(r.closest)) r.closest = 0;
  r.seconds = since(start);
  return r;
}

MeshRegions mesh_regions(const PolygonMesh& mesh, const MeshEmbedding& embedding, RegionOptions o) {
  const auto start = std::chrono::steady_clock::now();
  require_positive(o.spacing, "region");
  require_surfaces(embedding);
  MeshRegions r;
  r.spacing = o.spacing;
  o.spacing *= bounding_diagonal(mesh);
  r.face_region.assign(mesh.face_count(), -1);
  for (std::size_t c = 0; c < embedding.components.size(); ++c) {
    const ComponentEmbedding& e = embedding.components[c];
    const double disk = M_PI * o.spacing * o.spacing / 4;
    if (disk > e.area) {
      std::ostringstream m;
      m << "the region diameter " << r.spacing << " of the bounding diagonal (" << o.spacing
        << ") gives disks of area pi (d/2)^2 = " << disk << ", larger than component " << c
        << "'s whole surface (" << e.area << "): ask for a smaller diameter";
      throw InputError(m.str());
    }
    const AreaRegions a = area_regions(*e.surface, o);
    // Each face goes to the region of its first triangle's centroid on the smooth surface.
    std::vector<Eigen::Vector3d> points;
    std::vector<int> faces;
    for (std::size_t t = 0; t < e.map.triangles.size(); ++t) {
      const int f = e.map.triangle_face[t];
      if (r.face_region[f] != -1 || e.map.triangle_chart[t] < 0) continue;
      r.face_region[f] = -2;  // taken by this triangle
      points.push_back(
          e.evaluate(static_cast<int>(t), Eigen::Vector3d::Constant(1.0 / 3)).position);
      faces.push_back(f);
    }
    const std::vector<int> ids = region_of(a, points);
    const int offset = static_cast<int>(r.area.size());
    for (std::size_t k = 0; k < faces.size(); ++k) r.face_region[faces[k]] = offset + ids[k];
    r.area.insert(r.area.end(), a.area.begin(), a.area.end());
    r.roundness.insert(r.roundness.end(), a.roundness.begin(), a.roundness.end());
  }
  std::tie(r.roundness_median, r.roundness_p90) = median_and_p90(r.roundness);
  if (!r.area.empty()) {
    double mean = 0, var = 0;
    for (double a : r.area) mean += a;
    mean /= r.area.size();
    for (double a : r.area) var += (a - mean) * (a - mean);
    const auto [lo, hi] = std::minmax_element(r.area.begin(), r.area.end());
    r.area_spread = (*hi - *lo) / mean;
    r.area_cv = std::sqrt(var / r.area.size()) / mean;
  }
  r.seconds = since(start);
  return r;
}

MeshLines mesh_lines(const PolygonMesh& mesh, const MeshEmbedding& embedding, LineOptions o) {
  const auto start = std::chrono::steady_clock::now();
  require_positive(o.spacing, "line");
  require_surfaces(embedding);
  MeshLines r;
  r.spacing = o.spacing;
  o.spacing *= bounding_diagonal(mesh);
  for (std::size_t c = 0; c < embedding.components.size(); ++c)
    for (CurvatureLine& line : trace_curvature_lines(*embedding.components[c].surface, o)) {
      r.polylines.push_back(std::move(line.points));
      r.family.push_back(line.family);
      r.component.push_back(static_cast<int>(c));
      r.closed.push_back(line.closed);
    }
  r.seconds = since(start);
  return r;
}

MeshSegmentation mesh_segmentation(const PolygonMesh& mesh, const MeshEmbedding& embedding,
                                   const SegmentOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  require_surfaces(embedding);
  MeshSegmentation r;
  std::vector<double> area;
  face_curvature(mesh, embedding, r.face_gaussian, area);
  r.segmentation = segment_by_curvature(mesh, r.face_gaussian, area, options);
  r.seconds = since(start);
  return r;
}

nlohmann::ordered_json to_json(const MeshPoints& p) {
  return {{"points", p.positions.size()}, {"spacing", p.spacing}, {"closest", p.closest},
          {"iterations", p.iterations},   {"added", p.added},     {"deleted", p.deleted},
          {"seconds", p.seconds}};
}

nlohmann::ordered_json to_json(const MeshRegions& r) {
  return {{"regions", r.area.size()},
          {"spacing", r.spacing},
          {"area_spread", r.area_spread},
          {"area_cv", r.area_cv},
          {"roundness_median", r.roundness_median},
          {"roundness_p90", r.roundness_p90},
          {"seconds", r.seconds}};
}

nlohmann::ordered_json to_json(const MeshLines& l) {
  int families[2] = {0, 0}, closed = 0;
  std::size_t vertices = 0;
  for (std::size_t k = 0; k < l.polylines.size(); ++k) {
    ++families[l.family[k] - 1];
    closed += l.closed[k];
    vertices += l.polylines[k].size();
  }
  return {{"lines", l.polylines.size()}, {"spacing", l.spacing}, {"max_lines", families[0]},
          {"min_lines", families[1]},    {"closed", closed},     {"vertices", vertices},
          {"seconds", l.seconds}};
}

nlohmann::ordered_json to_json(const MeshSegmentation& m) {
  const Segmentation& s = m.segmentation;
  return {{"segments", s.segments},
          {"thresholds", s.thresholds},
          {"segment_gaussian", s.segment_gaussian},
          {"segment_area", s.segment_area},
          {"seconds", m.seconds}};
}

}  // namespace manifold_uv

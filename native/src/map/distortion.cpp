#include "manifold_uv/map/distortion.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "manifold_uv/error.h"
#include "manifold_uv/map/n_torus_map.h"
#include "manifold_uv/topology/topology.h"

namespace manifold_uv {
namespace {

// Corners 1 and 2 in an orthonormal frame of the triangle's plane with corner 0 at the
// origin and corner 1 on the first axis, as the columns of a 2 by 2 matrix.
Eigen::Matrix2d flatten(const std::array<Eigen::Vector3d, 3>& p) {
  const Eigen::Vector3d e1 = p[1] - p[0], e2 = p[2] - p[0];
  const double l1 = e1.norm();
  Eigen::Matrix2d m = Eigen::Matrix2d::Zero();
  if (l1 == 0) {
    m(0, 1) = e2.norm();
    return m;
  }
  const Eigen::Vector3d x = e1 / l1;
  m(0, 0) = l1;
  m(0, 1) = e2.dot(x);
  m(1, 1) = (e2 - m(0, 1) * x).norm();
  return m;
}

}  // namespace

TriangleDistortion triangle_distortion(const std::array<Eigen::Vector3d, 3>& mesh,
                                       const std::array<Eigen::Vector3d, 3>& image) {
  TriangleDistortion out;
  const Eigen::Matrix2d x = flatten(mesh), q = flatten(image);
  out.mesh_area = 0.5 * std::abs(x.determinant());
  out.image_area = 0.5 * std::abs(q.determinant());
  if (out.mesh_area == 0) return out;
  // J maps the mesh triangle's frame to the image's: J x = q.
  const Eigen::Matrix2d j = q * x.inverse();
  // Singular values of a 2 by 2 matrix without cancellation: σ1 = Q + R from its conformal
  // and anti-conformal parts, σ2 = |det| / σ1.
  const double e = (j(0, 0) + j(1, 1)) / 2, f = (j(0, 0) - j(1, 1)) / 2;
  const double g = (j(1, 0) + j(0, 1)) / 2, h = (j(1, 0) - j(0, 1)) / 2;
  const double det = std::abs(j.determinant());
  out.sigma1 = std::hypot(e, h) + std::hypot(f, g);
  out.sigma2 = out.sigma1 > 0 ? det / out.sigma1 : 0.0;
  return out;
}

namespace {

// The summary over nt triangles whose corners mesh_at(t) and image_at(t) give, so callers
// need not copy 144 bytes a triangle into two arrays first (on a 442k-triangle disk that was
// 64 MB of fresh pages per call).
template <typename MeshAt, typename ImageAt>
Distortion distortion_over(std::size_t nt, MeshAt mesh_at, ImageAt image_at, double zero_area) {
  std::vector<TriangleDistortion> tri(nt);
  Distortion out;
  out.area_ratio.assign(nt, NAN);
  out.conformal.assign(nt, NAN);
  double mesh_total = 0, image_total = 0;
  for (std::size_t t = 0; t < nt; ++t) {
    tri[t] = triangle_distortion(mesh_at(t), image_at(t));
    if (!(tri[t].mesh_area > zero_area)) continue;
    mesh_total += tri[t].mesh_area;
    image_total += tri[t].image_area;
    ++out.faces;
  }
  if (out.faces == 0) return out;
  double log2_sum = 0, conformal_sum = 0, stretch2_sum = 0;
  out.area_max = 1;
  out.conformal_max = 1;
  double sigma2_min = INFINITY;
  for (std::size_t t = 0; t < nt; ++t) {
    const TriangleDistortion& d = tri[t];
    if (!(d.mesh_area > zero_area)) continue;
    const double r = (d.image_area / image_total) / (d.mesh_area / mesh_total);
    const double c = d.sigma2 > 0 ? d.sigma1 / d.sigma2 : INFINITY;
    out.area_ratio[t] = r;
    out.conformal[t] = c;
    const double lr = std::log(r);
    log2_sum += d.mesh_area * lr * lr;
    out.area_max = std::max(out.area_max, std::max(r, 1 / r));
    conformal_sum += d.mesh_area * c;
    out.conformal_max = std::max(out.conformal_max, c);
    // The image -> mesh map has singular values 1/σ2 ≥ 1/σ1; Sander et al. (2001) weigh the
    // squared per-triangle stretch by the triangle's surface area.
    stretch2_sum += d.mesh_area * (1 / (d.sigma1 * d.sigma1) + 1 / (d.sigma2 * d.sigma2)) / 2;
    sigma2_min = std::min(sigma2_min, d.sigma2);
  }
  out.area_rms = std::sqrt(log2_sum / mesh_total);
  out.conformal_mean = conformal_sum / mesh_total;
  // Scaling the image by s = sqrt(ΣA^mesh / ΣA^image) makes the areas agree.
  const double inv_s = std::sqrt(image_total / mesh_total);
  out.stretch_l2 = image_total > 0 ? inv_s * std::sqrt(stretch2_sum / mesh_total) : INFINITY;
  out.stretch_linf = sigma2_min > 0 ? inv_s / sigma2_min : INFINITY;
  return out;
}

}  // namespace

Distortion distortion(const std::vector<std::array<Eigen::Vector3d, 3>>& mesh,
                      const std::vector<std::array<Eigen::Vector3d, 3>>& image, double zero_area) {
  if (mesh.size() != image.size())
    throw InputError("distortion needs one image per mesh triangle, got " +
                     std::to_string(image.size()) + " images for " + std::to_string(mesh.size()) +
                     " triangles");
  return distortion_over(
      mesh.size(), [&](std::size_t t) -> const auto& { return mesh[t]; },
      [&](std::size_t t) -> const auto& { return image[t]; }, zero_area);
}

Distortion distortion(const std::vector<Eigen::Vector3d>& positions,
                      const std::vector<std::array<int, 3>>& triangles,
                      const std::vector<std::array<Eigen::Vector3d, 3>>& image, double zero_area) {
  if (triangles.size() != image.size())
    throw InputError("distortion needs one image per mesh triangle, got " +
                     std::to_string(image.size()) + " images for " +
                     std::to_string(triangles.size()) + " triangles");
  const int nv = static_cast<int>(positions.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int v : triangles[t])
      if (v < 0 || v >= nv)
        throw InputError("distortion: triangle " + std::to_string(t) + " has vertex " +
                         std::to_string(v) + ", expected one of the " + std::to_string(nv) +
                         " positions");
  return distortion_over(
      triangles.size(),
      [&](std::size_t t) {
        const auto& f = triangles[t];
        return std::array<Eigen::Vector3d, 3>{positions[f[0]], positions[f[1]], positions[f[2]]};
      },
      [&](std::size_t t) -> const auto& { return image[t]; }, zero_area);
}

Distortion hyperbolic_distortion(const std::vector<std::array<Eigen::Vector3d, 3>>& mesh,
                                 const std::vector<std::array<Eigen::Vector3d, 3>>& image,
                                 double zero_area) {
  std::vector<std::array<Eigen::Vector3d, 3>> flat(image.size());
  for (std::size_t t = 0; t < image.size(); ++t) {
    Complex z[3];
    for (int k = 0; k < 3; ++k) {
      z[k] = Complex(image[t][k].x(), image[t][k].y());
      if (!(std::abs(z[k]) < 1))
        throw InputError("hyperbolic_distortion: image corner " + std::to_string(k) + " of triangle " +
                         std::to_string(t) + " lies outside the open unit disk");
    }
    // Side lengths a (opposite corner 0), b, c; the flat triangle with corner 0 at the origin.
    const double a = hyperbolic_distance(z[1], z[2]), b = hyperbolic_distance(z[0], z[2]),
                 c = hyperbolic_distance(z[0], z[1]);
    const double x = c > 0 ? (b * b + c * c - a * a) / (2 * c) : 0;
    double y = std::sqrt(std::max(0.0, b * b - x * x));
    const double area = std::abs(hyperbolic_triangle_area(z[0], z[1], z[2]));
    // A needle (turbine's crowded triangles: sides of 6, area 1e-10) has b² − x² below the
    // round-off of b²; its height then comes from the exact hyperbolic area instead.
    if (!(y > 0) && c > 0) y = 2 * area / c;
    const double flat_area = 0.5 * c * y;
    const double scale = flat_area > 0 ? std::sqrt(area / flat_area) : 0;
    flat[t] = {Eigen::Vector3d::Zero(), Eigen::Vector3d(scale * c, 0, 0), Eigen::Vector3d(scale * x, scale * y, 0)};
  }
  return distortion(mesh, flat, zero_area);
}

Distortion plane_distortion(const DiskMesh& disk, const Eigen::MatrixX2d& uv) {
  if (uv.rows() != disk.vertex_count())
    throw InputError("uv has " + std::to_string(uv.rows()) + " rows, expected one per vertex (" +
                     std::to_string(disk.vertex_count()) + ")");
  Eigen::AlignedBox3d box;
  for (const auto& p : disk.positions) box.extend(p);
  const double diagonal = box.diagonal().norm();
  return distortion_over(
      disk.triangles.size(),
      [&](std::size_t t) {
        const auto& f = disk.triangles[t];
        return std::array<Eigen::Vector3d, 3>{disk.positions[f[0]], disk.positions[f[1]],
                                              disk.positions[f[2]]};
      },
      [&](std::size_t t) {
        std::array<Eigen::Vector3d, 3> image;
        for (int k = 0; k < 3; ++k)
          image[k] = Eigen::Vector3d(uv(disk.triangles[t][k], 0), uv(disk.triangles[t][k], 1), 0);
        return image;
      },
      kZeroAreaTolerance * diagonal * diagonal);
}

}  // namespace manifold_uv

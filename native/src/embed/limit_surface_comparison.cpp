#include <algorithm>
#include <cmath>
#include <string>

#include "manifold_uv/embed/limit_surface.h"
#include "manifold_uv/error.h"

namespace manifold_uv {

LimitComparison compare_with_limit(const LimitSurface& limit, double diagonal,
                                   const std::vector<Eigen::Vector3d>& samples,
                                   const std::vector<double>& gaussian) {
  if (!(diagonal > 0) || !std::isfinite(diagonal))
    throw InputError("the bounding diagonal should be positive and finite, got " +
                     std::to_string(diagonal));
  if (samples.empty()) throw InputError("no samples of the manifold surface to compare");
  if (gaussian.size() != samples.size())
    throw InputError(
        "expected one Gaussian curvature per sample: " + std::to_string(samples.size()) +
        " samples but " + std::to_string(gaussian.size()) + " curvatures");
  for (std::size_t i = 0; i < gaussian.size(); ++i)
    if (!std::isfinite(gaussian[i]))
      throw InputError("the Gaussian curvature of sample " + std::to_string(i) + " is not finite");

  const std::vector<ClosestPoint> feet = limit.closest_points(samples);
  LimitComparison result{limit.scheme(), 0, 0, 0};
  double distance_sq = 0, gaussian_sq = 0;
  for (std::size_t i = 0; i < feet.size(); ++i) {
    const double d = feet[i].distance / diagonal;
    distance_sq += d * d;
    result.distance_max = std::max(result.distance_max, d);
    // K scales as 1 / length^2, so K * diagonal^2 compares meshes of any size.
    const double k = limit.evaluate(feet[i].face, feet[i].u, feet[i].v).gaussian;
    const double dk = (gaussian[i] - k) * diagonal * diagonal;
    gaussian_sq += dk * dk;
  }
  const double n = static_cast<double>(feet.size());
  result.distance_rms = std::sqrt(distance_sq / n);
  result.gaussian_rms_difference = std::sqrt(gaussian_sq / n);
  return result;
}

}  // namespace manifold_uv

#pragma once
// Internal: a uniform 3-D bucket grid over surface positions, for the candidate neighbours of
// the §7 algorithms (a Euclidean ball holds every point within that surface distance, since
// the chord is never longer than the path). Queries return indices in ascending order, so
// nothing depends on hash order.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace manifold_uv::detail {

class PointGrid {
 public:
  explicit PointGrid(double cell) : cell_(cell) {}

  void insert(int id, const Eigen::Vector3d& p) {
    buckets_[key(cell_of(p))].push_back(id);
    if (id >= static_cast<int>(where_.size()))
      where_.resize(id + 1, Eigen::Vector3d::Constant(NAN));
    where_[id] = p;
  }
  void erase(int id) {
    auto& b = buckets_[key(cell_of(where_[id]))];
    b.erase(std::remove(b.begin(), b.end(), id), b.end());
    where_[id] = Eigen::Vector3d::Constant(NAN);
  }
  void move(int id, const Eigen::Vector3d& p) {
    erase(id);
    insert(id, p);
  }

  /// Ids within Euclidean distance r of p, ascending.
  std::vector<int> within(const Eigen::Vector3d& p, double r) const {
    std::vector<int> out;
    const Eigen::Vector3i lo = cell_of(p - Eigen::Vector3d::Constant(r));
    const Eigen::Vector3i hi = cell_of(p + Eigen::Vector3d::Constant(r));
    for (int x = lo.x(); x <= hi.x(); ++x)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int z = lo.z(); z <= hi.z(); ++z) {
          auto it = buckets_.find(key({x, y, z}));
          if (it == buckets_.end()) continue;
          for (int id : it->second)
            if ((where_[id] - p).squaredNorm() <= r * r) out.push_back(id);
        }
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  Eigen::Vector3i cell_of(const Eigen::Vector3d& p) const {
    return {static_cast<int>(std::floor(p.x() / cell_)),
            static_cast<int>(std::floor(p.y() / cell_)),
            static_cast<int>(std::floor(p.z() / cell_))};
  }
  static std::int64_t key(const Eigen::Vector3i& c) {
    return (static_cast<std::int64_t>(c.x() & 0x1FFFFF) << 42) |
           (static_cast<std::int64_t>(c.y() & 0x1FFFFF) << 21) |
           static_cast<std::int64_t>(c.z() & 0x1FFFFF);
  }

  double cell_;
  std::unordered_map<std::int64_t, std::vector<int>> buckets_;
  std::vector<Eigen::Vector3d> where_;
};

}  // namespace manifold_uv::detail

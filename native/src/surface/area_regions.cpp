#include "manifold_uv/surface/area_regions.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <set>

#include "manifold_uv/error.h"
#include "manifold_uv/surface/surface_distance.h"
#include "point_grid.h"

namespace manifold_uv {

namespace {

struct Link {
  int cell;
  double length;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

// Flood fill by surface distance from `sources` over cells where `open` allows, up to `reach`:
// each reached cell gets the index (into sources) of its nearest source.
std::vector<int> grow(const std::vector<std::vector<Link>>& links, const std::vector<int>& sources,
                      double reach, const std::vector<char>* open = nullptr) {
  const int n = static_cast<int>(links.size());
  std::vector<double> dist(n, kInf);
  std::vector<int> owner(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int k = 0; k < static_cast<int>(sources.size()); ++k) {
    dist[sources[k]] = 0;
    owner[sources[k]] = k;
    queue.push({0.0, sources[k]});
  }
  while (!queue.empty()) {
    const auto [d, c] = queue.top();
    queue.pop();
    if (d > dist[c]) continue;
    for (const Link& l : links[c]) {
      const double e = d + l.length;
      if (e > reach || (open && !(*open)[l.cell])) continue;
      if (e < dist[l.cell] || (e == dist[l.cell] && owner[c] < owner[l.cell])) {
        dist[l.cell] = e;
        owner[l.cell] = owner[c];
        queue.push({e, l.cell});
      }
    }
  }
  return owner;
}

// The cell of `members` nearest to their area-weighted centroid in space.
int middle(const std::vector<PartitionCell>& cells, const std::vector<int>& members) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double area = 0;
  for (int c : members) {
    sum += cells[c].area * cells[c].centre.position;
    area += cells[c].area;
  }
  const Eigen::Vector3d centroid =
      area > 0 ? Eigen::Vector3d(sum / area) : cells[members[0]].centre.position;
  int best = members[0];
  for (int c : members)
    if ((cells[c].centre.position - centroid).squaredNorm() <
        (cells[best].centre.position - centroid).squaredNorm())
      best = c;
  return best;
}

// Greedy seeds: cells in order, each a centre unless one lies within `spacing` (by surface
// distance over the links), so that disks of radius spacing/2 around them touch but do not
// overlap, and every cell is within `spacing` of a centre.
std::vector<int> spaced_seeds(const std::vector<std::vector<Link>>& links, double spacing) {
  const int n = static_cast<int>(links.size());
  std::vector<char> is_centre(n, 0);
  std::vector<int> centres;
  for (int c = 0; c < n; ++c) {
    const std::vector<int> owner = grow(links, {c}, spacing);
    bool near = false;
    for (int x = 0; x < n && !near; ++x) near = owner[x] == 0 && is_centre[x];
    if (near) continue;
    is_centre[c] = 1;
    centres.push_back(c);
  }
  return centres;
}

// §7.3's first step: grow a disk of radius `radius` from a start cell over the cells no region
// holds yet, put the region's centre in the middle of what it reached and grow the disk again
// from there; the next start is the first free cell that touches a region (the first free
// cell at all when the rest is cut off), until every cell is held. Cost: two bounded flood
// fills per region and a scan for the next start.
std::vector<int> grown_seeds(const std::vector<PartitionCell>& cells,
                             const std::vector<std::vector<Link>>& links, double radius) {
  const int n = static_cast<int>(links.size());
  std::vector<char> free(n, 1);
  std::vector<int> centres;
  int left = n;
  auto reached = [&](int source, double reach) {
    std::vector<int> members;
    const std::vector<int> owner = grow(links, {source}, reach, &free);
    for (int c = 0; c < n; ++c)
      if (owner[c] == 0) members.push_back(c);
    return members;
  };
  std::vector<int> last;  // the cells of the region grown last
  while (left > 0) {
    // The paper starts the next region at a point touching the one just grown; when that one
    // has no free neighbour left, at one touching any region, else anywhere free.
    int start = -1;
    for (int c : last)
      for (const Link& l : links[c])
        if (free[l.cell] && (start < 0 || l.cell < start)) start = l.cell;
    for (int c = 0; c < n && start < 0; ++c) {
      if (!free[c]) continue;
      for (const Link& l : links[c])
        if (!free[l.cell]) {
          start = c;
          break;
        }
    }
    if (start < 0) start = static_cast<int>(std::find(free.begin(), free.end(), 1) - free.begin());
    // The start lies on the regions' border, so the free cells within a diameter of it have
    // their middle about a radius inside: the centre of a disk that just touches the border.
    const int centre = middle(cells, reached(start, 2 * radius));
    std::vector<int> members = reached(centre, radius);
    if (std::find(members.begin(), members.end(), start) == members.end())
      members.push_back(start);  // so that every round frees the start and the loop ends
    for (int c : members) free[c] = 0;
    left -= static_cast<int>(members.size());
    centres.push_back(centre);
    last = std::move(members);
  }
  return centres;
}

}  // namespace

AreaRegions area_regions(const Embedding& surface, const RegionOptions& o) {
  if (!(o.spacing > 0))
    throw InputError("the region diameter must be positive, got " + std::to_string(o.spacing));
  if (o.iterations < 0) throw InputError("the region iteration count must not be negative");
  if (!(o.drop_fraction >= 0 && o.drop_fraction < o.new_fraction))
    throw InputError("regions need 0 <= drop_fraction < new_fraction, got " +
                     std::to_string(o.drop_fraction) + " and " + std::to_string(o.new_fraction));
  const double d = o.spacing, radius = d / 2, disk = M_PI * radius * radius;
  AreaRegions r;
  // Cells below π d² / 10: a side of 0.9 · d √(π/10) leaves room for the area element's spread.
  r.cells =
      partition_grid(surface, partition_resolution(surface, 0.9 * d * std::sqrt(M_PI / 10), 600));
  const int n = static_cast<int>(r.cells.size());

  // Neighbours: cells whose centres lie within 1.5 cell sides (the eight directions of the
  // grid, and the cells across a partition border).
  double widest = 0;
  for (const auto& c : r.cells) widest = std::max(widest, std::sqrt(c.area));
  detail::PointGrid grid(1.5 * widest);
  for (int i = 0; i < n; ++i) grid.insert(i, r.cells[i].centre.position);
  const SurfaceDistance distance(surface);
  std::vector<std::vector<Link>> links(n);
  for (int i = 0; i < n; ++i) {
    const double side_i = std::sqrt(r.cells[i].area);
    for (int j : grid.within(r.cells[i].centre.position, 1.5 * widest)) {
      if (j <= i) continue;
      const double reach = 1.5 * std::max(side_i, std::sqrt(r.cells[j].area));
      if ((r.cells[i].centre.position - r.cells[j].centre.position).norm() > reach) continue;
      const double l = distance(r.cells[i].centre, r.cells[j].centre);
      links[i].push_back({j, l});
      links[j].push_back({i, l});
    }
  }

  // Seeds d apart, whose disks of radius d/2 just touch, or the paper's greedy growth.
  std::vector<int> centres = o.seeding == RegionSeeding::spaced
                                 ? spaced_seeds(links, d)
                                 : grown_seeds(r.cells, links, radius);

  for (int iter = 0; iter < o.iterations; ++iter) {
    const std::vector<int> owner = grow(links, centres, radius);
    std::vector<std::vector<int>> members(centres.size());
    std::vector<double> area(centres.size(), 0.0);
    for (int c = 0; c < n; ++c)
      if (owner[c] >= 0) {
        members[owner[c]].push_back(c);
        area[owner[c]] += r.cells[c].area;
      }
    std::vector<int> moved_centres;
    for (std::size_t k = 0; k < centres.size(); ++k)
      if (area[k] >= o.drop_fraction * disk) moved_centres.push_back(middle(r.cells, members[k]));
    // Unclaimed pieces big enough for a region get covered afresh (a large one by several).
    std::vector<char> unclaimed(n);
    for (int c = 0; c < n; ++c) unclaimed[c] = owner[c] < 0;
    for (int c = 0; c < n; ++c) {
      if (!unclaimed[c]) continue;
      std::vector<char> piece(n, 0);
      std::vector<int> stack{c};
      unclaimed[c] = 0;
      piece[c] = 1;
      double piece_area = 0;
      while (!stack.empty()) {
        const int x = stack.back();
        stack.pop_back();
        piece_area += r.cells[x].area;
        for (const Link& l : links[x])
          if (unclaimed[l.cell]) {
            unclaimed[l.cell] = 0;
            piece[l.cell] = 1;
            stack.push_back(l.cell);
          }
      }
      if (piece_area >= o.new_fraction * disk) {
        std::vector<int> members;
        for (int x = 0; x < n; ++x)
          if (piece[x]) members.push_back(x);
        moved_centres.push_back(middle(r.cells, members));
      }
    }
    std::sort(moved_centres.begin(), moved_centres.end());
    moved_centres.erase(std::unique(moved_centres.begin(), moved_centres.end()),
                        moved_centres.end());
    std::vector<int> previous = centres;
    std::sort(previous.begin(), previous.end());
    centres = moved_centres;
    if (centres == previous) break;
  }

  // Every cell to its nearest centre; a piece no centre reaches (a part of the surface the
  // cells do not link to the rest) gets a centre of its own.
  for (;;) {
    r.cell_region = grow(links, centres, kInf);
    const auto lost = std::find(r.cell_region.begin(), r.cell_region.end(), -1);
    if (lost == r.cell_region.end()) break;
    centres.push_back(static_cast<int>(lost - r.cell_region.begin()));
  }
  r.centre = centres;
  r.area.assign(centres.size(), 0.0);
  for (int c = 0; c < n; ++c) r.area[r.cell_region[c]] += r.cells[c].area;
  if (!r.area.empty()) {
    double mean = 0, var = 0;
    for (double a : r.area) mean += a;
    mean /= r.area.size();
    for (double a : r.area) var += (a - mean) * (a - mean);
    const auto [lo, hi] = std::minmax_element(r.area.begin(), r.area.end());
    r.area_spread = (*hi - *lo) / mean;
    r.area_cv = std::sqrt(var / r.area.size()) / mean;
  }
  return r;
}

std::vector<int> region_of(const AreaRegions& regions, const std::vector<Eigen::Vector3d>& points) {
  double widest = 0;
  for (const auto& c : regions.cells) widest = std::max(widest, std::sqrt(c.area));
  detail::PointGrid grid(std::max(widest, 1e-12));
  for (int i = 0; i < static_cast<int>(regions.cells.size()); ++i)
    grid.insert(i, regions.cells[i].centre.position);
  std::vector<int> out;
  out.reserve(points.size());
  for (const Eigen::Vector3d& p : points) {
    int best = -1;
    for (double r = widest; best < 0 && !regions.cells.empty(); r *= 2) {
      double nearest = kInf;
      for (int c : grid.within(p, r)) {
        const double e = (regions.cells[c].centre.position - p).squaredNorm();
        if (e < nearest) {
          nearest = e;
          best = c;
        }
      }
    }
    out.push_back(best < 0 ? -1 : regions.cell_region[best]);
  }
  return out;
}

}  // namespace manifold_uv

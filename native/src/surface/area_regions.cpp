#include "manifold_uv/surface/area_regions.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <set>
#include <sstream>
#include <tuple>
#include <unordered_map>

#include "manifold_uv/error.h"
#include "manifold_uv/surface/surface_distance.h"
#include "point_grid.h"

namespace manifold_uv {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The cells and which of them touch: the paper keeps each square's closest neighbours in the
// eight directions (several where the neighbour was split further, across charts through the
// transitions); here every cell whose centre lies within the two cells' radii, on the surface,
// which holds those and, at chart borders, the cells of the neighbouring chart.
class CellGraph {
 public:
  const std::vector<PartitionCell>& cells;
  const SurfaceDistance& distance;
  std::vector<std::vector<int>> links;

  CellGraph(const std::vector<PartitionCell>& c, const SurfaceDistance& d)
      : cells(c), distance(d), links(c.size()) {
    const int n = static_cast<int>(cells.size());
    double widest = 0;
    for (const auto& cell : cells) widest = std::max(widest, cell.radius);
    detail::PointGrid grid(std::max(2.2 * widest, 1e-12));
    for (int i = 0; i < n; ++i) grid.insert(i, cells[i].centre.position);
    for (int i = 0; i < n; ++i)
      for (int j : grid.within(cells[i].centre.position, 2.2 * widest)) {
        if (j <= i) continue;
        // 1.1: the radii are read at the centres, the area element varies over a cell.
        const double reach = 1.1 * (cells[i].radius + cells[j].radius);
        // The chord bounds the surface distance from below; the surface distance keeps out
        // cells close in space across a fold.
        if ((cells[i].centre.position - cells[j].centre.position).norm() > reach) continue;
        if (distance(cells[i].centre, cells[j].centre) > reach) continue;
        links[i].push_back(j);
        links[j].push_back(i);
      }
  }
  int size() const { return static_cast<int>(cells.size()); }

  // The surface distance from cell `centre` to cell `c`. Remembered: most centres stay put
  // over the last rounds, and their disks are measured again (a lookup never depends on the
  // map's order, only its cost does).
  double from(int centre, int c) const {
    const std::uint64_t key =
        static_cast<std::uint64_t>(centre) << 32 | static_cast<std::uint32_t>(c);
    const auto [it, fresh] = measured.try_emplace(key, 0.0);
    if (fresh) it->second = distance(cells[centre].centre, cells[c].centre);
    return it->second;
  }

 private:
  mutable std::unordered_map<std::uint64_t, double> measured;
};

struct Flood {
  /// Per cell: the index (into the sources) of the region that claimed it, or −1, and its
  /// surface distance from that source.
  std::vector<int> owner;
  std::vector<double> distance;
  /// The cells a fill measured (to reset them for the next fill: bounded fills touch few), and
  /// per cell the source that measured it last.
  std::vector<int> touched, measured_by;
};

// Flood fill from `sources` over the links (and the cells `open` allows), claiming cells in the
// order of their surface distance from the source whose flood reached them, up to `reach`: the
// circles grow together and stop where they bump. Measuring each cell from the centre, not
// summing link lengths, keeps the disks round on anisotropic cells. `f` is reused: only the
// cells of its previous fill are reset.
void flood(const CellGraph& g, const std::vector<int>& sources, double reach, Flood& f,
           const std::vector<char>* open = nullptr) {
  const int n = g.size();
  if (static_cast<int>(f.owner.size()) != n) {
    f.owner.assign(n, -1);
    f.distance.assign(n, kInf);
    f.measured_by.assign(n, -1);
    f.touched.clear();
  }
  for (int c : f.touched) {
    f.owner[c] = -1;
    f.distance[c] = kInf;
    f.measured_by[c] = -1;
  }
  f.touched.clear();
  using Item = std::tuple<double, int, int>;  // distance, cell, source
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  auto measure = [&](int x, int k, double e) {
    if (f.measured_by[x] < 0) f.touched.push_back(x);
    f.measured_by[x] = k;
    queue.push({e, x, k});
  };
  for (int k = 0; k < static_cast<int>(sources.size()); ++k) measure(sources[k], k, 0.0);
  while (!queue.empty()) {
    const auto [d, c, k] = queue.top();
    queue.pop();
    if (f.owner[c] >= 0) continue;
    f.owner[c] = k;
    f.distance[c] = d;
    for (int x : g.links[c]) {
      // A source measures a cell once per run of its claims (a repeat would give the same item).
      if (f.owner[x] >= 0 || (open && !(*open)[x]) || f.measured_by[x] == k) continue;
      const double e = g.from(sources[k], x);
      if (e <= reach) measure(x, k, e);
    }
  }
}

Flood flood(const CellGraph& g, const std::vector<int>& sources, double reach) {
  Flood f;
  flood(g, sources, reach, f);
  return f;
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

// Cells in order, each a centre unless one lies within `spacing` on the surface, so that disks
// of radius spacing/2 around them touch but do not overlap.
std::vector<int> spaced_seeds(const CellGraph& g, double spacing) {
  detail::PointGrid grid(spacing);
  std::vector<int> centres;
  for (int c = 0; c < g.size(); ++c) {
    bool near = false;
    // Chords are no longer than surface distances: only centres within the ball can be near.
    for (int k : grid.within(g.cells[c].centre.position, spacing))
      if (g.distance(g.cells[centres[k]].centre, g.cells[c].centre) < spacing) {
        near = true;
        break;
      }
    if (near) continue;
    grid.insert(static_cast<int>(centres.size()), g.cells[c].centre.position);
    centres.push_back(c);
  }
  return centres;
}

// §7.3's first step: grow a disk of radius `radius` from a start cell over the cells no region
// holds yet, put the region's centre in the middle of what it reached and grow the disk again
// from there; the next start is the first free cell that touches a region (the first free
// cell at all when the rest is cut off), until every cell is held. Cost: two bounded flood
// fills per region.
std::vector<int> grown_seeds(const CellGraph& g, double radius) {
  const int n = g.size();
  std::vector<char> free(n, 1);
  std::vector<int> centres;
  int left = n;
  Flood f;
  auto reached = [&](int source, double reach) {
    flood(g, {source}, reach, f, &free);
    std::vector<int> members;
    for (int c : f.touched)
      if (f.owner[c] == 0) members.push_back(c);
    std::sort(members.begin(), members.end());
    return members;
  };
  // Free cells touching a held one; the first is the next start when the last region has no
  // free neighbour left.
  std::set<int> frontier;
  std::vector<int> last;  // the cells of the region grown last
  int scan = 0;           // cells before it are held, or have no held neighbour
  while (left > 0) {
    // The paper starts the next region at a point touching the one just grown; when that one
    // has no free neighbour left, at one touching any region, else anywhere free.
    int start = -1;
    for (int c : last)
      for (int x : g.links[c])
        if (free[x] && (start < 0 || x < start)) start = x;
    if (start < 0 && !frontier.empty()) start = *frontier.begin();
    while (start < 0 && scan < n)
      if (free[scan])
        start = scan;
      else
        ++scan;
    // The start lies on the regions' border, so the free cells within a diameter of it have
    // their middle about a radius inside: the centre of a disk that just touches the border.
    const int centre = middle(g.cells, reached(start, 2 * radius));
    std::vector<int> members = reached(centre, radius);
    if (std::find(members.begin(), members.end(), start) == members.end())
      members.push_back(start);  // so that every round frees the start and the loop ends
    for (int c : members) {
      free[c] = 0;
      frontier.erase(c);
    }
    for (int c : members)
      for (int x : g.links[c])
        if (free[x]) frontier.insert(x);
    left -= static_cast<int>(members.size());
    centres.push_back(centre);
    last = std::move(members);
  }
  return centres;
}

// One relaxation round: grow from all centres up to the radius; drop regions below `drop`
// (smallest first, never two neighbours in a round, so that a crowded patch loses one region,
// not all); move the others to their middles; seed unclaimed pieces of at least `fresh` area.
std::vector<int> relax(const CellGraph& g, const std::vector<int>& centres, double radius,
                       double drop, double fresh) {
  const int n = g.size(), regions = static_cast<int>(centres.size());
  const Flood f = flood(g, centres, radius);
  std::vector<std::vector<int>> members(regions);
  std::vector<double> area(regions, 0.0);
  for (int c = 0; c < n; ++c)
    if (f.owner[c] >= 0) {
      members[f.owner[c]].push_back(c);
      area[f.owner[c]] += g.cells[c].area;
    }
  std::vector<std::vector<int>> touching(regions);
  for (int c = 0; c < n; ++c)
    for (int x : g.links[c])
      if (f.owner[c] >= 0 && f.owner[x] >= 0 && f.owner[c] != f.owner[x])
        touching[f.owner[c]].push_back(f.owner[x]);
  std::vector<int> small;
  for (int k = 0; k < regions; ++k)
    if (area[k] < drop) small.push_back(k);
  std::sort(small.begin(), small.end(),
            [&](int a, int b) { return std::tie(area[a], a) < std::tie(area[b], b); });
  std::vector<char> dropped(regions, 0);
  for (int k : small) {
    bool beside = false;
    for (int j : touching[k]) beside = beside || dropped[j];
    if (!beside) dropped[k] = 1;
  }
  std::vector<int> moved;
  for (int k = 0; k < regions; ++k)
    if (!dropped[k] && !members[k].empty()) moved.push_back(middle(g.cells, members[k]));
  // Unclaimed pieces big enough for a region get a centre.
  std::vector<char> unclaimed(n);
  for (int c = 0; c < n; ++c) unclaimed[c] = f.owner[c] < 0;
  for (int c = 0; c < n; ++c) {
    if (!unclaimed[c]) continue;
    std::vector<int> piece{c}, stack{c};
    unclaimed[c] = 0;
    double piece_area = 0;
    while (!stack.empty()) {
      const int x = stack.back();
      stack.pop_back();
      piece_area += g.cells[x].area;
      for (int y : g.links[x])
        if (unclaimed[y]) {
          unclaimed[y] = 0;
          piece.push_back(y);
          stack.push_back(y);
        }
    }
    if (piece_area >= fresh) moved.push_back(middle(g.cells, piece));
  }
  std::sort(moved.begin(), moved.end());
  moved.erase(std::unique(moved.begin(), moved.end()), moved.end());
  return moved;
}

}  // namespace

std::pair<double, double> median_and_p90(std::vector<double> v) {
  if (v.empty()) return {0.0, 0.0};
  std::sort(v.begin(), v.end());
  const auto rank = [&](double q) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(q * v.size())) - 1)];
  };
  return {rank(0.5), rank(0.9)};
}

AreaRegions area_regions(const Embedding& surface, const RegionOptions& o) {
  if (!(o.spacing > 0))
    throw InputError("the region diameter must be positive, got " + std::to_string(o.spacing));
  if (o.iterations < 0 || o.centroid_rounds < 0)
    throw InputError("the region iteration and centroid round counts must not be negative, got " +
                     std::to_string(o.iterations) + " and " + std::to_string(o.centroid_rounds));
  if (!(o.drop_fraction >= 0 && o.drop_fraction < o.new_fraction))
    throw InputError("regions need 0 <= drop_fraction < new_fraction, got " +
                     std::to_string(o.drop_fraction) + " and " + std::to_string(o.new_fraction));
  if (!(o.cells_per_disk >= 2.5))
    throw InputError("regions need cells_per_disk >= 2.5 (cells below pi d^2 / 10), got " +
                     std::to_string(o.cells_per_disk));
  if (o.max_cells < 1) throw InputError("regions need max_cells >= 1");
  const double d = o.spacing, radius = d / 2, disk = M_PI * radius * radius;
  // The surface's area from a coarse grid, to refuse a diameter too large for it and to keep
  // the cell count within max_cells.
  double surface_area = 0;
  for (const PartitionCell& c : partition_grid(surface, 16)) surface_area += c.area;
  if (disk > surface_area) {
    std::ostringstream m;
    m << "the region diameter " << d << " gives disks of area pi (d/2)^2 = " << disk
      << ", larger than the whole surface (" << surface_area << "): ask for a smaller diameter";
    throw InputError(m.str());
  }
  // Quadtree leaves hold between a quarter of the bound and the bound, about half on average.
  const double cell_area = std::max(disk / o.cells_per_disk, 2 * surface_area / o.max_cells);
  AreaRegions r;
  r.cells = partition_cells(surface, cell_area);
  const SurfaceDistance distance(surface);
  const CellGraph g(r.cells, distance);
  const int n = g.size();

  std::vector<int> centres =
      o.seeding == RegionSeeding::spaced ? spaced_seeds(g, d) : grown_seeds(g, radius);
  std::sort(centres.begin(), centres.end());
  for (int iter = 0; iter < o.iterations; ++iter) {
    std::vector<int> moved =
        relax(g, centres, radius, o.drop_fraction * disk, o.new_fraction * disk);
    if (moved == centres) break;
    centres = std::move(moved);
  }

  // The final regions are not capped at d/2: centre them on those too (Lloyd's step of a
  // centroidal Voronoi tessellation), which evens out their areas and shapes.
  for (int round = 0; round < o.centroid_rounds; ++round) {
    const Flood v = flood(g, centres, kInf);
    std::vector<std::vector<int>> members(centres.size());
    for (int c = 0; c < n; ++c)
      if (v.owner[c] >= 0) members[v.owner[c]].push_back(c);
    std::vector<int> moved;
    for (const std::vector<int>& m : members)
      if (!m.empty()) moved.push_back(middle(r.cells, m));
    std::sort(moved.begin(), moved.end());
    moved.erase(std::unique(moved.begin(), moved.end()), moved.end());
    if (moved == centres) break;
    centres = std::move(moved);
  }

  // Every cell to its nearest centre; a piece no centre reaches (a part of the surface the
  // cells do not link to the rest) gets a centre of its own.
  Flood f;
  for (;;) {
    f = flood(g, centres, kInf);
    const auto lost = std::find(f.owner.begin(), f.owner.end(), -1);
    if (lost == f.owner.end()) break;
    centres.push_back(static_cast<int>(lost - f.owner.begin()));
  }
  r.cell_region = f.owner;
  r.centre = centres;
  const int regions = static_cast<int>(centres.size());
  r.area.assign(regions, 0.0);
  std::vector<double> outer(regions, 0.0), inner(regions, kInf);
  for (int c = 0; c < n; ++c) {
    r.area[r.cell_region[c]] += r.cells[c].area;
    outer[r.cell_region[c]] = std::max(outer[r.cell_region[c]], f.distance[c]);
  }
  // The nearest cell of another region, measured from this region's centre.
  std::vector<std::vector<int>> measured(regions);
  for (int c = 0; c < n; ++c)
    for (int x : g.links[c]) {
      const int k = r.cell_region[c];
      if (r.cell_region[x] == k) continue;
      if (std::find(measured[k].begin(), measured[k].end(), x) != measured[k].end()) continue;
      measured[k].push_back(x);
      inner[k] = std::min(inner[k], g.from(centres[k], x));
    }
  r.roundness.resize(regions);
  for (int k = 0; k < regions; ++k)
    r.roundness[k] = std::isfinite(inner[k]) && inner[k] > 0 ? outer[k] / inner[k] : 1.0;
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
  return r;
}

std::vector<int> region_of(const AreaRegions& regions, const std::vector<Eigen::Vector3d>& points) {
  double widest = 0;
  for (const auto& c : regions.cells) widest = std::max(widest, c.radius);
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

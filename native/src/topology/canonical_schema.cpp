#include "manifold_uv/topology/canonical_schema.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <queue>
#include <set>
#include <stdexcept>
#include <string>

#include "manifold_uv/error.h"
#include "manifold_uv/mesh/halfedge_mesh.h"
#include "manifold_uv/topology/homology_basis.h"
#include "manifold_uv/topology/one_vertex_system.h"

namespace manifold_uv {
namespace {

using Edge = std::pair<int, int>;
Edge key(int a, int b) { return std::minmax(a, b); }

std::set<Edge> greedy_cut(CanonicalSchema& s);
bool moves_from_cut(CanonicalSchema& s, const CanonicalSchemaOptions& options, std::size_t budget,
                    std::set<Edge> cut);

// split_edges without its checks, for edges read off the surface and off the loops.
void split_checked_edges(CanonicalSchema& s, const std::vector<std::array<int, 2>>& edges);

// The refined surface with its cut graph K (a set of edges whose complement is one disk),
// and the disk's boundary read off K.
// Refinements around the cut before a path may cross triangles.
constexpr int kLaneRounds = 3;
// Base vertices tried for the shortest greedy system.
constexpr int kBaseCandidates = 16;
// Tightening adds lanes for a side only where a way across triangles is this much shorter.
constexpr double kLaneGain = 0.9;
// Bases tried in all where the loops from the best greedy system end longer than
// kRetryRatio times that system (measured: couplingdown 4.9; generated genus 4–6 2.2–2.5,
// helmet 2.0, every other CGAL mesh of genus 2–4 at most 1.6).
constexpr int kBaseTrials = 3;
constexpr double kRetryRatio = 3.0;
// Above this genus a twisted marking is kept as it is: a handle slide weighs every (corner,
// corner, side) triple, (4n)^3 candidate words of 4n letters per move, 8n moves (cheese,
// genus 133: 1.5e8 words per move).
constexpr int kTwistedMaxGenus = 16;
// Handle slides per handle and tightening passes there.
constexpr int kTwistedSlides = 8;
constexpr int kTwistedPasses = 16;
// Above this genus the surface is not subdivided before the moves: their lanes refine it
// where the paths need room anyway, and a subdivision first makes every move's searches and
// rebuilds larger. Measured on cheese (genus 133, 17,786 triangles), at the 640th of its
// vertex moves: subdivided to 71k triangles first, 330k triangles and 62.7 s of CPU; not
// subdivided, 222k triangles and 24 s at the 620th (and the 2000·n target would have been
// 284k triangles before any move). The CGAL meshes of genus 2-11 and the generated ones of
// genus 2-8 stay below it, so their loops are unchanged.
constexpr int kSubdividedMaxGenus = 16;
// Vertex moves without a corner vertex merged away before the moves keep to one vertex.
constexpr int kStalledMoves = 8;

class CutSurface {
 public:
  CutSurface(CanonicalSchema& s, std::set<Edge> cut, int base)
      : s_(s), cut_(std::move(cut)), base_(base) {
    rebuild();
  }

  const HalfedgeMesh& he() const { return *he_; }
  bool in_cut(int h) const { return in_cut_[h]; }
  const std::set<Edge>& cut() const { return cut_; }
  // The boundary walk: the cut's halfedges in order round the disk, the disk on their left.
  const std::vector<int>& walk() const { return walk_; }
  int degree(int v) const { return degree_[v]; }
  // The base stays a corner throughout, so that the loops end up there.
  bool corner_vertex(int v) const { return v == base_ || (degree_[v] != 2 && degree_[v] > 0); }

  // The disk continues from h's head to the next cut halfedge leaving it.
  int next_boundary(int h) const {
    int g = he_->next(h);
    while (!in_cut_[g]) g = he_->rotate(g);
    return g;
  }
  // Faces of the corner after walk halfedge h (the disk's angle at head(h)).
  std::vector<int> corner_faces(int h) const {
    std::vector<int> faces;
    int g = he_->next(h);
    faces.push_back(he_->face(g));
    while (!in_cut_[g]) {
      g = he_->rotate(g);
      faces.push_back(he_->face(g));
    }
    return faces;
  }

  // Removes cut vertices of degree 1 (a side folded back on itself) until none is left.
  void prune() {
    bool changed = true, any = false;
    while (changed) {
      changed = false;
      std::vector<int> deg(s_.positions.size(), 0);
      for (const auto& [a, b] : cut_) ++deg[a], ++deg[b];
      for (auto it = cut_.begin(); it != cut_.end();) {
        if ((deg[it->first] == 1 && it->first != base_) ||
            (deg[it->second] == 1 && it->second != base_)) {
          --deg[it->first], --deg[it->second];
          it = cut_.erase(it);
          changed = any = true;
        } else {
          ++it;
        }
      }
    }
    if (any) rebuild_cut();
  }

  // The shortest path along edges between interior vertices from the corner after walk step
  // pe to the corner after walk step qe (named by their ends, as refinement renumbers
  // halfedges), as vertices, the corners' vertex at both ends; empty when there is none.
  std::vector<int> edge_path(const Edge& pe, const Edge& qe) const {
    std::vector<int> out;
    for (const Step& st : find_path(halfedge(pe), halfedge(qe), true, false))
      out.push_back(st.vertex);
    return out;
  }

  // The length of the shortest way between the same corners through the disk's interior,
  // across triangles (centroids, edge midpoints) where no edge is left: what a path could
  // gain once lanes are added.
  double interior_length(const Edge& pe, const Edge& qe) const {
    find_path(halfedge(pe), halfedge(qe), true, true, 1.0);
    return dist_[he_->vertex_count() + he_->face_count()];  // END
  }

  // Lengths of the shortest edge paths through the disk's interior from the corner after walk
  // step `from` to the corner after each of `to` (infinity where there is none): one search.
  std::vector<double> corner_distances(const Edge& from, const std::vector<Edge>& to) const {
    const HalfedgeMesh& m = *he_;
    auto edge_length = [&](int h) {
      return (s_.positions[m.head(h)] - s_.positions[m.tail(h)]).norm();
    };
    dist_.assign(m.vertex_count(), std::numeric_limits<double>::infinity());
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    auto relax = [&](int y, double d) {
      if (degree_[y] == 0 && d < dist_[y]) dist_[y] = d, queue.push({d, y});
    };
    for (int g : corner_halfedges(halfedge(from))) relax(m.head(g), edge_length(g));
    while (!queue.empty()) {
      const auto [d, x] = queue.top();
      queue.pop();
      if (d > dist_[x]) continue;
      const int h0 = m.vertex_halfedge(x);
      int h = h0;
      do relax(m.head(h), d + edge_length(h)), h = m.rotate(h);
      while (h != h0);
    }
    std::vector<double> out;
    for (const Edge& e : to) {
      double best = std::numeric_limits<double>::infinity();
      for (int g : corner_halfedges(halfedge(e)))
        best = std::min(best, dist_[m.head(g)] + edge_length(g));
      out.push_back(best);
    }
    return out;
  }

  // One round of lanes round the cut vertices next to that way.
  void lanes_along(const Edge& pe, const Edge& qe) {
    std::vector<char> crowded(s_.positions.size(), 0);
    for (const Step& st : find_path(halfedge(pe), halfedge(qe), true, true))
      if (st.face >= 0)
        for (int v : s_.triangles[st.face])
          if (degree_[v] > 0) crowded[v] = 1;
    add_lanes(crowded);
  }

  // Takes the edges of vertex path `old_side` out of the cut and those of `new_side` in; the
  // caller keeps the cut one disk.
  void replace(const std::vector<int>& old_side, const std::vector<int>& new_side) {
    for (std::size_t i = 0; i + 1 < old_side.size(); ++i)
      cut_.erase(key(old_side[i], old_side[i + 1]));
    for (std::size_t i = 0; i + 1 < new_side.size(); ++i)
      cut_.insert(key(new_side[i], new_side[i + 1]));
    rebuild_cut();
  }

  // Cuts the disk along a path from the corner after walk halfedge p to the corner after
  // walk halfedge q through the disk's interior, then glues it back along the side made of
  // halfedges `side`. The path follows edges between interior vertices where it can; where
  // it cannot (a corner with no interior vertex, a gap between cut edges) it passes through
  // triangle centroids and edge midpoints, which refines those triangles.
  void cut_and_paste(int p, int q, const std::vector<int>& side) {
    // Cut edges are never split, so the walk halfedges are found again by their ends after
    // the surface is refined.
    std::vector<Edge> side_edges;
    for (int h : side) side_edges.push_back({he_->tail(h), he_->head(h)});
    const Edge pe{he_->tail(p), he_->head(p)}, qe{he_->tail(q), he_->head(q)};
    std::vector<Step> path = laned_path(pe, qe);
    p = halfedge(pe), q = halfedge(qe);
    if (path.empty()) path = find_path(p, q, true, true);
    if (path.empty())
      throw std::logic_error("canonical_schema: no path inside the disk between two corners");
    std::set<Edge> along, crossed;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
      if (path[i].vertex >= 0 && path[i + 1].vertex >= 0)
        along.insert(key(path[i].vertex, path[i + 1].vertex));
    const HalfedgeMesh& m = *he_;
    bool conflict = false;
    for (const Step& st : path)
      if (st.via >= 0) conflict = conflict || along.count(key(m.tail(st.via), m.head(st.via)));
    if (conflict) path = find_path(p, q, false, true);

    std::map<int, int> centre;  // face -> centroid vertex
    std::map<int, int> mid;     // halfedge (both sides) -> midpoint vertex
    std::vector<int> curve;     // the path's vertices
    for (const Step& st : path) {
      if (st.vertex >= 0) {
        curve.push_back(st.vertex);
        continue;
      }
      if (st.via >= 0) {
        const int v =
            add_vertex(0.5 * (s_.positions[m.tail(st.via)] + s_.positions[m.head(st.via)]));
        mid[st.via] = mid[m.twin(st.via)] = v;
        s_.midpoints[key(m.tail(st.via), m.head(st.via))] = v;
        curve.push_back(v);
      }
      centre[st.face] = add_vertex(centroid(st.face));
      curve.push_back(centre[st.face]);
    }
    for (const auto& [a, b] : side_edges) cut_.erase(key(a, b));
    for (std::size_t i = 0; i + 1 < curve.size(); ++i) cut_.insert(key(curve[i], curve[i + 1]));
    // A path along edges leaves the triangles as they are: only the cut is read again.
    if (centre.empty()) {
      rebuild_cut();
      return;
    }

    // Each face on the path becomes a fan round its centroid, its crossed edges halved.
    std::vector<std::array<int, 3>> tris;
    std::vector<int> origin;
    for (int f = 0; f < m.face_count(); ++f) {
      const auto cf = centre.find(f);
      if (cf == centre.end()) {
        tris.push_back(s_.triangles[f]);
        origin.push_back(s_.triangle_origin[f]);
        continue;
      }
      const int c = cf->second;
      const int h0 = m.face_halfedge(f);
      int h = h0;
      do {
        const auto it = mid.find(h);
        if (it == mid.end()) {
          tris.push_back({c, m.tail(h), m.head(h)});
          origin.push_back(s_.triangle_origin[f]);
        } else {
          tris.push_back({c, m.tail(h), it->second});
          tris.push_back({c, it->second, m.head(h)});
          origin.push_back(s_.triangle_origin[f]);
          origin.push_back(s_.triangle_origin[f]);
        }
        h = m.next(h);
      } while (h != h0);
    }
    s_.triangles = std::move(tris);
    s_.triangle_origin = std::move(origin);
    rebuild();
  }

  // Splits every edge off the cut that touches a marked cut vertex: the cut there gets a row
  // of interior vertices (the midpoints) beside it on every side, and each of its corners
  // an interior neighbour, so a path can run beside it along edges. Paths through the
  // triangles instead refine them, and a later path beside such a path crosses its twice as
  // many triangles again (helmet: 16k -> 4M triangles in 22 moves).
  void add_lanes(const std::vector<char>& marked) {
    const HalfedgeMesh& m = *he_;
    std::vector<std::array<int, 2>> edges;
    for (int h = 0; h < m.halfedge_count(); ++h)
      if (!in_cut_[h] && (marked[m.tail(h)] || marked[m.head(h)]) && h < m.twin(h))
        edges.push_back({m.tail(h), m.head(h)});
    if (edges.empty()) return;
    split_checked_edges(s_, edges);
    rebuild();
  }

  // The halfedge from a to b.
  int halfedge(const Edge& e) const {
    const int h0 = he_->vertex_halfedge(e.first);
    int h = h0;
    do {
      if (he_->head(h) == e.second) return h;
      h = he_->rotate(h);
    } while (h != h0);
    throw std::logic_error("canonical_schema: a cut edge was lost in refinement");
  }

  void rebuild() {
    he_ = std::make_unique<HalfedgeMesh>(surface_halfedges(s_));
    rebuild_cut();
  }

  // in_cut_, degree_ and the walk from cut_, on the current mesh.
  void rebuild_cut() {
    const int nh = he_->halfedge_count();
    in_cut_.assign(nh, 0);
    degree_.assign(s_.positions.size(), 0);
    for (int h = 0; h < nh; ++h)
      if (he_->is_boundary(h))
        throw std::logic_error("canonical_schema: refined surface has a boundary");
    int first = nh;
    for (const Edge& e : cut_) {
      const int h = halfedge(e);
      for (int g : {h, he_->twin(h)})
        in_cut_[g] = 1, ++degree_[he_->tail(g)], first = std::min(first, g);
    }
    if (first == nh) first = -1;
    walk_.clear();
    if (first < 0) return;
    int h = first;
    do {
      walk_.push_back(h);
      h = next_boundary(h);
    } while (h != first && walk_.size() <= 2 * cut_.size());
    if (walk_.size() != 2 * cut_.size())
      throw std::logic_error("canonical_schema: the cut does not leave one disk");
  }

 private:
  // One node of a cutting path: a vertex, or a face's centroid (reached across halfedge via
  // from the previous face's centroid, or -1).
  struct Step {
    int vertex = -1, face = -1, via = -1;
  };

  // find_path along edges from the corner after walk step pe to the corner after qe. Where no
  // edge path is left (no interior vertex between two parts of the cut), the cut vertices on
  // the way through triangles get lanes and the path is searched again.
  std::vector<Step> laned_path(const Edge& pe, const Edge& qe) {
    std::vector<Step> path = find_path(halfedge(pe), halfedge(qe), true, false);
    for (int round = 0; path.empty() && round < kLaneRounds; ++round) {
      lanes_along(pe, qe);
      path = find_path(halfedge(pe), halfedge(qe), true, false);
    }
    return path;
  }

  // Non-cut halfedges leaving head(h) inside the corner after walk halfedge h.
  std::vector<int> corner_halfedges(int h) const {
    std::vector<int> out;
    for (int g = he_->next(h); !in_cut_[g]; g = he_->rotate(g)) out.push_back(g);
    return out;
  }

  // Shortest path from corner p to corner q inside the disk over interior vertices (edges,
  // when `vertices`) and face centroids (when `faces`, weighted 1000x, so they are used only
  // where no edge path is left). Empty when there is none.
  std::vector<Step> find_path(int p, int q, bool vertices, bool faces,
                              double face_weight = 1e3) const {
    const HalfedgeMesh& m = *he_;
    const int V = m.vertex_count(), F = m.face_count(), END = V + F, START = V + F + 1;
    const int from = m.head(p), to = m.head(q);
    const double kFace = face_weight;
    std::vector<char> end_face(F, 0), end_halfedge(m.halfedge_count(), 0);
    for (int f : corner_faces(q)) end_face[f] = 1;
    for (int g : corner_halfedges(q)) end_halfedge[g] = 1;
    dist_.assign(V + F + 2, std::numeric_limits<double>::infinity());
    parent_.assign(V + F + 2, -1);
    via_.assign(V + F + 2, -1);
    std::vector<double>& dist = dist_;
    std::vector<int>&parent = parent_, &via = via_;
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    auto pos = [&](int node) {
      return node < V        ? s_.positions[node]
             : node == START ? s_.positions[from]
                             : centroid(node - V);
    };
    auto relax = [&](int x, int y, double w, int h) {
      const double d = dist[x] + w * (pos(y == END ? to : y) - pos(x)).norm();
      if (d < dist[y]) dist[y] = d, parent[y] = x, via[y] = h, queue.push({d, y});
    };
    auto interior = [&](int v) { return degree_[v] == 0; };
    dist[START] = 0;
    queue.push({0, START});
    while (!queue.empty()) {
      const auto [d, x] = queue.top();
      queue.pop();
      if (d > dist[x]) continue;
      if (x == END) break;
      if (x == START || x < V) {
        auto step = [&](int h) {
          const int w = m.head(h);
          if (vertices && interior(w)) relax(x, w, 1.0, -1);
          if (vertices && w == to && end_halfedge[m.twin(h)]) relax(x, END, 1.0, -1);
          if (faces && x != START) relax(x, V + m.face(h), kFace, -1);
        };
        if (x == START) {
          for (int h : corner_halfedges(p)) step(h);
          if (faces)
            for (int f : corner_faces(p)) relax(x, V + f, kFace, -1);
        } else {
          const int h0 = m.vertex_halfedge(x);
          int h = h0;
          do step(h), h = m.rotate(h);
          while (h != h0);
        }
        continue;
      }
      const int f = x - V;
      const int h0 = m.face_halfedge(f);
      int h = h0;
      do {
        if (!in_cut_[h]) relax(x, V + m.face(m.twin(h)), kFace, h);
        const int w = m.tail(h);
        if (vertices && interior(w)) relax(x, w, kFace, -1);
        if (w == to && end_face[f]) relax(x, END, kFace, -1);
        h = m.next(h);
      } while (h != h0);
    }
    std::vector<Step> path;
    if (parent[END] < 0) return path;
    path.push_back({to, -1, -1});
    for (int x = parent[END]; x != START; x = parent[x]) {
      Step st;
      if (x < V)
        st.vertex = x;
      else
        st.face = x - V, st.via = via[x];
      path.push_back(st);
    }
    path.push_back({from, -1, -1});
    std::reverse(path.begin(), path.end());
    return path;
  }

  Eigen::Vector3d centroid(int f) const {
    const auto& t = s_.triangles[f];
    return (s_.positions[t[0]] + s_.positions[t[1]] + s_.positions[t[2]]) / 3;
  }
  int add_vertex(const Eigen::Vector3d& p) {
    s_.positions.push_back(p);
    return static_cast<int>(s_.positions.size()) - 1;
  }

  CanonicalSchema& s_;
  // find_path's node arrays, kept between searches.
  mutable std::vector<double> dist_;
  mutable std::vector<int> parent_, via_;
  std::set<Edge> cut_;
  int base_;
  std::unique_ptr<HalfedgeMesh> he_;
  std::vector<char> in_cut_;
  std::vector<int> degree_;
  std::vector<int> walk_;
};

// The disk's sides: runs of the walk between corners (visits of corner vertices), starting
// at a corner; each side's halfedges, and per side its paired side.
struct Word {
  std::vector<std::vector<int>> sides;
  std::vector<int> pair;
};

Word read_word(const CutSurface& cs) {
  const auto& walk = cs.walk();
  const HalfedgeMesh& m = cs.he();
  const int L = static_cast<int>(walk.size());
  int start = 0;
  while (start < L && !cs.corner_vertex(m.tail(walk[start]))) ++start;
  if (start == L) throw std::logic_error("canonical_schema: the cut has no corner vertex");
  Word w;
  std::vector<int> side_of(m.halfedge_count(), -1);  // halfedge -> side
  for (int i = 0; i < L; ++i) {
    const int h = walk[(start + i) % L];
    if (cs.corner_vertex(m.tail(h))) w.sides.emplace_back();
    w.sides.back().push_back(h);
    side_of[h] = static_cast<int>(w.sides.size()) - 1;
  }
  for (const auto& side : w.sides) w.pair.push_back(side_of[m.twin(side.front())]);
  return w;
}

// Blocks x y x̄ ȳ of the cyclic word (they never overlap): mark their positions.
std::vector<char> commutator_blocks(const Word& w, int& count, int& first) {
  const int L = static_cast<int>(w.sides.size());
  std::vector<char> in_block(L, 0);
  count = 0;
  first = -1;
  for (int i = 0; i < L; ++i)
    if (!in_block[i] && w.pair[i] == (i + 2) % L && w.pair[(i + 1) % L] == (i + 3) % L) {
      for (int k = 0; k < 4; ++k) in_block[(i + k) % L] = 1;
      ++count;
      if (first < 0) first = i;
    }
  return in_block;
}

// The cyclic word after cutting the disk from corner i (the start of side i) to corner j and
// gluing along side x: entries are old sides, L for the new side from corner i to corner j,
// L + 1 for it reversed. Empty when x and its partner lie on the same side of the cut.
std::vector<int> word_after(const std::vector<int>& pair, int i, int j, int x) {
  const int L = static_cast<int>(pair.size());
  std::vector<int> p1, p2;  // the two pieces, each closed by the new side
  for (int k = i; k != j; k = (k + 1) % L) p1.push_back(k);
  p1.push_back(L + 1);
  for (int k = j; k != i; k = (k + 1) % L) p2.push_back(k);
  p2.push_back(L);
  const bool in_p1 = std::find(p1.begin(), p1.end(), x) != p1.end();
  std::vector<int>& with_x = in_p1 ? p1 : p2;
  std::vector<int>& other = in_p1 ? p2 : p1;
  const auto at = std::find(other.begin(), other.end(), pair[x]);
  if (at == other.end()) return {};
  // with_x reads x U round its piece, so x̄ = U: U takes x̄'s place in the other piece.
  const auto xi = std::find(with_x.begin(), with_x.end(), x);
  std::vector<int> u(xi + 1, with_x.end());
  u.insert(u.end(), with_x.begin(), xi);
  std::vector<int> out(other.begin(), at);
  out.insert(out.end(), u.begin(), u.end());
  out.insert(out.end(), at + 1, other.end());
  return out;
}

// Whether a cyclic word of sides (pairs by `partner`) is a product of commutator blocks.
bool canonical_word(const std::vector<int>& word, const std::vector<int>& partner) {
  const int L = static_cast<int>(word.size());
  std::vector<int> position(partner.size(), -1);
  for (int k = 0; k < L; ++k) position[word[k]] = k;
  for (int r = 0; r < 4; ++r) {
    bool all = true;
    for (int k = r; k < r + L && all; k += 4)
      all = position[partner[word[k % L]]] == (k + 2) % L &&
            position[partner[word[(k + 1) % L]]] == (k + 3) % L;
    if (all) return true;
  }
  return false;
}

void check_tightening(int passes, double margin) {
  if (passes < 0) throw InputError("tightening passes must be >= 0, got " + std::to_string(passes));
  if (!(margin >= 0 && margin < 1))
    throw InputError("the tightening margin must lie in [0, 1), got " + std::to_string(margin));
}

double path_length(const CanonicalSchema& s, const std::vector<int>& path) {
  double l = 0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    l += (s.positions[path[i + 1]] - s.positions[path[i]]).norm();
  return l;
}

// The sides' shape, read from the sides alone: 4n of them, base to base along refined
// edges, side 4k+2 = side 4k reversed and 4k+3 = 4k+1 reversed. Whether they cut one disk is
// left to CutSurface, which reads the disk's boundary.
void check_sides(const CanonicalSchema& s) {
  const int nv = static_cast<int>(s.positions.size());
  if (s.genus < 1)
    throw InputError("the schema's genus must be >= 1, got " + std::to_string(s.genus));
  if (s.sides.size() != static_cast<std::size_t>(4 * s.genus))
    throw InputError("a genus-" + std::to_string(s.genus) + " schema needs " +
                     std::to_string(4 * s.genus) + " sides, got " + std::to_string(s.sides.size()));
  if (s.base_vertex < 0 || s.base_vertex >= nv)
    throw InputError("the base vertex " + std::to_string(s.base_vertex) + " is outside 0.." +
                     std::to_string(nv - 1));
  std::set<Edge> edges;
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || t[k] >= nv)
        throw InputError("a refined triangle names vertex " + std::to_string(t[k]) +
                         ", outside 0.." + std::to_string(nv - 1));
      edges.insert(key(t[k], t[(k + 1) % 3]));
    }
  for (std::size_t i = 0; i < s.sides.size(); ++i) {
    const auto& side = s.sides[i];
    const std::string name = "side " + std::to_string(i);
    if (side.size() < 3 || side.front() != s.base_vertex || side.back() != s.base_vertex)
      throw InputError(name + " must run from the base vertex back to it over at least 2 edges");
    for (std::size_t k = 0; k + 1 < side.size(); ++k)
      if (!edges.count(key(side[k], side[k + 1])))
        throw InputError(name + " steps from " + std::to_string(side[k]) + " to " +
                         std::to_string(side[k + 1]) + ", which is no edge");
    if (i % 4 < 2 &&
        !std::equal(side.begin(), side.end(), s.sides[i + 2].rbegin(), s.sides[i + 2].rend()))
      throw InputError("side " + std::to_string(i + 2) + " must be " + name + " reversed");
  }
}

}  // namespace

namespace {

// The cut surface of a schema's sides, checked: they must be the cut disk's boundary walk in
// order, each side between two corners.
std::unique_ptr<CutSurface> open_cut(CanonicalSchema& s) {
  check_sides(s);
  std::set<Edge> cut;
  for (const auto& side : s.sides)
    for (std::size_t k = 0; k + 1 < side.size(); ++k) cut.insert(key(side[k], side[k + 1]));
  std::unique_ptr<CutSurface> cs;
  try {
    cs = std::make_unique<CutSurface>(s, std::move(cut), s.base_vertex);
  } catch (const std::logic_error&) {
    throw InputError("the schema's sides do not cut its surface into one disk");
  }
  const int L = static_cast<int>(s.sides.size());
  std::set<Edge> walk;
  for (int h : cs->walk()) walk.insert({cs->he().tail(h), cs->he().head(h)});
  for (int i = 0; i < L; ++i)
    for (std::size_t k = 0; k + 1 < s.sides[i].size(); ++k)
      if (!walk.count({s.sides[i][k], s.sides[i][k + 1]}) ||
          (k > 0 && cs->degree(s.sides[i][k]) != 2))
        throw InputError("side " + std::to_string(i) +
                         " does not follow the cut disk's boundary between two corners");
  for (int i = 0; i < L; ++i) {
    const auto& side = s.sides[i];
    const auto& after = s.sides[(i + 1) % L];
    const int h = cs->next_boundary(cs->halfedge({side[side.size() - 2], side.back()}));
    if (cs->he().head(h) != after[1])
      throw InputError("side " + std::to_string((i + 1) % L) + " does not follow side " +
                       std::to_string(i) + " round the cut disk");
  }
  return cs;
}

// The sides read off a canonical cut, from its first commutator block, and their length.
void store_sides(const CutSurface& cs, CanonicalSchema& s) {
  const Word w = read_word(cs);
  const HalfedgeMesh& m = cs.he();
  const int L = static_cast<int>(w.sides.size());
  int blocks, first;
  commutator_blocks(w, blocks, first);
  if (4 * blocks != L) throw std::logic_error("canonical_schema: the word is not canonical");
  s.sides.clear();
  for (int i = 0; i < L; ++i) {
    const auto& side = w.sides[(first + i) % L];
    std::vector<int> path{m.tail(side.front())};
    for (int h : side) path.push_back(m.head(h));
    s.sides.push_back(std::move(path));
  }
  s.loops_length = 0;
  for (int i = 0; i < L; ++i)
    if (i % 4 < 2) s.loops_length += path_length(s, s.sides[i]);
}

// Handle slides: cut-and-paste moves on a canonical disk that keep the word canonical and
// shorten the loops. A path through the disk from corner i to corner j replaces a side x whose
// partner lies across it; among all (i, j, x) whose word stays canonical, the one gaining most
// length is made, until none gains the margin or `limit` moves. The classes may change (a
// Dehn twist b -> b a^±1, or a slide over another handle); the tightening of a side in its
// class is the case j = i + 1, x = side i. Returns the moves made.
int make_slides(CutSurface& cs, CanonicalSchema& s, int limit, double margin) {
  int moves = 0;
  for (; moves < limit; ++moves) {
    const Word w = read_word(cs);
    const HalfedgeMesh& m = cs.he();
    const int L = static_cast<int>(w.sides.size());
    std::vector<Edge> corner;  // corner k: after the last step of side k - 1
    std::vector<double> length;
    for (int k = 0; k < L; ++k) {
      const int h = w.sides[(k + L - 1) % L].back();
      corner.push_back({m.tail(h), m.head(h)});
      double l = 0;
      for (int g : w.sides[k]) l += (s.positions[m.head(g)] - s.positions[m.tail(g)]).norm();
      length.push_back(l);
    }
    std::vector<int> partner = w.pair;
    partner.push_back(L + 1), partner.push_back(L);
    double best_gain = 0;
    int bi = -1, bj = -1, bx = -1;
    for (int i = 0; i < L; ++i) {
      const std::vector<double> d = cs.corner_distances(corner[i], corner);
      for (int j = 0; j < L; ++j) {
        if (j == i || !std::isfinite(d[j])) continue;
        for (int x = 0; x < L; ++x) {
          const double gain = length[x] - d[j];
          if (gain <= margin * length[x] || gain <= best_gain) continue;
          const std::vector<int> word = word_after(w.pair, i, j, x);
          if (word.empty() || !canonical_word(word, partner)) continue;
          best_gain = gain, bi = i, bj = j, bx = x;
        }
      }
    }
    if (bx < 0) break;
    std::vector<int> side{m.tail(w.sides[bx].front())};
    for (int h : w.sides[bx]) side.push_back(m.head(h));
    cs.replace(side, cs.edge_path(corner[bi], corner[bj]));
    store_sides(cs, s);  // also checks the word
  }
  return moves;
}

}  // namespace

int slide_handles(CanonicalSchema& s, int limit, double margin) {
  if (limit < 0) throw InputError("handle slides must be >= 0, got " + std::to_string(limit));
  check_tightening(0, margin);
  std::unique_ptr<CutSurface> cs = open_cut(s);
  const int moves = make_slides(*cs, s, limit, margin);
  store_sides(*cs, s);
  s.slide_moves += moves;
  return moves;
}

int tighten_loops(CanonicalSchema& s, int passes, double margin) {
  check_tightening(passes, margin);
  std::unique_ptr<CutSurface> cs = open_cut(s);
  const int L = static_cast<int>(s.sides.size());
  int replaced = 0;
  for (int pass = 0; pass < passes; ++pass) {
    bool shortened = false;
    for (int i = 0; i < L; ++i) {
      const auto& before = s.sides[(i + L - 1) % L];
      const auto& side = s.sides[i];
      const Edge pe{before[before.size() - 2], before.back()};
      const Edge qe{side[side.size() - 2], side.back()};
      const double length = path_length(s, side);
      std::vector<int> path = cs->edge_path(pe, qe);
      auto shorter = [&] { return !path.empty() && path_length(s, path) < (1 - margin) * length; };
      // Lanes only where the way across the triangles promises a real gain: they refine the
      // surface, and a path one ring off a tight side is never shorter.
      for (int round = 0;
           !shorter() && round < kLaneRounds && cs->interior_length(pe, qe) < kLaneGain * length;
           ++round) {
        cs->lanes_along(pe, qe);
        path = cs->edge_path(pe, qe);
      }
      if (!shorter()) continue;
      cs->replace(side, path);
      // 4k <-> 4k+2, 4k+1 <-> 4k+3.
      s.sides[i ^ 2].assign(path.rbegin(), path.rend());
      s.sides[i] = std::move(path);
      ++replaced;
      shortened = true;
    }
    if (!shortened) break;
  }
  s.loops_length = 0;
  for (int i = 0; i < L; ++i)
    if (i % 4 < 2) s.loops_length += path_length(s, s.sides[i]);
  s.tighten_moves += replaced;
  return replaced;
}

HalfedgeMesh surface_halfedges(const CanonicalSchema& s) {
  // The corner arrays filled directly: this runs after every lane round and refining move.
  PolygonMesh pm;
  pm.positions = s.positions;
  const int nt = static_cast<int>(s.triangles.size());
  pm.corner_vertex.resize(3 * static_cast<std::size_t>(nt));
  pm.face_start.resize(nt + 1);
  for (int t = 0; t < nt; ++t) {
    pm.face_start[t + 1] = 3 * (t + 1);
    for (int k = 0; k < 3; ++k) pm.corner_vertex[3 * t + k] = s.triangles[t][k];
  }
  return HalfedgeMesh(pm, std::vector<char>(nt, 0));
}

namespace {

// The word moves of loops_from_base, each chosen for the shortest new side: the path between
// its two corners is homotopic to the disk's boundary between them, so the shorter of the two
// boundary arcs bounds it. On cheese (genus 133, strands) the cut still grows past bound:
// 41k edges before the first move, 118k at the 73rd, 320k at the 81st (788k at the 75th in
// index order); the sides of the word moves are concatenations of earlier ones.
bool shortest_word_move(CutSurface& cs, const Word& w, const std::vector<char>& in_block,
                        const std::vector<Eigen::Vector3d>& x) {
  const HalfedgeMesh& m = cs.he();
  const int L = static_cast<int>(w.sides.size());
  auto at = [&](int i) { return ((i % L) + L) % L; };
  std::vector<double> prefix(L + 1, 0);
  for (int i = 0; i < L; ++i) {
    double l = 0;
    for (int h : w.sides[i]) l += (x[m.head(h)] - x[m.tail(h)]).norm();
    prefix[i + 1] = prefix[i] + l;
  }
  // The boundary from side `from` through side `to`, or the rest, the shorter.
  auto bound = [&](int from, int to) {
    const double a =
        to >= from ? prefix[to + 1] - prefix[from] : prefix[L] - prefix[from] + prefix[to + 1];
    return std::min(a, prefix[L] - a);
  };
  double best = std::numeric_limits<double>::infinity();
  int p = -1, q = -1, glue = -1;
  // a c ā: cut from the corner before ā to the corner before c̄, glue along ā.
  for (int i = 0; i < L; ++i) {
    const int c = at(i + 1), abar = at(i + 2);
    if (in_block[i] || in_block[c] || w.pair[i] != abar) continue;
    const int cbar = w.pair[c];
    const double l = bound(abar, at(cbar - 1));
    if (l < best) best = l, p = c, q = at(cbar - 1), glue = abar;
  }
  if (glue < 0) {
    // A linked pair a … b … ā … b̄: cut from the corner after a to the corner before ā.
    for (int i = 0; i < L; ++i) {
      if (in_block[i]) continue;
      const int abar = w.pair[i], span = at(abar - i);
      int b = -1;
      for (int j = at(i + 1); j != abar && b < 0; j = at(j + 1))
        if (at(w.pair[j] - i) > span) b = j;
      if (b < 0) continue;
      const double l = bound(at(i + 1), at(abar - 1));
      if (l < best) best = l, p = i, q = at(abar - 1), glue = b;
    }
  }
  if (glue < 0) return false;
  cs.cut_and_paste(w.sides[p].back(), w.sides[q].back(), w.sides[glue]);
  return true;
}

// The loops from s.base_vertex on the subdivided surface s: the base's star refined, the
// greedy system, the vertex and word moves, then the handle slides and the tightening. False
// (s left half done) once the vertex moves refine past `budget` triangles (0: no limit).
bool loops_from_base(CanonicalSchema& s, const CanonicalSchemaOptions& options,
                     std::size_t budget) {
  std::set<Edge> cut;
  if (s.genus >= options.one_vertex_min_genus) {
    // Strands: one corner vertex from the start, the base's corners each holding a phantom.
    for (const auto& loop : one_vertex_loops(s))
      for (std::size_t k = 0; k + 1 < loop.size(); ++k) cut.insert(key(loop[k], loop[k + 1]));
  } else {
    cut = greedy_cut(s);
  }
  return moves_from_cut(s, options, budget, std::move(cut));
}

// The base's star refined, then the greedy system's union of loops.
std::set<Edge> greedy_cut(CanonicalSchema& s) {
  for (;;) {
    const HalfedgeMesh he = surface_halfedges(s);
    std::vector<std::array<int, 2>> star;
    const int h0 = he.vertex_halfedge(s.base_vertex);
    int h = h0;
    // The edges of the base's link: splitting them adds neighbours to the base.
    do star.push_back({he.head(h), he.head(he.next(h))}), h = he.rotate(h);
    while (h != h0);
    if (static_cast<int>(star.size()) >= 12 * s.genus + 8) break;
    split_checked_edges(s, star);
  }
  const HalfedgeMesh he = surface_halfedges(s);
  const HomologyBasis basis = homology_loops(he, s.positions, s.base_vertex);
  std::set<Edge> cut;
  for (const auto& loop : basis.loops)
    for (int h : loop) cut.insert(key(he.tail(h), he.head(h)));
  return cut;
}

// The vertex and word moves from cut graph `cut`, then the handle slides and the tightening.
bool moves_from_cut(CanonicalSchema& s, const CanonicalSchemaOptions& options, std::size_t budget,
                    std::set<Edge> cut) {
  CutSurface cs(s, std::move(cut), s.base_vertex);
  cs.prune();
  const int limit = 64 * static_cast<int>(cs.walk().size()) + 64;
  // The corner vertex the vertex moves keep merging away once they stall (-1: none).
  int merging = -1, stalled = 0, last_corners = std::numeric_limits<int>::max();
  for (int guard = 0;; ++guard) {
    if (guard > limit) throw std::logic_error("canonical_schema: the moves do not converge");
    const HalfedgeMesh& m = cs.he();
    // Corner vertices other than the one to keep are merged into it one by one.
    std::vector<int> corners;
    for (int v = 0; v < static_cast<int>(s.positions.size()); ++v)
      if (cs.corner_vertex(v)) corners.push_back(v);
    const Word w = read_word(cs);
    const int L = static_cast<int>(w.sides.size());
    if (corners.size() > 1) {
      if (budget > 0 && s.triangles.size() > budget) return false;
      // A side a from Q into a corner vertex P != Q, P not the base, and the side b after
      // it: cut from the corner before a to the corner after b, glue along b. P loses one
      // corner. The new side runs beside a and b, so the cut grows by about a: the
      // shortest a is taken (contracting the cut graph's shortest edge first).
      auto length = [&](const std::vector<int>& side) {
        double l = 0;
        for (int h : side) l += (s.positions[m.head(h)] - s.positions[m.tail(h)]).norm();
        return l;
      };
      // Each move takes a corner from P and gives one to Q. The shortest side overall, taken
      // afresh each move, can hand corners back and forth between two vertices for ever
      // (generated genus 8: five corner vertices for 50 moves, the refined surface growing
      // 20k -> 200k triangles); after kStalledMoves moves without a corner vertex gone, the
      // vertex being merged is kept until it is gone, which takes one move per corner it has.
      if (static_cast<int>(corners.size()) < last_corners) {
        last_corners = static_cast<int>(corners.size());
        stalled = 0;
      }
      if (merging >= 0 && !cs.corner_vertex(merging)) merging = -1;
      if (stalled < kStalledMoves) merging = -1;
      ++stalled;
      int best = -1;
      double best_length = std::numeric_limits<double>::infinity();
      for (int i = 0; i < L; ++i) {
        const auto& a = w.sides[i];
        const int P = m.head(a.back());
        if (P == s.base_vertex || m.tail(a.front()) == P || (merging >= 0 && P != merging))
          continue;
        const double l = length(a);
        if (l < best_length) best_length = l, best = i;
      }
      if (best < 0) throw std::logic_error("canonical_schema: no side into a corner to merge");
      merging = m.head(w.sides[best].back());
      cs.cut_and_paste(w.sides[(best + L - 1) % L].back(), w.sides[(best + 1) % L].back(),
                       w.sides[(best + 1) % L]);
      ++s.vertex_moves;
      cs.prune();
      continue;
    }
    int blocks, first;
    const std::vector<char> in_block = commutator_blocks(w, blocks, first);
    if (4 * blocks == L) {
      store_sides(cs, s);
      if (options.slide_moves > 0)
        slide_handles(s, options.slide_moves * s.genus, options.tighten_margin);
      if (options.tighten_passes > 0)
        tighten_loops(s, options.tighten_passes, options.tighten_margin);
      return true;
    }
    auto at = [&](int i) { return ((i % L) + L) % L; };
    // Three consecutive free sides a c ā: cut from the corner before ā to the corner before
    // c̄, glue along ā; c and the new side make a block.
    bool moved = false;
    if (s.genus >= options.one_vertex_min_genus) {
      moved = shortest_word_move(cs, w, in_block, s.positions);
      if (!moved) throw std::logic_error("canonical_schema: a one-vertex word without a move");
    }
    for (int i = 0; i < L && !moved; ++i) {
      const int c = at(i + 1), abar = at(i + 2);
      if (in_block[i] || in_block[c] || w.pair[i] != abar) continue;
      const int cbar = w.pair[c];
      cs.cut_and_paste(w.sides[c].back(), w.sides[at(cbar - 1)].back(), w.sides[abar]);
      moved = true;
    }
    // Else a linked pair a … b … ā … b̄: cut from the corner after a to the corner before
    // ā, glue along b; that makes a c ā.
    for (int i = 0; i < L && !moved; ++i) {
      if (in_block[i]) continue;
      const int abar = w.pair[i];
      for (int j = at(i + 1); j != abar && !moved; j = at(j + 1)) {
        // b̄ between ā and a (going on from ā).
        bool linked = false;
        for (int k = at(abar + 1); k != i; k = at(k + 1)) linked = linked || w.pair[j] == k;
        if (!linked) continue;
        cs.cut_and_paste(w.sides[i].back(), w.sides[at(abar - 1)].back(), w.sides[j]);
        moved = true;
      }
    }
    if (!moved) throw std::logic_error("canonical_schema: a one-vertex word without a linked pair");
    ++s.word_moves;
    cs.prune();
  }
}

}  // namespace

CanonicalSchema canonical_schema(const std::vector<Eigen::Vector3d>& positions,
                                 const std::vector<std::array<int, 3>>& triangles,
                                 const CanonicalSchemaOptions& options) {
  check_tightening(options.tighten_passes, options.tighten_margin);
  if (options.slide_moves < 0)
    throw InputError("handle slides must be >= 0, got " + std::to_string(options.slide_moves));
  if (options.one_vertex_min_genus < 1)
    throw InputError("the strands' least genus must be >= 1, got " +
                     std::to_string(options.one_vertex_min_genus));
  CanonicalSchema s;
  s.positions = positions;
  s.triangles = triangles;
  for (std::size_t t = 0; t < triangles.size(); ++t)
    s.triangle_origin.push_back(static_cast<int>(t));
  if (triangles.empty()) throw InputError("canonical_schema needs triangles, got none");
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int v : triangles[t])
      if (v < 0 || v >= static_cast<int>(positions.size()))
        throw InputError("triangle " + std::to_string(t) + " names vertex " + std::to_string(v) +
                         ", outside 0.." + std::to_string(positions.size() - 1));
  std::vector<std::pair<double, int>> bases;  // (greedy system's length, base)
  {
    // Validates the surface (closed) and picks the base; the base's star is then split until
    // every one of its 4n corners in the final disk can hold an interior vertex, so loops can
    // leave the base along edges instead of through triangles.
    const HalfedgeMesh he = surface_halfedges(s);
    const HomologyBasis probe = homology_loops(he, s.positions);
    s.genus = static_cast<int>(probe.loops.size()) / 2;
    if (s.genus < 1)
      throw InputError("canonical_schema needs a surface of genus >= 1, this one has genus 0");
    s.base_vertex = probe.base_vertex;
    // Erickson & Whittlesey's shortest system tries every base; a few spread over the surface
    // (farthest-point samples from the one nearest the centroid) already find a shorter
    // greedy system than the centroid's, and the moves' sides grow from it.
    const int nv = static_cast<int>(s.positions.size());
    std::vector<double> far(nv, std::numeric_limits<double>::infinity());
    for (int k = 0, v = probe.base_vertex; k < kBaseCandidates; ++k) {
      bases.push_back(
          {k == 0 ? probe.total_length : homology_loops(he, s.positions, v).total_length, v});
      int next = -1;
      for (int u = 0; u < nv; ++u) {
        if (he.vertex_halfedge(u) < 0) continue;
        far[u] = std::min(far[u], (s.positions[u] - s.positions[v]).squaredNorm());
        if (next < 0 || far[u] > far[next]) next = u;
      }
      v = next;
    }
  }
  // A coarse surface leaves the moves' paths no interior vertices to run through, so they
  // would cut through triangles again and again: subdivide it first (1 -> 4, midpoints).
  // Not past kSubdividedMaxGenus, where the lanes refine more than the subdivision would.
  while (s.genus <= kSubdividedMaxGenus && static_cast<int>(s.triangles.size()) < 2000 * s.genus) {
    std::vector<Edge> all;
    for (const auto& t : s.triangles)
      for (int k = 0; k < 3; ++k) all.push_back(key(t[k], t[(k + 1) % 3]));
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    std::vector<std::array<int, 2>> edges;
    for (const auto& [a, b] : all) edges.push_back({a, b});
    split_checked_edges(s, edges);
  }
  // The shortest greedy system first (ties in sampling order); where the moves from it end
  // far longer than it (couplingdown: 4.9x, loops of 58.6 diagonals; 29.4 from its third
  // base, with handle slides), the marking is twisted: handle slides are made, the next bases
  // are tried too, each stopped once it refines past twice the first's triangles, and the
  // shortest loops are kept.
  std::stable_sort(bases.begin(), bases.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  const CanonicalSchema subdivided = s;
  s.base_vertex = bases[0].second;
  loops_from_base(s, options, 0);
  if (s.genus <= kTwistedMaxGenus && s.loops_length > kRetryRatio * bases[0].first) {
    // A twisted marking: the next bases, and handle slides on each.
    CanonicalSchemaOptions twisted = options;
    twisted.slide_moves = std::max(options.slide_moves, kTwistedSlides);
    twisted.tighten_passes = std::max(options.tighten_passes, kTwistedPasses);
    if (options.slide_moves < kTwistedSlides || options.tighten_passes < kTwistedPasses) {
      slide_handles(s, twisted.slide_moves * s.genus, options.tighten_margin);
      tighten_loops(s, twisted.tighten_passes, options.tighten_margin);
    }
    const std::size_t budget = 2 * s.triangles.size();
    for (int k = 1; k < kBaseTrials && k < static_cast<int>(bases.size()); ++k) {
      CanonicalSchema trial = subdivided;
      trial.base_vertex = bases[k].second;
      if (loops_from_base(trial, twisted, budget) && trial.loops_length < s.loops_length)
        s = std::move(trial);
    }
  }
  return s;
}

void split_edges(CanonicalSchema& s, const std::vector<std::array<int, 2>>& edges) {
  // Sorted vectors, not sets: the subdivision and every lane round split this way, and on
  // cheese (genus 133, 290k triangles) set inserts were most of the loops stage.
  std::vector<Edge> loop_edges, existing;
  for (const auto& side : s.sides)
    for (std::size_t i = 0; i + 1 < side.size(); ++i)
      loop_edges.push_back(key(side[i], side[i + 1]));
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) existing.push_back(key(t[k], t[(k + 1) % 3]));
  std::sort(loop_edges.begin(), loop_edges.end());
  std::sort(existing.begin(), existing.end());
  for (const auto& e : edges) {
    const Edge k = key(e[0], e[1]);
    if (!std::binary_search(existing.begin(), existing.end(), k))
      throw InputError("split_edges: vertices " + std::to_string(e[0]) + " and " +
                       std::to_string(e[1]) + " are not joined by an edge");
    if (std::binary_search(loop_edges.begin(), loop_edges.end(), k))
      throw InputError("split_edges: edge " + std::to_string(e[0]) + "-" + std::to_string(e[1]) +
                       " lies on a loop");
  }
  split_checked_edges(s, edges);
}

namespace {

void split_checked_edges(CanonicalSchema& s, const std::vector<std::array<int, 2>>& edges) {
  std::map<Edge, int> mid;
  std::vector<char> touched(s.positions.size(), 0);
  for (const auto& e : edges) {
    mid.emplace(key(e[0], e[1]), -1);
    touched[e[0]] = touched[e[1]] = 1;
  }
  for (auto& [e, v] : mid) {
    v = static_cast<int>(s.positions.size());
    s.positions.push_back(0.5 * (s.positions[e.first] + s.positions[e.second]));
    s.midpoints[e] = v;
  }
  std::vector<std::array<int, 3>> tris;
  std::vector<int> origin;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto& v = s.triangles[t];
    std::array<int, 3> m;
    int count = 0;
    if (!touched[v[0]] && !touched[v[1]] && !touched[v[2]]) {
      tris.push_back(v);
      origin.push_back(s.triangle_origin[t]);
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const auto it = mid.find(key(v[k], v[(k + 1) % 3]));
      m[k] = it == mid.end() ? -1 : it->second;
      count += m[k] >= 0;
    }
    auto add = [&](int a, int b, int c) {
      tris.push_back({a, b, c});
      origin.push_back(s.triangle_origin[t]);
    };
    if (count == 0) {
      add(v[0], v[1], v[2]);
    } else if (count == 3) {
      add(v[0], m[0], m[2]), add(v[1], m[1], m[0]), add(v[2], m[2], m[1]), add(m[0], m[1], m[2]);
    } else if (count == 1) {
      const int k = m[0] >= 0 ? 0 : m[1] >= 0 ? 1 : 2;  // edge v[k] v[k+1] is split
      const int c = v[(k + 2) % 3];
      add(c, v[k], m[k]), add(c, m[k], v[(k + 1) % 3]);
    } else {
      const int k = m[0] < 0 ? 0 : m[1] < 0 ? 1 : 2;  // edge v[k] v[k+1] is whole
      const int a = v[k], b = v[(k + 1) % 3], c = v[(k + 2) % 3];
      const int mbc = m[(k + 1) % 3], mca = m[(k + 2) % 3];
      add(mbc, c, mca), add(a, b, mbc), add(a, mbc, mca);
    }
  }
  s.triangles = std::move(tris);
  s.triangle_origin = std::move(origin);
}

}  // namespace

std::vector<int> edge_chain(const CanonicalSchema& s, int a, int b) {
  std::vector<int> out{a};
  // Depth-first along the split record, keeping the order a -> b.
  std::vector<std::pair<int, int>> stack{{a, b}};
  while (!stack.empty()) {
    const auto [x, y] = stack.back();
    stack.pop_back();
    const auto it = s.midpoints.find(key(x, y));
    if (it == s.midpoints.end()) {
      out.push_back(y);
    } else {
      stack.push_back({it->second, y});
      stack.push_back({x, it->second});
    }
  }
  return out;
}

CutDisk cut_disk(const CanonicalSchema& s) {
  CutDisk d;
  const int nv = static_cast<int>(s.positions.size());
  for (int v = 0; v < nv; ++v) d.vertex_of.push_back(v);
  d.triangles = s.triangles;
  PolygonMesh pm;
  pm.positions = s.positions;
  for (const auto& t : s.triangles) pm.add_face({t[0], t[1], t[2]});
  const HalfedgeMesh m(pm, std::vector<char>(pm.face_count(), 0));
  std::set<Edge> cut;
  for (const auto& side : s.sides)
    for (std::size_t i = 0; i + 1 < side.size(); ++i) cut.insert(key(side[i], side[i + 1]));
  std::vector<char> in_cut(m.halfedge_count(), 0);
  std::map<Edge, int> directed;  // (tail, head) -> halfedge
  for (int h = 0; h < m.halfedge_count(); ++h) {
    in_cut[h] = cut.count(key(m.tail(h), m.head(h))) > 0;
    if (in_cut[h]) directed[{m.tail(h), m.head(h)}] = h;
  }
  // The walk is the sides' halfedges in order; each corner after a walk halfedge gets its own
  // copy of the head vertex, except the first corner at a vertex, which keeps the vertex.
  std::vector<char> used(nv, 0);
  for (std::size_t i = 0; i < s.sides.size(); ++i) {
    d.side_start.push_back(static_cast<int>(d.boundary.size()));
    const auto& side = s.sides[i];
    for (std::size_t k = 0; k + 1 < side.size(); ++k) {
      const auto it = directed.find({side[k], side[k + 1]});
      if (it == directed.end()) throw std::logic_error("cut_disk: a side runs off the surface");
      const int h = it->second, v = m.head(h);
      int copy = v;
      if (used[v]) {
        copy = static_cast<int>(d.vertex_of.size());
        d.vertex_of.push_back(v);
      }
      used[v] = 1;
      // The corner's faces: from next(h) round head(h) to the next cut halfedge.
      int g = m.next(h);
      for (;;) {
        const int f = m.face(g);
        for (int c = 0; c < 3; ++c)
          if (s.triangles[f][c] == v) d.triangles[f][c] = copy;
        if (in_cut[g]) break;
        g = m.rotate(g);
      }
      d.boundary.push_back(copy);
    }
  }
  d.side_start.push_back(static_cast<int>(d.boundary.size()));
  // boundary[i] is the head of the i-th walk halfedge; rotate so boundary[0] is the base copy
  // where side 0 starts (the head of the last halfedge of the last side).
  std::rotate(d.boundary.begin(), d.boundary.end() - 1, d.boundary.end());
  return d;
}

}  // namespace manifold_uv

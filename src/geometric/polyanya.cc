#include "snav/geometric/polyanya.h"

#include <algorithm>
#include <limits>
#include <queue>

#include "geometric/mesh_geometry.h"

namespace snav::geometric {
namespace {

using map::Point;

struct Node {
  Point left, right;    // the interval, its ends as seen from the root
  int left_v, right_v;  // the edge it lies on, left_v -> right_v counter-clockwise in `cell`
  int cell;             // the cell it looks into
  int root;             // the corner turned at last, -1: the start
  int parent;           // index in the node pool, -1 for the first nodes
  double g, f;          // g: length from the start to the root; f = g + distance_through
};

// A successor before it is checked: an interval of one of the cell's far edges.
struct Successor {
  Point left, right;
  int edge;  // index k of the cell's edge v[k] -> v[k + 1] it lies on
  int turn;  // 0: the root stays; +1: turn at the interval's left end; -1: at its right end
};

class Search {
 public:
  Search(const NavigationMesh& mesh, const Point& start, const Point& goal)
      : mesh_(mesh),
        start_(start),
        goal_(goal),
        goal_cells_(mesh.locate(goal)),
        root_g_(mesh.vertices().size(), std::numeric_limits<double>::infinity()) {}

  std::optional<MeshPath> run() {
    const std::vector<int> start_cells = mesh_.locate(start_);
    if (start_cells.empty() || goal_cells_.empty()) return std::nullopt;
    for (int c : start_cells)
      if (is_goal(c)) return MeshPath{{start_, goal_}, distance(start_, goal_), 0};
    // The first nodes: every edge of every cell holding the start, seen from it whole, but
    // for an edge the start lies on (the cell across holds the start too).
    for (int c : start_cells) {
      const NavigationMesh::Cell& cell = mesh_.cells()[c];
      const std::size_t n = cell.v.size();
      for (std::size_t k = 0; k < n; ++k) {
        const int a = cell.v[k], b = cell.v[(k + 1) % n];
        if (orientation(vertex(a), vertex(b), start_) == 0) continue;
        Node first{vertex(b), vertex(a), b, a, cell.across[k], -1, -1, 0.0, 0.0};
        if (admit(first)) enqueue(first);
      }
    }
    long expanded = 0;
    while (!open_.empty()) {
      int id = open_.top().second;
      open_.pop();
      const Node n = pool_[id];
      if (n.root >= 0 && n.g > root_g_[n.root] + kPointTolerance) continue;  // a better way in
      ++expanded;
      if (is_goal(n.cell)) {
        MeshPath out = path_to_goal(id);
        out.expanded = expanded;
        return out;
      }
      // Intermediate pruning (Polyanya's): a node with one successor is expanded on at once,
      // without the open list, until it has none or several or looks into a goal cell.
      for (expand(id); next_.size() == 1 && !is_goal(next_[0].cell); expand(id)) {
        pool_.push_back(next_[0]);
        id = static_cast<int>(pool_.size()) - 1;
        ++expanded;
      }
      for (const Node& m : next_) enqueue(m);
    }
    return std::nullopt;
  }

 private:
  const Point& vertex(int v) const { return mesh_.vertices()[v]; }
  const Point& root_point(int root) const { return root < 0 ? start_ : vertex(root); }
  bool is_goal(int c) const {
    return std::binary_search(goal_cells_.begin(), goal_cells_.end(), c);
  }

  // Whether a new node is worth searching: not when it looks at a wall, into a dead end
  // without the goal, or from a root reached shorter before (Polyanya's root-level
  // pruning). Sets its f.
  bool admit(Node& n) {
    if (n.cell < 0) return false;
    if (mesh_.open_sides(n.cell) <= 1 && !is_goal(n.cell)) return false;
    if (n.root >= 0) {
      if (n.g > root_g_[n.root] + kPointTolerance) return false;
      root_g_[n.root] = std::min(root_g_[n.root], n.g);
    }
    n.f = n.g + distance_through(root_point(n.root), n.left, n.right, goal_);
    return true;
  }
  void enqueue(const Node& n) {
    pool_.push_back(n);
    open_.emplace(n.f, static_cast<int>(pool_.size()) - 1);
  }

  // The admitted successors of node `id` into next_. The cell's vertices from the entry
  // edge's right end round to its left end: w[0] = right_v, ..., w[m] = left_v; far edge k
  // runs w[k] -> w[k + 1] (k < m).
  void expand(int id) {
    next_.clear();
    const Node n = pool_[id];
    const NavigationMesh::Cell& cell = mesh_.cells()[n.cell];
    const int size = static_cast<int>(cell.v.size()), m = size - 1;
    int first = 0;
    while (cell.v[first] != n.right_v) ++first;
    auto w = [&](int k) -> const Point& { return vertex(cell.v[(first + k) % size]); };
    auto edge = [&](int k) { return (first + k) % size; };  // far edge k in the cell's order
    const Point r = root_point(n.root);
    const Point &L = n.left, &R = n.right;
    const bool can_left = same_point(L, w(m)) && mesh_.is_corner(n.left_v);
    const bool can_right = same_point(R, w(0)) && mesh_.is_corner(n.right_v);

    std::vector<Successor>& out = successors_;
    out.clear();
    if (same_point(r, L) || same_point(r, R) || orientation(r, R, L) <= 0) {
      // The root sees the interval edge-on: the way on turns at its nearer end, whence the
      // whole cell is in sight.
      const bool left_nearer =
          same_point(r, L) || (!same_point(r, R) && distance(r, L) < distance(r, R));
      if (left_nearer ? !can_left : !can_right) return;
      for (int k = 0; k < m; ++k) out.push_back({w(k + 1), w(k), edge(k), left_nearer ? 1 : -1});
    } else {
      // The right ray r -> R leaves the cell by far edge a - 1 (w[a] the first vertex strictly
      // left of it); the left ray r -> L by far edge b (w[b] the last strictly right of it).
      int a = 1;
      while (a < m && orientation(r, R, w(a)) <= 0) ++a;
      int b = m - 1;
      while (b > 0 && orientation(r, L, w(b)) >= 0) --b;
      b = std::max(b, a - 1);
      const Point ri =
          a == 1 && same_point(R, w(0)) ? w(0) : line_meets_segment(r, R, w(a - 1), w(a));
      const Point li =
          b == m - 1 && same_point(L, w(m)) ? w(m) : line_meets_segment(r, L, w(b), w(b + 1));
      if (can_right) {  // what lies right of the right ray is seen from R
        for (int k = 0; k + 1 < a; ++k) out.push_back({w(k + 1), w(k), edge(k), -1});
        if (!same_point(ri, w(a - 1))) out.push_back({ri, w(a - 1), edge(a - 1), -1});
      }
      if (a - 1 == b) {
        out.push_back({li, ri, edge(b), 0});
      } else {
        out.push_back({w(a), ri, edge(a - 1), 0});
        for (int k = a; k < b; ++k) out.push_back({w(k + 1), w(k), edge(k), 0});
        out.push_back({li, w(b), edge(b), 0});
      }
      if (can_left) {  // what lies left of the left ray is seen from L
        if (!same_point(li, w(b + 1))) out.push_back({w(b + 1), li, edge(b), 1});
        for (int k = b + 1; k < m; ++k) out.push_back({w(k + 1), w(k), edge(k), 1});
      }
    }
    for (const Successor& s : out) {
      const int from = cell.v[s.edge], to = cell.v[(s.edge + 1) % size];
      // Across edge from -> to its far cell runs to -> from counter-clockwise: `to` is left.
      Node next{s.left, s.right, to, from, cell.across[s.edge], n.root, id, n.g, 0.0};
      if (s.turn != 0) {
        next.root = s.turn > 0 ? n.left_v : n.right_v;
        next.g = n.g + distance(r, s.turn > 0 ? L : R);
      }
      if (admit(next)) next_.push_back(next);
    }
  }

  // The goal lies in the node's cell: straight on from the root when the goal is in
  // sight through the interval, else round the interval's nearer end (a corner, or the
  // search would not have chosen it).
  MeshPath path_to_goal(int id) const {
    const Node& n = pool_[id];
    const Point r = root_point(n.root);
    std::vector<Point> rev = {goal_};
    if (orientation(r, n.left, goal_) > 0)
      rev.push_back(n.left);
    else if (orientation(r, n.right, goal_) < 0)
      rev.push_back(n.right);
    for (int k = id, last = -2; k >= 0; k = pool_[k].parent) {
      if (pool_[k].root != last && pool_[k].root >= 0) rev.push_back(vertex(pool_[k].root));
      last = pool_[k].root;
    }
    rev.push_back(start_);
    MeshPath out;
    for (auto it = rev.rbegin(); it != rev.rend(); ++it)
      if (out.points.empty() || !same_point(out.points.back(), *it)) out.points.push_back(*it);
    for (std::size_t k = 1; k < out.points.size(); ++k)
      out.length += distance(out.points[k - 1], out.points[k]);
    return out;
  }

  const NavigationMesh& mesh_;
  Point start_, goal_;
  std::vector<int> goal_cells_;
  std::vector<Successor> successors_;
  std::vector<Node> next_;
  std::vector<double> root_g_;
  std::vector<Node> pool_;
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open_;
};

}  // namespace

std::optional<MeshPath> polyanya(const NavigationMesh& mesh, const map::Point& start,
                                 const map::Point& goal) {
  return Search(mesh, start, goal).run();
}

}  // namespace snav::geometric

#include "snav/geometric/navigation_mesh.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <queue>

#include "geometric/mesh_geometry.h"

namespace snav::geometric {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
// Face info: how many constraints lie between the face and the infinite face (odd: inside),
// then the face's index among the inside ones (-1 outside).
using FaceBase =
    CGAL::Triangulation_face_base_with_info_2<int, K,
                                              CGAL::Constrained_triangulation_face_base_2<K>>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// Exact_predicates_tag: rings that cross (never in valid input) are split at approximate points.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

// Flood fill from the infinite face: crossing a constrained edge adds one to the depth.
void mark_depths(Cdt& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
  std::queue<std::pair<Cdt::Face_handle, int>> seeds;
  seeds.emplace(cdt.infinite_face(), 0);
  while (!seeds.empty()) {
    auto [start, depth] = seeds.front();
    seeds.pop();
    if (start->info() != -1) continue;
    std::queue<Cdt::Face_handle> q;
    start->info() = depth;
    q.push(start);
    while (!q.empty()) {
      const Cdt::Face_handle f = q.front();
      q.pop();
      for (int i = 0; i < 3; ++i) {
        const Cdt::Face_handle n = f->neighbor(i);
        if (n->info() != -1) continue;
        if (cdt.is_constrained(Cdt::Edge(f, i))) {
          seeds.emplace(n, depth + 1);
        } else {
          n->info() = depth;
          q.push(n);
        }
      }
    }
  }
}

// The triangles' half-edges: 3 t + k runs from corner k of triangle t to corner k + 1.
struct HalfEdges {
  std::vector<int> origin, next, prev, twin;  // twin -1: a wall
  explicit HalfEdges(std::size_t triangles)
      : origin(3 * triangles), next(3 * triangles), prev(3 * triangles), twin(3 * triangles, -1) {
    for (std::size_t h = 0; h < 3 * triangles; ++h) {
      next[h] = static_cast<int>(h - h % 3 + (h + 1) % 3);
      prev[h] = static_cast<int>(h - h % 3 + (h + 2) % 3);
    }
  }
};

// Hertel-Mehlhorn: drop a diagonal when both its ends stay strictly convex without it, the
// longest diagonals first. Only the two ends' angles change when two convex cells merge, so
// each test is four vertices; the cells' boundaries are relinked in place.
void merge_convex(const std::vector<map::Point>& pts, HalfEdges& he, std::vector<char>& alive) {
  std::vector<std::pair<double, int>> diagonals;
  for (std::size_t h = 0; h < he.twin.size(); ++h)
    if (he.twin[h] > static_cast<int>(h))
      diagonals.emplace_back(-distance(pts[he.origin[h]], pts[he.origin[he.next[h]]]),
                             static_cast<int>(h));
  std::sort(diagonals.begin(), diagonals.end());
  auto dest = [&](int h) { return he.origin[he.next[h]]; };
  for (const auto& [unused, h] : diagonals) {
    (void)unused;
    const int t = he.twin[h];
    const map::Point &a = pts[he.origin[h]], &b = pts[dest(h)];
    // At a: the cell of h arrives from origin(prev(h)), the other leaves to dest(next(t)).
    if (orientation(pts[he.origin[he.prev[h]]], a, pts[dest(he.next[t])]) <= 0) continue;
    if (orientation(pts[he.origin[he.prev[t]]], b, pts[dest(he.next[h])]) <= 0) continue;
    he.next[he.prev[h]] = he.next[t];
    he.prev[he.next[t]] = he.prev[h];
    he.next[he.prev[t]] = he.next[h];
    he.prev[he.next[h]] = he.prev[t];
    alive[h] = alive[t] = 0;
  }
}

}  // namespace

NavigationMesh::NavigationMesh(const map::MultiPolygon& free, bool merge) {
  Cdt cdt;
  auto add_ring = [&](const map::Polygon::ring_type& ring) {
    if (ring.size() < 4) return;  // closed: a triangle has four points
    std::vector<Cdt::Vertex_handle> vh;
    for (std::size_t k = 0; k + 1 < ring.size(); ++k)
      vh.push_back(cdt.insert(K::Point_2(ring[k].x(), ring[k].y())));
    for (std::size_t k = 0; k < vh.size(); ++k)
      if (vh[k] != vh[(k + 1) % vh.size()]) cdt.insert_constraint(vh[k], vh[(k + 1) % vh.size()]);
  };
  for (const map::Polygon& p : free) {
    add_ring(p.outer());
    for (const auto& in : p.inners()) add_ring(in);
  }
  mark_depths(cdt);

  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) v->info() = -1;
  std::vector<Cdt::Face_handle> faces;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info() % 2 == 1) faces.push_back(f);

  HalfEdges he(faces.size());
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
  for (std::size_t k = 0; k < faces.size(); ++k) faces[k]->info() = static_cast<int>(k);
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const Cdt::Face_handle f = faces[k];
    for (int i = 0; i < 3; ++i) {
      const Cdt::Vertex_handle vh = f->vertex(i);
      if (vh->info() < 0) {
        vh->info() = static_cast<int>(vertices_.size());
        vertices_.emplace_back(vh->point().x(), vh->point().y());
      }
      he.origin[3 * k + i] = vh->info();
      // CGAL's neighbour(i) lies across the edge opposite corner i, our half-edge i + 1. A
      // ring edge stays a wall even with the inside on both sides (a slit in bad input).
      const Cdt::Face_handle n = f->neighbor(i);
      if (n->info() >= 0 && !cdt.is_constrained(Cdt::Edge(f, i)))
        he.twin[3 * k + (i + 1) % 3] = 3 * n->info() + (cdt.mirror_index(f, i) + 1) % 3;
    }
  }
  std::vector<char> alive(he.origin.size(), 1);
  if (merge) merge_convex(vertices_, he, alive);

  // Each cycle of live half-edges is a cell.
  std::vector<int> cell_of(he.origin.size(), -1);
  for (std::size_t h0 = 0; h0 < he.origin.size(); ++h0) {
    if (!alive[h0] || cell_of[h0] >= 0) continue;
    Cell cell;
    for (int h = static_cast<int>(h0); cell_of[h] < 0; h = he.next[h]) {
      cell_of[h] = static_cast<int>(cells_.size());
      cell.v.push_back(he.origin[h]);
      cell.across.push_back(h);  // the half-edge for now; its twin's cell below
    }
    cells_.push_back(std::move(cell));
  }
  for (Cell& cell : cells_)
    for (int& h : cell.across) h = he.twin[h] >= 0 ? cell_of[he.twin[h]] : -1;

  open_sides_.assign(cells_.size(), 0);
  corner_.assign(vertices_.size(), 0);
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    const Cell& cell = cells_[c];
    const std::size_t n = cell.v.size();
    for (std::size_t k = 0; k < n; ++k) {
      if (cell.across[k] >= 0)
        ++open_sides_[c];
      else
        corner_[cell.v[k]] = corner_[cell.v[(k + 1) % n]] = 1;
    }
  }

  std::vector<Entry> boxes;
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    map::Box b;
    boost::geometry::assign_inverse(b);
    for (int i : cells_[k].v) boost::geometry::expand(b, vertices_[i]);
    boxes.emplace_back(b, static_cast<int>(k));
  }
  index_ = decltype(index_)(boxes.begin(), boxes.end());
}

std::vector<int> NavigationMesh::locate(const map::Point& p) const {
  std::vector<int> out;
  namespace bgi = boost::geometry::index;
  const map::Box around(map::Point(p.x() - kPointTolerance, p.y() - kPointTolerance),
                        map::Point(p.x() + kPointTolerance, p.y() + kPointTolerance));
  for (auto it = index_.qbegin(bgi::intersects(around)); it != index_.qend(); ++it) {
    const Cell& c = cells_[it->second];
    const std::size_t n = c.v.size();
    bool inside = true;
    for (std::size_t k = 0; k < n && inside; ++k)
      inside = orientation(vertices_[c.v[k]], vertices_[c.v[(k + 1) % n]], p) >= 0;
    if (inside) out.push_back(it->second);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace snav::geometric

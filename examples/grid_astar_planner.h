// An example of the planner plug point (snav::planner::PathPlanner): A* over a grid of the
// map's signed distance field, 8-connected, then shortcut where a straight line keeps the
// clearance. No semantic layer, no sampling: a baseline a user might bring, and the second
// planner the harness's tests swap in for S-Nav.
#pragma once

#include <cmath>
#include <limits>
#include <queue>
#include <vector>

#include "snav/geometric/path_shortener.h"
#include "snav/planner/path_planner.h"

namespace snav::examples {

class GridAStarPlanner : public planner::PathPlanner {
 public:
  explicit GridAStarPlanner(double cell = 0.1) : cell_(cell) {}
  std::string name() const override { return "grid_astar"; }

  planner::PlannedPath plan(const planner::PathRequest& q) override {
    const map::GlobalMap& m = *q.map;
    const map::Box& b = m.bounds();
    const double x0 = b.min_corner().x(), y0 = b.min_corner().y();
    const int w = static_cast<int>(std::ceil((b.max_corner().x() - x0) / cell_)) + 1;
    const int h = static_cast<int>(std::ceil((b.max_corner().y() - y0) / cell_)) + 1;
    const auto centre = [&](int i) {
      return map::Point(x0 + (i % w) * cell_, y0 + (i / w) * cell_);
    };
    const auto free = [&](const map::Point& p) { return m.sdf().distance(p.x(), p.y()) >= q.radius; };
    const auto cell_of = [&](const map::Point& p) {
      const int cx = static_cast<int>(std::lround((p.x() - x0) / cell_));
      const int cy = static_cast<int>(std::lround((p.y() - y0) / cell_));
      return cy * w + cx;
    };
    const int start = cell_of(q.start.point), goal = cell_of(q.goal.point);
    planner::PlannedPath out;
    if (!free(centre(start)) || !free(centre(goal))) {
      out.message = "the start or the goal cell is too close to a wall";
      return out;
    }
    std::vector<double> g(static_cast<std::size_t>(w) * h, std::numeric_limits<double>::infinity());
    std::vector<int> parent(g.size(), -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    const auto heuristic = [&](int i) {
      const map::Point a = centre(i), z = centre(goal);
      return std::hypot(a.x() - z.x(), a.y() - z.y());
    };
    g[start] = 0;
    open.push({heuristic(start), start});
    while (!open.empty()) {
      const auto [f, i] = open.top();
      open.pop();
      if (i == goal) break;
      if (f > g[i] + heuristic(i) + 1e-9) continue;  // a stale entry
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = i % w + dx, ny = i / w + dy;
          if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const int n = ny * w + nx;
          const double step = cell_ * std::hypot(dx, dy);
          if (g[i] + step < g[n] && free(centre(n))) {
            g[n] = g[i] + step;
            parent[n] = i;
            open.push({g[n] + heuristic(n), n});
          }
        }
    }
    if (!std::isfinite(g[goal])) {
      out.message = "no way through the grid at this radius";
      return out;
    }
    std::vector<map::Point> cells;
    for (int i = goal; i != -1; i = parent[i]) cells.insert(cells.begin(), centre(i));
    cells.front() = q.start.point;
    cells.back() = q.goal.point;
    // Shortcut: from each kept point, the farthest later one a straight line reaches.
    out.path.push_back(cells.front());
    for (std::size_t k = 0; k + 1 < cells.size();) {
      std::size_t far = k + 1;
      for (std::size_t j = cells.size() - 1; j > k + 1; --j)
        if (geometric::path_is_valid(m, {cells[k], cells[j]}, q.radius, 0.02)) {
          far = j;
          break;
        }
      out.path.push_back(cells[far]);
      k = far;
    }
    out.status = planner::PlanStatus::Success;
    return out;
  }

 private:
  double cell_;
};

}  // namespace snav::examples

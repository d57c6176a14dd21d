// The extruded walls against the map they come from: no wall stands in the free space, and
// every step out of the free space (but through a doorway) meets a wall.
#include "snav/sim/mjcf_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/sim_test_scenes.h"
#include "snav/sgraph/grid_building.h"
#include "snav/sim/mujoco_world.h"

namespace snav::sim {
namespace {

namespace bg = boost::geometry;

// The wall boxes of a scene, as footprints in the plane (static tiles sit at the origin, so a
// geom's position is its place in the world).
std::vector<map::Polygon> wall_footprints(const map::GlobalMap& m) {
  ModelPtr model = load_model_from_xml(build_mjcf(m, {}));
  const mjModel* mm = model.get();
  std::vector<map::Polygon> out;
  for (int g = 0; g < mm->ngeom; ++g) {
    const char* name = mj_id2name(mm, mjOBJ_GEOM, g);
    if (!name || std::string(name).rfind("wall_", 0) != 0) continue;
    const mjtNum* p = mm->geom_pos + 3 * g;
    const mjtNum* q = mm->geom_quat + 4 * g;
    const mjtNum* s = mm->geom_size + 3 * g;
    const double yaw = 2 * std::atan2(q[3], q[0]);  // about z only
    const double c = std::cos(yaw), sn = std::sin(yaw);
    map::Polygon box;
    for (const auto& [u, v] : std::vector<std::pair<double, double>>{
             {-s[0], -s[1]}, {s[0], -s[1]}, {s[0], s[1]}, {-s[0], s[1]}, {-s[0], -s[1]}})
      box.outer().emplace_back(p[0] + c * u - sn * v, p[1] + sn * u + c * v);
    bg::correct(box);
    out.push_back(box);
  }
  return out;
}

void expect_walls_fit(const map::GlobalMap& m, const std::string& what) {
  const std::vector<map::Polygon> walls = wall_footprints(m);
  ASSERT_FALSE(walls.empty());
  for (std::size_t k = 0; k < walls.size(); ++k) {
    map::MultiPolygon inside;
    bg::intersection(walls[k], m.free_space(), inside);
    EXPECT_LT(bg::area(inside), 1e-6) << what << ": wall " << k << " stands in the free space";
  }
  // Probes a quarter of a wall's thickness outside every boundary edge, at its ends and
  // between: each lies in a wall box (a doorway's mouth is not on the boundary: rooms and
  // passages are one free space there).
  const double t = SceneSettings{}.wall_thickness;
  int probes = 0, missed = 0;
  for (const map::Segment& e : map::boundary_segments(m.free_space())) {
    const double dx = e.second.x() - e.first.x(), dy = e.second.y() - e.first.y();
    const double len = std::hypot(dx, dy);
    if (len < 1e-6) continue;
    const double ox = -dy / len, oy = dx / len;  // outside: left of the ring's direction
    for (double u : {0.02, 0.25, 0.5, 0.75, 0.98}) {
      const map::Point p(e.first.x() + u * dx + ox * t / 4, e.first.y() + u * dy + oy * t / 4);
      if (m.is_free(p)) continue;  // a corner's probe that landed in the free space again
      ++probes;
      bool hit = false;
      for (const map::Polygon& w : walls) hit = hit || bg::covered_by(p, w);
      if (!hit) ++missed;
    }
  }
  EXPECT_GT(probes, 0);
  EXPECT_EQ(missed, 0) << what << ": " << missed << " of " << probes
                       << " probes outside the free space meet no wall";
}

TEST(MjcfBuilder, WallsStayOutOfTheFreeSpaceAndCloseItOnThePaperMap) {
  expect_walls_fit(test_scenes::paper(), "paper map");
}

TEST(MjcfBuilder, WallsFitAnLShapedRoomAColumnAndASlantedWall) {
  expect_walls_fit(test_scenes::outline_flat(), "outline flat");
}

TEST(MjcfBuilder, WallsFitAGridBuilding) {
  sgraph::GridBuildingSpec spec;
  spec.rows = 3;
  spec.cols = 3;
  spec.seed = 7;
  expect_walls_fit(map::GlobalMap::build(sgraph::make_grid_building(spec)), "3x3 grid");
}

}  // namespace
}  // namespace snav::sim

// How each stage grows with the building: grid buildings of rows x columns rooms (seed 1,
// random door offsets, 30% extra doorways), timed stage by stage in one process.
//   build/bench/snav_bench_growth OUT [--points-per-circle=N] [SIDE ...]   (sides 4 8 16 32)
// Writes OUT/growth.csv, OUT/growth.md (the BENCHMARKS table) and OUT/growth.svg (log-log),
// and OUT/grid_<side>.yaml, the scenes, for timing whole commands (bench/growth.sh).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "snav/eval/planner_benchmark.h"
#include "snav/geometric/exact_optimum.h"
#include "snav/geometric/polyanya.h"
#include "snav/planner/snav_planner.h"
#include "snav/semantic/semantic_graph.h"
#include "snav/sgraph/grid_building.h"
#include "snav/sgraph/scene_loader.h"
#include "snav/sgraph/scene_writer.h"
#include "snav/sim/mujoco_world.h"
#include "snav/sim/rollout.h"
#include "snav/sim/urdf_importer.h"

namespace {

using namespace snav;
namespace planner = ::snav::planner;  // the S-Nav module (its folder is snav/)
using Clock = std::chrono::steady_clock;

double seconds_of(const std::function<void()>& f) {
  const auto t0 = Clock::now();
  f();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double repeat(int reps, const std::function<void()>& f) {
  std::vector<double> t;
  for (int k = 0; k < reps; ++k) t.push_back(seconds_of(f));
  return median(t);
}

struct Row {
  int rooms = 0, doorways = 0;
  double load = 0, map = 0, semantic = 0, planning = 0, optimum_build = 0, optimum_query = 0,
         optimum_query_max = 0, mjcf = 0, rollout60 = 0;
  int planned = 0, succeeded = 0;
  double ratio_median = 0, ratio_p95 = 0;
  std::size_t cells = 0;
  double rollout_sim = 0;
};

// Stage name, the column it comes from, a colour and a dash pattern for the plot.
struct Series {
  const char* name;
  double Row::*value;
  const char* colour;
};
const Series kSeries[] = {
    {"load (YAML)", &Row::load, "#6a1b9a"},
    {"map (contours, union, SDF)", &Row::map, "#1565c0"},
    {"semantic search, per query", &Row::semantic, "#00838f"},
    {"planning, sps at 0.1 s, per query", &Row::planning, "#2e7d32"},
    {"optimum: mesh", &Row::optimum_build, "#ef6c00"},
    {"optimum: Polyanya, median query", &Row::optimum_query, "#c62828"},
    {"optimum: Polyanya, slowest query", &Row::optimum_query_max, "#ad1457"},
    {"MJCF generation + compile", &Row::mjcf, "#4e342e"},
    {"60 s rollout", &Row::rollout60, "#455a64"},
};

std::string svg_plot(const std::vector<Row>& rows) {
  const double W = 760, H = 520, L = 70, R = 270, T = 30, B = 60;
  const double x0 = std::log10(10), x1 = std::log10(2000), y0 = -6, y1 = 2;
  auto px = [&](double rooms) { return L + (std::log10(rooms) - x0) / (x1 - x0) * (W - L - R); };
  auto py = [&](double s) {
    return T + (y1 - std::log10(std::max(s, 1e-9))) / (y1 - y0) * (H - T - B);
  };
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
       "fill=\"white\"/>\n";
  for (int e = static_cast<int>(y0); e <= y1; ++e) {
    o << "<line x1=\"" << L << "\" x2=\"" << W - R << "\" y1=\"" << py(std::pow(10, e))
      << "\" y2=\"" << py(std::pow(10, e)) << "\" stroke=\"#ddd\"/>\n<text x=\"" << L - 6
      << "\" y=\"" << py(std::pow(10, e)) + 4 << "\" text-anchor=\"end\">1e" << e << " s</text>\n";
  }
  for (const Row& r : rows)
    o << "<line x1=\"" << px(r.rooms) << "\" x2=\"" << px(r.rooms) << "\" y1=\"" << T << "\" y2=\""
      << H - B << "\" stroke=\"#eee\"/>\n<text x=\"" << px(r.rooms) << "\" y=\"" << H - B + 16
      << "\" text-anchor=\"middle\">" << r.rooms << "</text>\n";
  o << "<text x=\"" << (L + W - R) / 2 << "\" y=\"" << H - 20
    << "\" text-anchor=\"middle\">rooms (grid buildings, log scale)</text>\n";
  // A guide of slope 1: time proportional to the rooms.
  o << "<line x1=\"" << px(16) << "\" y1=\"" << py(1e-3) << "\" x2=\"" << px(1024) << "\" y2=\""
    << py(64e-3) << "\" stroke=\"#999\" stroke-dasharray=\"4 4\"/>\n";
  double ly = T + 10;
  for (const Series& s : kSeries) {
    o << "<polyline fill=\"none\" stroke=\"" << s.colour << "\" stroke-width=\"2\" points=\"";
    for (const Row& r : rows) o << px(r.rooms) << "," << py(r.*s.value) << " ";
    o << "\"/>\n";
    for (const Row& r : rows)
      o << "<circle cx=\"" << px(r.rooms) << "\" cy=\"" << py(r.*s.value) << "\" r=\"3\" fill=\""
        << s.colour << "\"/>\n";
    o << "<line x1=\"" << W - R + 15 << "\" x2=\"" << W - R + 40 << "\" y1=\"" << ly << "\" y2=\""
      << ly << "\" stroke=\"" << s.colour << "\" stroke-width=\"2\"/>\n<text x=\"" << W - R + 46
      << "\" y=\"" << ly + 4 << "\">" << s.name << "</text>\n";
    ly += 20;
  }
  o << "<line x1=\"" << W - R + 15 << "\" x2=\"" << W - R + 40 << "\" y1=\"" << ly << "\" y2=\""
    << ly << "\" stroke=\"#999\" stroke-dasharray=\"4 4\"/>\n<text x=\"" << W - R + 46 << "\" y=\""
    << ly + 4 << "\">proportional to the rooms</text>\n</svg>\n";
  return o.str();
}

Row measure(int side, const std::filesystem::path& out, const sim::RobotModel& robot, int ppc) {
  constexpr int kReps = 5, kQueries = 20;
  Row row;
  sgraph::GridBuildingSpec g;
  g.rows = g.cols = side;
  const sgraph::Scene scene = sgraph::make_grid_building(g);
  const std::string file = (out / ("grid_" + std::to_string(side) + ".yaml")).string();
  std::ofstream(file) << sgraph::scene_to_yaml(
      scene, "grid " + std::to_string(side) + " x " + std::to_string(side) + ", seed 1");
  row.rooms = static_cast<int>(scene.rooms.size());
  row.doorways = static_cast<int>(scene.doorways.size());
  row.load = repeat(kReps, [&] { sgraph::load_scene(file); });
  row.map = repeat(kReps, [&] { map::GlobalMap::build(scene); });
  const map::GlobalMap m = map::GlobalMap::build(scene);

  planner::PlannerSettings ps;  // the defaults: sps, 0.1 s, radius 0.2 m
  const auto pairs = eval::random_pairs(m, kQueries, 1, ps.robot_radius + 0.05);
  const semantic::SemanticGraph graph(m, ps.semantic);
  std::vector<double> sem;
  for (const auto& q : pairs)
    sem.push_back(seconds_of([&] { graph.search(q.start_room, q.start, q.goal_room, q.goal); }));
  row.semantic = median(sem);

  row.optimum_build =
      repeat(kReps, [&] { geometric::ExactOptimum(m.free_space(), ps.robot_radius, ppc); });
  const geometric::ExactOptimum opt(m.free_space(), ps.robot_radius, ppc);
  row.cells = opt.mesh().cells().size();
  std::vector<double> oq, ratios, plan_s;
  for (const auto& q : pairs) {
    std::optional<double> best;
    oq.push_back(seconds_of([&] { best = opt.shortest(q.start, q.goal); }));
    planner::SnavPlanner sps(m, ps);
    const planner::Plan p = sps.plan({q.start_room, q.start, ""}, {q.goal_room, q.goal, ""});
    plan_s.push_back(p.total_seconds);
    ++row.planned;
    if (p.status == planner::PlanStatus::Success && best) {
      ++row.succeeded;
      ratios.push_back(p.length / *best);
    }
  }
  row.optimum_query = median(oq);
  row.optimum_query_max = *std::max_element(oq.begin(), oq.end());
  row.planning = median(plan_s);
  std::sort(ratios.begin(), ratios.end());
  row.ratio_median = median(ratios);
  row.ratio_p95 =
      ratios.empty() ? 0 : ratios[std::min(ratios.size() - 1, std::size_t(0.95 * ratios.size()))];

  // The scene with the robot, and a corner-to-corner path driven for 60 simulated seconds.
  const double radius = robot.footprint_radius + 0.08;  // the harness's planning radius
  planner::PlannerSettings drive = ps;
  drive.robot_radius = radius;
  planner::SnavPlanner driver(m, drive);
  const planner::Plan p =
      driver.plan(semantic::resolve_endpoint("r0c0", m),
                  semantic::resolve_endpoint(
                      "r" + std::to_string(side - 1) + "c" + std::to_string(side - 1), m));
  const sim::SceneSettings ss;
  row.mjcf = repeat(kReps, [&] {
    sim::load_model_from_xml(
        sim::build_mjcf(m, ss, sim::RobotPlacement{&robot, p.path[0].x(), p.path[0].y(), 0}));
  });
  sim::RunSettings rs;
  rs.max_time = 60;
  rs.wall_clock_limit = 600;
  const sim::RunResult run = sim::drive_path(m, robot, p.path, rs);
  row.rollout_sim = run.sim_time;
  row.rollout60 = run.sim_time > 0 ? run.wall_seconds * 60.0 / run.sim_time : 0;
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: snav_bench_growth OUT [SIDE ...]\n";
    return 2;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::create_directories(out);
  std::vector<int> sides;
  int ppc = 32;  // the optimum's default
  for (int k = 2; k < argc; ++k) {
    const std::string a = argv[k];
    if (a.rfind("--points-per-circle=", 0) == 0)
      ppc = std::stoi(a.substr(20));
    else
      sides.push_back(std::stoi(a));
  }
  if (sides.empty()) sides = {4, 8, 16, 32};
  const sim::RobotModel robot =
      sim::import_urdf(std::string(SNAV_BENCH_SOURCE_DIR) + "/models/diffbot.urdf");
  std::vector<Row> rows;
  for (int side : sides) {
    std::cerr << "grid " << side << " x " << side << "...\n";
    rows.push_back(measure(side, out, robot, ppc));
  }
  std::ofstream csv(out / "growth.csv");
  csv << "rooms,doorways,mesh_cells,load_s,map_s,semantic_s,planning_s,optimum_mesh_s,"
         "optimum_query_s,optimum_query_max_s,mjcf_s,rollout_60s_s,sps_success,sps_ratio_median,"
         "sps_ratio_p95\n";
  std::ostringstream md;
  md << "| rooms (doorways) | load | map | semantic search | planning (sps, 0.1 s) | optimum: mesh "
        "(cells) | optimum: query median, max | MJCF + compile | 60 s rollout | sps success, "
        "ratio median, p95 |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  char line[1024];
  for (const Row& r : rows) {
    std::snprintf(line, sizeof line,
                  "%d,%d,%zu,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%d/%d,%.5f,%.5f\n",
                  r.rooms, r.doorways, r.cells, r.load, r.map, r.semantic, r.planning,
                  r.optimum_build, r.optimum_query, r.optimum_query_max, r.mjcf, r.rollout60,
                  r.succeeded, r.planned, r.ratio_median, r.ratio_p95);
    csv << line;
    std::snprintf(
        line, sizeof line,
        "| %d (%d) | %.0f ms | %.0f ms | %.3f ms | %.1f ms | %.0f ms (%zu) | %.2f ms, %.1f ms | "
        "%.0f ms | %.2f s | %d/%d, %.4f, %.4f |\n",
        r.rooms, r.doorways, r.load * 1e3, r.map * 1e3, r.semantic * 1e3, r.planning * 1e3,
        r.optimum_build * 1e3, r.cells, r.optimum_query * 1e3, r.optimum_query_max * 1e3,
        r.mjcf * 1e3, r.rollout60, r.succeeded, r.planned, r.ratio_median, r.ratio_p95);
    md << line;
  }
  std::ofstream(out / "growth.md") << md.str();
  std::ofstream(out / "growth.svg") << svg_plot(rows);
  std::cout << md.str();
  return 0;
}

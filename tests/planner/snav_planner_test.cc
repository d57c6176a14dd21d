#include "snav/planner/snav_planner.h"

#include <gtest/gtest.h>

#include <chrono>
#include <limits>

#include "snav/eval/planner_benchmark.h"
#include "snav/geometric/exact_optimum.h"
#include "snav/geometric/path_shortener.h"
#include "snav/semantic/endpoint.h"
#include "snav/sgraph/grid_building.h"
#include "snav/sgraph/scene_loader.h"
#include "snav/planner/subproblem_solver.h"
#include "test_support.h"

namespace snav::planner {
namespace {

const map::GlobalMap& paper() {
  static const map::GlobalMap m = map::GlobalMap::build(
      sgraph::load_scene(test::source_dir() + "/scenes/snav_paper.yaml").scene);
  return m;
}

const map::GlobalMap& outline_flat() {
  static const map::GlobalMap m = map::GlobalMap::build(
      sgraph::load_scene(test::source_dir() + "/scenes/outline_flat.yaml").scene);
  return m;
}

PlannerSettings reproducible(Mode mode) {
  PlannerSettings s;
  s.mode = mode;
  s.iterations = 1500;
  s.seed = 11;
  return s;
}

TEST(SplitRoute, OneSubproblemPerRoomThroughDoorwayCentres) {
  const map::GlobalMap& m = paper();
  semantic::SemanticGraph g(m);
  const semantic::Route r = g.search(1, 8);
  const auto subs = split_route(r, m, map::Point(1, 1), map::Point(16, 12));
  ASSERT_EQ(subs.size(), r.rooms.size());
  EXPECT_NEAR(subs.front().start.x(), 1.0, 1e-12);
  EXPECT_NEAR(subs.back().goal.x(), 16.0, 1e-12);
  for (std::size_t k = 0; k + 1 < subs.size(); ++k) {
    const map::DoorwayPassage* d = m.doorway(r.doorways[k]);
    EXPECT_TRUE(boost::geometry::equals(subs[k].goal, d->center));
    EXPECT_TRUE(boost::geometry::equals(subs[k + 1].start, d->center));
    EXPECT_EQ(subs[k].room, r.rooms[k]);
  }
  EXPECT_EQ(subs.front().doorways.size(), 1u);
  if (subs.size() > 2) {
    EXPECT_EQ(subs[1].doorways.size(), 2u);
  }
}

TEST(SplitRoute, DoorwayGoalsAreTheOpeningsClearOfTheJambs) {
  const map::GlobalMap& m = paper();
  semantic::SemanticGraph g(m);
  const semantic::Route r = g.search(1, 8);
  const auto subs = split_route(r, m, map::Point(1, 1), map::Point(16, 12), 0.21);
  ASSERT_EQ(subs.size(), r.rooms.size());
  for (std::size_t k = 0; k + 1 < subs.size(); ++k) {
    ASSERT_TRUE(subs[k].goal_opening) << k;
    const map::DoorwayPassage* d = m.doorway(r.doorways[k]);
    const auto& o = *subs[k].goal_opening;
    EXPECT_NEAR(std::hypot(o.b.x() - o.a.x(), o.b.y() - o.a.y()), d->width - 0.42, 1e-9);
    EXPECT_TRUE(m.disc_fits(o.a, 0.2) && m.disc_fits(o.b, 0.2));
  }
  EXPECT_FALSE(subs.back().goal_opening) << "the query's goal is a point";
  // Too narrow for the clearance: the centre stays the goal.
  EXPECT_FALSE(doorway_opening(*m.doorway(r.doorways[0]), 1.0));
}

TEST(SnavPlanner, EachSubproblemStartsWhereTheLastCrossed) {
  const map::GlobalMap& m = paper();
  SnavPlanner planner(m, reproducible(Mode::Sps));
  const Plan p = planner.plan(semantic::resolve_endpoint("kitchen", m),
                              semantic::resolve_endpoint("lounge", m));
  ASSERT_EQ(p.status, PlanStatus::Success);
  ASSERT_GT(p.subproblems.size(), 2u);
  for (std::size_t k = 0; k + 1 < p.subproblems.size(); ++k) {
    const auto& end = p.subproblems[k].result.path.back();
    EXPECT_TRUE(boost::geometry::equals(p.subproblems[k + 1].problem.start, end)) << k;
    EXPECT_TRUE(boost::geometry::equals(p.subproblems[k + 1].result.path.front(), end)) << k;
  }
}

TEST(SnavPlanner, TheFinalOptimisationComesWithinHalfAPercentOfTheOptimum) {
  const map::GlobalMap& m = paper();
  const auto from = semantic::resolve_endpoint("kitchen", m),
             to = semantic::resolve_endpoint("14.5,2", m);
  const geometric::ExactOptimum vg(m.free_space(), 0.2);
  const double best = *vg.shortest(from.point, to.point);
  PlannerSettings s = reproducible(Mode::Sps);
  const Plan tight = SnavPlanner(m, s).plan(from, to);
  s.tighten = false;
  s.doorway_goals = false;
  const Plan paper_version = SnavPlanner(m, s).plan(from, to);
  ASSERT_EQ(tight.status, PlanStatus::Success);
  ASSERT_EQ(paper_version.status, PlanStatus::Success);
  EXPECT_LT(tight.length, best * 1.005);
  EXPECT_LT(tight.length, paper_version.length);
  EXPECT_TRUE(geometric::path_is_valid(m, tight.path, 0.2 - 1e-3));
}

class EveryMode : public ::testing::TestWithParam<Mode> {};

TEST_P(EveryMode, PathIsValidAndNeverShorterThanTheOptimum) {
  const map::GlobalMap& m = paper();
  SnavPlanner planner(m, reproducible(GetParam()));
  const auto from = semantic::resolve_endpoint("kitchen", m);
  const auto to = semantic::resolve_endpoint("14.5,2", m);
  const Plan p = planner.plan(from, to);
  ASSERT_EQ(p.status, PlanStatus::Success);
  EXPECT_TRUE(geometric::path_is_valid(m, p.path, 0.2 - 1e-3));
  EXPECT_LE(p.length, p.raw_length + 1e-9);
  const geometric::ExactOptimum vg(m.free_space(), 0.2);
  const double best = *vg.shortest(from.point, to.point);
  // Motion checks every 2 cm may shave a fraction of a millimetre off a corner.
  EXPECT_GE(p.length, best - 2e-3);
  EXPECT_GT(p.samples, 0);
}

TEST_P(EveryMode, SameSeedSamePath) {
  const map::GlobalMap& m = paper();
  const auto from = semantic::resolve_endpoint("lab", m),
             to = semantic::resolve_endpoint("office", m);
  const Plan a = SnavPlanner(m, reproducible(GetParam())).plan(from, to);
  const Plan b = SnavPlanner(m, reproducible(GetParam())).plan(from, to);
  ASSERT_EQ(a.status, PlanStatus::Success);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t k = 0; k < a.path.size(); ++k)
    EXPECT_TRUE(boost::geometry::equals(a.path[k], b.path[k]));
  EXPECT_EQ(a.samples, b.samples);
  // Progress is sampled by iteration: the same samples but for their times.
  ASSERT_EQ(a.progress.size(), b.progress.size());
  for (std::size_t k = 0; k < a.progress.size(); ++k) {
    EXPECT_EQ(a.progress[k].iterations, b.progress[k].iterations);
    EXPECT_EQ(a.progress[k].best_cost, b.progress[k].best_cost);
  }
}

TEST_P(EveryMode, ProgressFallsToTheRawPathsLength) {
  const map::GlobalMap& m = paper();
  const auto from = semantic::resolve_endpoint("lab", m),
             to = semantic::resolve_endpoint("office", m);
  const Plan p = SnavPlanner(m, reproducible(GetParam())).plan(from, to);
  ASSERT_EQ(p.status, PlanStatus::Success);
  ASSERT_GE(p.progress.size(), 2u);
  for (std::size_t k = 1; k < p.progress.size(); ++k) {
    EXPECT_GT(p.progress[k].seconds, p.progress[k - 1].seconds);
    EXPECT_GE(p.progress[k].iterations, p.progress[k - 1].iterations);
    EXPECT_LE(p.progress[k].best_cost, p.progress[k - 1].best_cost + 1e-9);
  }
  EXPECT_LE(p.progress.back().seconds, p.total_seconds);
  EXPECT_NEAR(p.progress.back().best_cost, p.raw_length, 1e-6);
  EXPECT_GT(p.progress.back().iterations, 0);
}

TEST(PlanProgress, SumsTheSubproblemsBestCostsOnTheQuerysClock) {
  using std::chrono::milliseconds;
  const auto t0 = std::chrono::steady_clock::now();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<SubproblemResult> subs(3);
  subs[0].result.made = t0 + milliseconds(1000);
  subs[0].result.progress = {{0.0, inf, 64}, {0.5, 3.0, 128}};
  subs[1].result.made = t0 + milliseconds(2000);
  subs[1].result.progress = {{0.25, 5.0, 64}};
  subs[2].reused = true;  // its length counts from the start; its old samples do not
  subs[2].result.length = 1.0;
  subs[2].result.progress = {{9.0, 7.0, 999}};
  const std::vector<geometric::ProgressSample> p = plan_progress(subs, t0);
  ASSERT_EQ(p.size(), 4u);
  const double at[] = {0.0, 1.0, 1.5, 2.25};
  const long iterations[] = {0, 64, 128, 192};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(p[k].seconds, at[k], 1e-9);
    EXPECT_EQ(p[k].iterations, iterations[k]);
  }
  EXPECT_EQ(p[2].best_cost, inf);  // until every subproblem has a path
  EXPECT_DOUBLE_EQ(p[3].best_cost, 9.0);
}

// Rooms of any shape: round the inner corner of an L, past a column, along a slanted wall.
TEST_P(EveryMode, RoomsGivenByTheirOutlineArePlannedRoundTheirCorners) {
  const map::GlobalMap& m = outline_flat();
  const std::vector<std::pair<std::string, std::string>> queries = {
      {"2,7", "7,2"},      // both in the L: the straight line cuts its notch
      {"1,1", "11,7"},     // living to hall, through the kitchen or the study
      {"5,7.5", "3,3"}};   // study into the living room's far arm
  for (const auto& [a, b] : queries) {
    const auto from = semantic::resolve_endpoint(a, m), to = semantic::resolve_endpoint(b, m);
    const Plan p = SnavPlanner(m, reproducible(GetParam())).plan(from, to);
    ASSERT_EQ(p.status, PlanStatus::Success) << a << " -> " << b;
    EXPECT_TRUE(geometric::path_is_valid(m, p.path, 0.2 - 1e-3)) << a << " -> " << b;
    const geometric::ExactOptimum opt(m.free_space(), 0.2);
    const double best = *opt.shortest(from.point, to.point);
    EXPECT_GE(p.length, best - 2e-3);
    // Within a few percent of the optimum: the restricted modes give the region's best path.
    EXPECT_LT(p.length, best * 1.05) << to_string(GetParam()) << " " << a << " -> " << b;
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, EveryMode, ::testing::Values(Mode::Irrt, Mode::SGraphs, Mode::Sps),
                         [](const auto& info) { return std::string(to_string(info.param)); });

TEST(SnavPlanner, BlockedDoorwayResolvesOnlyChangedSubproblems) {
  const map::GlobalMap& m = paper();
  SnavPlanner planner(m, reproducible(Mode::Sps));
  const auto from = semantic::resolve_endpoint("lab", m),
             to = semantic::resolve_endpoint("lounge", m);
  const Plan first = planner.plan(from, to);
  ASSERT_EQ(first.status, PlanStatus::Success);
  EXPECT_EQ(first.reused_subproblems, 0);
  // Block the doorway into the lounge's neighbour on the route and plan again.
  const sgraph::Id cut = first.route.doorways.front();
  planner.block_doorway(cut);
  const Plan second = planner.plan(from, to);
  ASSERT_EQ(second.status, PlanStatus::Success);
  for (sgraph::Id d : second.route.doorways) EXPECT_NE(d, cut);
  EXPECT_GT(second.reused_subproblems, 0) << "the part of the route after the detour is unchanged";
  EXPECT_GT(second.planned_subproblems, 0);
  EXPECT_EQ(second.solved_subproblems, static_cast<int>(second.subproblems.size()));
  EXPECT_EQ(second.planned_subproblems + second.reused_subproblems, second.solved_subproblems);
  EXPECT_TRUE(geometric::path_is_valid(m, second.path, 0.2 - 1e-3));
}

TEST(SnavPlanner, AReplanAtATenthOfTheEffortKeepsTheQuality) {
  const map::GlobalMap& m = paper();
  const auto from = semantic::resolve_endpoint("lab", m),
             to = semantic::resolve_endpoint("lounge", m);
  SnavPlanner full(m, reproducible(Mode::Sps)), tenth(m, reproducible(Mode::Sps));
  full.block_doorway(106);
  tenth.block_doorway(106);
  const Plan a = full.plan(from, to), b = tenth.plan(from, to, 0.1);
  ASSERT_EQ(a.status, PlanStatus::Success);
  ASSERT_EQ(b.status, PlanStatus::Success);
  EXPECT_LT(b.samples, a.samples);
  EXPECT_LT(b.length, a.length * 1.01) << "the final optimisation restores the quality";
  EXPECT_TRUE(geometric::path_is_valid(m, b.path, 0.2 - 1e-3));
  EXPECT_THROW(tenth.plan(from, to, 0.0), std::invalid_argument);
  EXPECT_THROW(tenth.plan(from, to, 1.5), std::invalid_argument);
}

TEST(SnavPlanner, NoRouteWhenTheGoalIsCutOff) {
  const map::GlobalMap& m = paper();
  SnavPlanner planner(m, reproducible(Mode::Sps));
  planner.block_doorway(109);  // the lounge's only doorway
  const Plan p = planner.plan(semantic::resolve_endpoint("kitchen", m),
                              semantic::resolve_endpoint("lounge", m));
  EXPECT_EQ(p.status, PlanStatus::NoRoute);
  EXPECT_TRUE(p.path.empty());
}

TEST(SnavPlanner, ParallelScheduleSolvesToo) {
  const map::GlobalMap& m = paper();
  PlannerSettings s = reproducible(Mode::Sps);
  s.schedule = Schedule::Parallel;
  SnavPlanner planner(m, s);
  const Plan p = planner.plan(semantic::resolve_endpoint("kitchen", m),
                              semantic::resolve_endpoint("lounge", m));
  ASSERT_EQ(p.status, PlanStatus::Success);
  EXPECT_TRUE(geometric::path_is_valid(m, p.path, 0.2 - 1e-3));
}

map::GlobalMap grid(int rows, int cols, std::uint32_t seed) {
  sgraph::GridBuildingSpec g;
  g.rows = rows;
  g.cols = cols;
  g.seed = seed;
  return map::GlobalMap::build(sgraph::make_grid_building(g));
}

// The sanitizer build runs many times slower, and setting up a subproblem (Boost.Geometry,
// instrumented) more so: a wall-clock budget means nothing there.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

// A long route under a time budget: every subproblem gets a path. Equal shares fixed up
// front let one hard subproblem overrun its share and left the last ones a tenth of a
// millisecond each: corner to corner on a 32 x 32 grid (63 subproblems) ended PlanFailed at
// 0.1 s, one subproblem unsolved after 131 samples.
TEST(SnavPlanner, EverySubproblemOfALongRouteGetsAPath) {
  if (kSanitized) GTEST_SKIP() << "a wall-clock budget; the Release build's run holds it";
  static const map::GlobalMap m = grid(32, 32, 1);
  PlannerSettings s;
  s.time_budget = 0.1;
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    s.seed = seed;
    SnavPlanner planner(m, s);
    const Plan p = planner.plan(semantic::resolve_endpoint("r0c0", m),
                                semantic::resolve_endpoint("r31c31", m));
    ASSERT_EQ(p.status, PlanStatus::Success) << "seed " << seed;
    EXPECT_GE(p.subproblems.size(), 50u);
    EXPECT_EQ(p.solved_subproblems, static_cast<int>(p.subproblems.size()));
    EXPECT_TRUE(geometric::path_is_valid(m, p.path, 0.2 - 1e-3));
  }
}

TEST(SnavPlanner, SolvedSubproblemsCountPaths) {
  const map::GlobalMap m = grid(4, 4, 2);
  PlannerSettings s = reproducible(Mode::Sps);
  s.iterations = 1;  // too few for any subproblem the straight line does not solve
  const Plan p = SnavPlanner(m, s).plan(semantic::resolve_endpoint("r0c0", m),
                                        semantic::resolve_endpoint("r3c3", m));
  int with_path = 0;
  for (const SubproblemResult& r : p.subproblems) with_path += r.result.solved;
  EXPECT_EQ(p.solved_subproblems, with_path);
  EXPECT_EQ(p.planned_subproblems, static_cast<int>(p.subproblems.size()));
  EXPECT_EQ(p.status == PlanStatus::Success, with_path == static_cast<int>(p.subproblems.size()));
}

// The yardstick's own property: a valid path is never shorter than the optimum. Checked
// over many queries, maps and modes against the optimum for the radius the path is valid
// for (the planners' 2 cm motion checks may shave a fraction of a millimetre off a corner).
TEST(SnavPlanner, NoValidPathIsShorterThanTheOptimum) {
  const double tol = 1e-3, radius = 0.2 - tol;
  int checked = 0;
  static const map::GlobalMap grid5 = grid(5, 5, 7);
  for (const map::GlobalMap* m : {&paper(), &grid5, &outline_flat()}) {
    const geometric::ExactOptimum opt(m->free_space(), radius);
    const auto pairs = eval::random_pairs(*m, 25, 5, 0.3);
    for (Mode mode : {Mode::Sps, Mode::SGraphs, Mode::Irrt}) {
      PlannerSettings s = reproducible(mode);
      s.iterations = 400;
      for (const auto& q : pairs) {
        SnavPlanner planner(*m, s);
        const Plan p = planner.plan({q.start_room, q.start, ""}, {q.goal_room, q.goal, ""});
        if (p.status != PlanStatus::Success) continue;
        for (const std::vector<map::Point>* path : {&p.path, &p.raw_path}) {
          if (!geometric::path_is_valid(*m, *path, radius)) continue;
          const auto best = opt.shortest(q.start, q.goal);
          ASSERT_TRUE(best);
          EXPECT_GE(geometric::path_length(*path), *best - 1e-9) << to_string(mode);
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 200);
}

TEST(PlannerSettings, RefusedLoudly) {
  PlannerSettings s;
  s.time_budget = 0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = {};
  s.planner = "astar";
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = {};
  s.tighten_share = 0.9;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = {};
  s.robot_radius = -1;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  EXPECT_THROW(parse_mode("fast"), std::invalid_argument);
}

}  // namespace
}  // namespace snav::planner

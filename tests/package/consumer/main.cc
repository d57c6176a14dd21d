// Loads a scene, builds the global map, plans one S-Nav query and prints its length:
// proof that the installed headers and libraries are enough to use S-Nav.
#include <cstdio>
#include <exception>

#include "snav/build_info.h"
#include "snav/harness/case_runner.h"
#include "snav/planner/snav_planner.h"
#include "snav/semantic/endpoint.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SCENE\n", argv[0]);
    return 2;
  }
  try {
    snav::harness::SceneSource source;
    source.scene = argv[1];
    const snav::harness::LoadedMap lm = snav::harness::load_map(source);
    snav::planner::PlannerSettings settings;
    settings.iterations = 1000;  // reproducible, independent of the machine's speed
    snav::planner::SnavPlanner planner(lm.map, settings);
    const snav::planner::Plan plan =
        planner.plan(snav::semantic::resolve_endpoint("kitchen", lm.map),
                     snav::semantic::resolve_endpoint("lounge", lm.map));
    std::printf("snav %s: %s, path %.3f m\n", snav::kVersion, snav::planner::to_string(plan.status),
                plan.length);
    return plan.status == snav::planner::PlanStatus::Success && plan.length > 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}

// A regression suite (issue 6, first slice): cases of scene, robot, start/goal and mode,
// each with its expected status and metric bounds.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace snav::eval {

struct Bound {
  std::optional<double> min, max;
};

struct SuiteCase {
  std::string id;            // unique within the suite
  std::string scene, robot;  // paths, relative to the suite file's folder
  std::string from, to;      // x,y, room id or name
  std::string mode = "sps", planner = "informedrrtstar";
  long iterations = 1500;  // reproducible by default
  std::uint32_t seed = 1;
  double max_time = 120;  // simulated seconds
  std::string expect_status = "Success";
  std::vector<long> block;              // doorways blocked on the semantic layer
  std::map<std::string, Bound> bounds;  // metric (a dotted path into the run JSON) -> bounds
  int line = 0;
};

struct Suite {
  std::string name, file;
  std::vector<SuiteCase> cases;
};

/// Parses a suite file; throws sgraph::SceneError naming the file, the line and the case.
Suite load_suite(const std::string& path);

}  // namespace snav::eval

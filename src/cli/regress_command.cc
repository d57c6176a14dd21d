#include "cli/regress_command.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

#include "cli/exit_codes.h"
#include "cli/map_summary.h"
#include "cli/output_file.h"
#include "cli/run_report.h"
#include "eval/suite.h"
#include "eval/suite_check.h"
#include "map/map_svg.h"
#include "semantic/endpoint.h"
#include "sgraph/scene_loader.h"
#include "sim/urdf_importer.h"
#include "snav/snav_planner.h"

namespace snav::cli {
namespace {

struct RegressArgs {
  std::string suite, out = "out/regress", shard;
  int jobs = 0;
  bool resume = false;
};

// Maps and robots shared by the cases that name the same file (read-only once built).
class Library {
 public:
  const map::GlobalMap& map(const std::string& path) {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = maps_.find(path);
    if (it == maps_.end()) {
      const sgraph::LoadedScene s = sgraph::load_scene(path);
      it = maps_
               .emplace(path, std::make_unique<Entry>(
                                  Entry{map::GlobalMap::build(s.scene), s.scene.wall_height}))
               .first;
    }
    return it->second->map;
  }
  double wall_height(const std::string& path) {
    map(path);
    std::lock_guard<std::mutex> lock(mu_);
    return maps_.at(path)->wall_height;
  }
  const sim::RobotModel& robot(const std::string& path) {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = robots_.find(path);
    if (it == robots_.end())
      it = robots_.emplace(path, std::make_unique<sim::RobotModel>(sim::import_urdf(path))).first;
    return *it->second;
  }

 private:
  struct Entry {
    map::GlobalMap map;
    double wall_height;
  };
  std::mutex mu_;
  std::map<std::string, std::unique_ptr<Entry>> maps_;
  std::map<std::string, std::unique_ptr<sim::RobotModel>> robots_;
};

nlohmann::json run_case(const eval::SuiteCase& c, Library& lib) {
  const map::GlobalMap& m = lib.map(c.scene);
  const sim::RobotModel& robot = lib.robot(c.robot);
  snav::PlannerSettings ps;
  ps.mode = snav::parse_mode(c.mode);
  ps.planner = c.planner;
  ps.iterations = c.iterations;
  ps.seed = c.seed;
  ps.robot_radius = robot.footprint_radius + 0.08;
  snav::SnavPlanner planner(m, ps);
  for (long d : c.block) planner.block_doorway(d);
  const snav::Plan plan =
      planner.plan(semantic::resolve_endpoint(c.from, m), semantic::resolve_endpoint(c.to, m));
  sim::RunResult r;
  if (const auto status = undrivable(plan)) {
    r.status = *status;
  } else {
    sim::RunSettings rs;
    rs.max_time = c.max_time;
    rs.scene.wall_height = lib.wall_height(c.scene);
    r = sim::drive_path(m, robot, plan.path, rs);
  }
  nlohmann::json j = run_json(plan, r, robot);
  j["wall"] = {{"planning_s", plan.total_seconds}, {"simulation_s", r.wall_seconds}};
  return j;
}

int run_regress(const RegressArgs& a) {
  const eval::Suite suite = eval::load_suite(a.suite);
  int shard = 0, shards = 1;
  if (!a.shard.empty() && (std::sscanf(a.shard.c_str(), "%d/%d", &shard, &shards) != 2 ||
                           shards < 1 || shard < 0 || shard >= shards))
    throw std::invalid_argument("--shard '" + a.shard + "': give I/N with 0 <= I < N");
  std::filesystem::create_directories(a.out);
  const std::string results_path = a.out + "/results.jsonl";

  // What is already in DIR: with --resume those cases are not run again. A line cut off by
  // a kill is ignored (and rewritten by the rerun of its case).
  std::map<std::string, nlohmann::json> done;
  if (a.resume) {
    std::ifstream in(results_path);
    std::string line;
    while (std::getline(in, line)) {
      try {
        nlohmann::json j = nlohmann::json::parse(line);
        done[j.at("case").get<std::string>()] = j;
      } catch (const std::exception&) {
      }
    }
  }
  {
    // Keep only whole lines: rewrite the file from what was read (or start it empty).
    std::string keep;
    for (const auto& [id, j] : done) keep += j.dump() + "\n";
    write_file_atomic(results_path, keep);
  }
  std::vector<const eval::SuiteCase*> todo;
  for (std::size_t k = 0; k < suite.cases.size(); ++k)
    if (static_cast<int>(k % shards) == shard && !done.count(suite.cases[k].id))
      todo.push_back(&suite.cases[k]);

  Library lib;
  std::mutex mu;
  const int fd = ::open(results_path.c_str(), O_WRONLY | O_APPEND);
  if (fd < 0) throw std::runtime_error("cannot append to " + results_path);
  std::atomic<std::size_t> next{0};
  std::size_t passed = 0, failed = 0;
  auto worker = [&] {
    for (std::size_t i = next++; i < todo.size(); i = next++) {
      const eval::SuiteCase& c = *todo[i];
      nlohmann::json j;
      try {
        j = run_case(c, lib);
      } catch (const std::exception& e) {
        j = {{"status", "Error"}, {"message", e.what()}};
      }
      const eval::CaseVerdict v = eval::check_case(c, j);
      j["case"] = c.id;
      j["pass"] = v.pass;
      j["failure"] = v.message;
      j["seed"] = c.seed;
      const std::string line = j.dump() + "\n";
      std::lock_guard<std::mutex> lock(mu);
      // One write of a whole line, then fsync: a kill never loses a finished case.
      if (::write(fd, line.data(), line.size()) != static_cast<ssize_t>(line.size()))
        throw std::runtime_error("cannot write " + results_path);
      ::fsync(fd);
      done[c.id] = j;
      (v.pass ? passed : failed) += 1;
      std::fprintf(stderr, "[%zu/%zu] %s %s%s%s\n", passed + failed, todo.size(),
                   v.pass ? "pass" : "FAIL", c.id.c_str(), v.pass ? "" : ": ", v.message.c_str());
    }
  };
  const int jobs =
      a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int w = 0; w < std::min<int>(jobs, static_cast<int>(todo.size())); ++w)
    pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  ::close(fd);

  // JUnit for the cases of this shard, in suite order.
  std::string junit;
  int tests = 0, failures = 0;
  std::string body;
  for (std::size_t k = 0; k < suite.cases.size(); ++k) {
    if (static_cast<int>(k % shards) != shard) continue;
    const eval::SuiteCase& c = suite.cases[k];
    auto it = done.find(c.id);
    if (it == done.end()) continue;
    ++tests;
    body += "  <testcase classname=\"" + map::xml_escape(suite.name) + "\" name=\"" +
            map::xml_escape(c.id) + "\"";
    if (!it->second.value("pass", false)) {
      ++failures;
      body += "><failure message=\"" + map::xml_escape(it->second.value("failure", "")) +
              "\"/></testcase>\n";
    } else {
      body += "/>\n";
    }
  }
  junit = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuite name=\"" +
          map::xml_escape(suite.name) + "\" tests=\"" + std::to_string(tests) + "\" failures=\"" +
          std::to_string(failures) + "\">\n" + body + "</testsuite>\n";
  write_file_atomic(a.out + "/junit.xml", junit);
  std::printf("%d passed, %d failed\n", tests - failures, failures);
  return failures ? kExitFailure : kExitDone;
}

}  // namespace

void add_regress_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<RegressArgs>();
  CLI::App* cmd =
      app.add_subcommand("regress", "Run a regression suite: results.jsonl and junit.xml in --out");
  cmd->add_option("suite", a->suite, "Suite file (YAML)")->required();
  cmd->add_option("--out", a->out, "Folder for results.jsonl and junit.xml")->capture_default_str();
  cmd->add_option("--jobs", a->jobs, "Cases run in parallel (0 = all cores)")
      ->capture_default_str();
  cmd->add_flag("--resume", a->resume, "Run only the cases missing from --out");
  cmd->add_option("--shard", a->shard, "Run the slice I/N (cases whose index mod N is I)");
  cmd->callback([a, &run] { run = [a] { return run_regress(*a); }; });
}

}  // namespace snav::cli

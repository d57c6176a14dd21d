#include "snav/eval/bench_report.h"

#include <ompl/base/PlannerStatus.h>
#include <ompl/config.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "eval/box_plot.h"
#include "eval/statistics.h"

namespace snav::eval {

namespace {

std::vector<double> column(const std::vector<BenchRow>& rows, planner::Mode m,
                           double (*get)(const BenchRow&)) {
  std::vector<double> v;
  for (const BenchRow& r : rows)
    if (r.mode == m && r.success()) v.push_back(get(r));
  return v;
}

double samples_of(const BenchRow& r) { return static_cast<double>(r.samples); }
double length_of(const BenchRow& r) { return r.length; }
double ratio_of(const BenchRow& r) { return r.ratio(); }
double seconds_of(const BenchRow& r) { return r.seconds; }

std::string num(double v, const char* f = "%.6g") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

ompl::base::PlannerStatus::StatusType ompl_status(planner::PlanStatus s) {
  switch (s) {
    case planner::PlanStatus::Success:
      return ompl::base::PlannerStatus::EXACT_SOLUTION;
    case planner::PlanStatus::NoRoute:
      return ompl::base::PlannerStatus::ABORT;  // OMPL 1.5 has no INFEASIBLE
    case planner::PlanStatus::PlanFailed:
      return ompl::base::PlannerStatus::TIMEOUT;
  }
  return ompl::base::PlannerStatus::UNKNOWN;
}

// A number as the statistics script reads it: "inf" (no path yet) becomes NULL.
std::string real(double v) { return std::isfinite(v) ? num(v, "%.9g") : "inf"; }

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const std::size_t colon = line.find(':');
      if (colon != std::string::npos && colon + 2 <= line.size()) return line.substr(colon + 2);
    }
  return "unknown";
}

}  // namespace

BenchMachine this_machine() {
  BenchMachine m;
  char host[256] = {0};
  if (gethostname(host, sizeof host - 1) == 0 && host[0]) m.host = host;
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  char date[64] = {0};
  if (localtime_r(&now, &local) && std::strftime(date, sizeof date, "%F %T", &local)) m.start = date;
  m.cpu_model = cpu_model();
  m.cpu_cores = std::thread::hardware_concurrency();
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && page > 0) m.memory_mb = static_cast<long long>(pages) * page / (1024 * 1024);
  return m;
}

std::string ompl_benchmark_log(const std::vector<BenchRow>& rows, const BenchSettings& s,
                               const std::string& experiment, const BenchMachine& machine,
                               double total) {
  std::ostringstream out;
  // Debian's OMPL 1.5.2 defines OMPL_VERSION as "": the numeric parts are right.
  out << "OMPL version " << OMPL_MAJOR_VERSION << "." << OMPL_MINOR_VERSION << "."
      << OMPL_PATCH_VERSION << "\n";
  out << "Experiment " << experiment << "\n";
  out << "0 experiment properties\n";
  out << "Running on " << machine.host << "\n";
  out << "Starting at " << machine.start << "\n";
  out << "<<<|\nS-Nav benchmark: " << s.queries << " random queries, planner " << s.planner.planner
      << ", radius " << s.planner.robot_radius << " m";
  if (s.planner.iterations > 0) out << ", " << s.planner.iterations << " iterations per problem";
  out << "\n|>>>\n";
  // OMPL puts lscpu's output here; these are the lines of it that matter.
  out << "<<<|\nModel name: " << machine.cpu_model << "\nCPU(s): " << machine.cpu_cores
      << "\nMemory: " << machine.memory_mb << " MB\n|>>>\n";
  out << s.seed << " is the random seed\n";
  out << s.planner.time_budget << " seconds per run\n";
  // No run has a memory limit of its own: the machine's memory is the one bound.
  out << machine.memory_mb << " MB per run\n";
  out << s.queries << " runs per planner\n";
  out << total << " seconds spent to collect the data\n";
  out << "1 enum type\nstatus";
  for (int i = 0; i < ompl::base::PlannerStatus::TYPE_COUNT; ++i)
    out << '|'
        << ompl::base::PlannerStatus(static_cast<ompl::base::PlannerStatus::StatusType>(i))
               .asString();
  out << "\n" << s.modes.size() << " planners\n";
  for (planner::Mode m : s.modes) {
    out << "geometric_" << planner::to_string(m) << "\n";
    out << "2 common properties\n";
    out << "planner = " << s.planner.planner
        << "\nschedule = " << planner::to_string(s.planner.schedule) << "\n";
    out << "8 properties for each run\n";
    out << "optimum REAL\nratio to optimum REAL\nraw length REAL\nsamples INTEGER\nsolution length "
           "REAL\n"
           "solved BOOLEAN\nstatus ENUM\ntime REAL\n";
    std::size_t n = 0;
    for (const BenchRow& r : rows) n += r.mode == m;
    out << n << " runs\n";
    for (const BenchRow& r : rows) {
      if (r.mode != m) continue;
      out << (r.optimum ? num(*r.optimum, "%.9g") : "") << "; "
          << (r.success() && r.optimum ? num(r.ratio(), "%.9g") : "") << "; "
          << (r.success() ? num(r.raw_length, "%.9g") : "") << "; " << r.samples << "; "
          << (r.success() ? num(r.length, "%.9g") : "") << "; " << (r.success() ? 1 : 0) << "; "
          << static_cast<int>(ompl_status(r.status)) << "; " << num(r.seconds, "%.9g") << "; \n";
    }
    // As OMPL: the names sorted, each sample's values in that order, a line per run.
    out << "3 progress properties for each run\nbest cost REAL\niterations INTEGER\ntime REAL\n";
    out << n << " runs\n";
    for (const BenchRow& r : rows) {
      if (r.mode != m) continue;
      for (const geometric::ProgressSample& p : r.progress)
        out << real(p.best_cost) << "," << p.iterations << "," << real(p.seconds) << ",;";
      out << "\n";
    }
    out << ".\n";
  }
  return out.str();
}

nlohmann::json Quartiles::to_json() const {
  return {{"median", median}, {"q1", q1}, {"q3", q3}, {"p95", p95}, {"max", max}};
}

nlohmann::json ModeSummary::to_json() const {
  return {{"runs", runs},
          {"success_rate", success_rate},
          {"no_route", no_route},
          {"samples", samples.to_json()},
          {"length_m", length_m.to_json()},
          {"ratio_to_optimum", ratio_to_optimum.to_json()},
          {"seconds", seconds.to_json()}};
}

nlohmann::json bench_summary_json(const std::vector<ModeSummary>& modes) {
  nlohmann::json j = nlohmann::json::object();
  for (const ModeSummary& m : modes) j[planner::to_string(m.mode)] = m.to_json();
  return j;
}

std::vector<ModeSummary> bench_summary(const std::vector<BenchRow>& rows, const BenchSettings& s) {
  std::vector<ModeSummary> modes;
  for (planner::Mode m : s.modes) {
    std::size_t n = 0, ok = 0, no_route = 0;
    for (const BenchRow& r : rows)
      if (r.mode == m) {
        ++n;
        ok += r.success();
        no_route += r.status == planner::PlanStatus::NoRoute;
      }
    auto stats = [](const std::vector<double>& v) {
      return Quartiles{quantile(v, 0.5), quantile(v, 0.25), quantile(v, 0.75), quantile(v, 0.95),
                       quantile(v, 1.0)};
    };
    std::vector<double> all_samples;
    for (const BenchRow& r : rows)
      if (r.mode == m) all_samples.push_back(static_cast<double>(r.samples));
    modes.push_back({m, n, no_route, n ? double(ok) / n : 0.0, stats(all_samples),
                     stats(column(rows, m, length_of)), stats(column(rows, m, ratio_of)),
                     stats(column(rows, m, seconds_of))});
  }
  return modes;
}

std::string bench_figure_svg(const std::vector<BenchRow>& rows, const BenchSettings& s,
                             const std::string& title) {
  BoxPanel samples{"samples", {}, "%.0f"}, ratio{"path length / optimum", {}, "%.3f"};
  for (planner::Mode m : s.modes) {
    BoxSeries all{planner::to_string(m), {}}, solved{planner::to_string(m), {}};
    for (const BenchRow& r : rows) {
      if (r.mode != m) continue;
      all.values.push_back(samples_of(r));
      if (r.success() && r.optimum) solved.values.push_back(ratio_of(r));
    }
    samples.series.push_back(all);
    ratio.series.push_back(solved);
  }
  return box_plot_svg({samples, ratio}, title, 2);
}

}  // namespace snav::eval

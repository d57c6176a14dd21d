#include "eval/bench_report.h"

#include <ompl/base/PlannerStatus.h>
#include <ompl/config.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "eval/statistics.h"

namespace snav::eval {

namespace {

std::vector<double> column(const std::vector<BenchRow>& rows, snav::Mode m,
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

ompl::base::PlannerStatus::StatusType ompl_status(snav::PlanStatus s) {
  switch (s) {
    case snav::PlanStatus::Success:
      return ompl::base::PlannerStatus::EXACT_SOLUTION;
    case snav::PlanStatus::NoRoute:
      return ompl::base::PlannerStatus::ABORT;  // OMPL 1.5 has no INFEASIBLE
    case snav::PlanStatus::PlanFailed:
      return ompl::base::PlannerStatus::TIMEOUT;
  }
  return ompl::base::PlannerStatus::UNKNOWN;
}

}  // namespace

std::string ompl_benchmark_log(const std::vector<BenchRow>& rows, const BenchSettings& s,
                               const std::string& experiment, const std::string& host,
                               double total) {
  std::ostringstream out;
  out << "OMPL version " << OMPL_VERSION << "\n";
  out << "Experiment " << experiment << "\n";
  out << "Running on " << host << "\n";
  out << "Starting at 1970-01-01T00:00:00\n";  // no wall date: logs of one seed are byte-identical
  out << "<<<|\nS-Nav benchmark: " << s.queries << " random queries, planner " << s.planner.planner
      << ", radius " << s.planner.robot_radius << " m\n|>>>\n";
  out << s.seed << " is the random seed\n";
  out << s.planner.time_budget << " seconds per run\n";
  out << "4096 MB per run\n";
  out << s.queries << " runs per planner\n";
  out << total << " seconds spent to collect the data\n";
  out << "1 enum type\nstatus";
  for (int i = 0; i < ompl::base::PlannerStatus::TYPE_COUNT; ++i)
    out << '|'
        << ompl::base::PlannerStatus(static_cast<ompl::base::PlannerStatus::StatusType>(i))
               .asString();
  out << "\n" << s.modes.size() << " planners\n";
  for (snav::Mode m : s.modes) {
    out << "geometric_" << snav::to_string(m) << "\n";
    out << "2 common properties\n";
    out << "planner = " << s.planner.planner
        << "\nschedule = " << snav::to_string(s.planner.schedule) << "\n";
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
    out << ".\n";
  }
  return out.str();
}

nlohmann::json bench_summary(const std::vector<BenchRow>& rows, const BenchSettings& s) {
  nlohmann::json modes = nlohmann::json::object();
  for (snav::Mode m : s.modes) {
    std::size_t n = 0, ok = 0, no_route = 0;
    for (const BenchRow& r : rows)
      if (r.mode == m) {
        ++n;
        ok += r.success();
        no_route += r.status == snav::PlanStatus::NoRoute;
      }
    auto stats = [](const std::vector<double>& v) {
      return nlohmann::json{{"median", quantile(v, 0.5)},
                            {"q1", quantile(v, 0.25)},
                            {"q3", quantile(v, 0.75)},
                            {"p95", quantile(v, 0.95)},
                            {"max", quantile(v, 1.0)}};
    };
    std::vector<double> all_samples;
    for (const BenchRow& r : rows)
      if (r.mode == m) all_samples.push_back(static_cast<double>(r.samples));
    modes[snav::to_string(m)] = {{"runs", n},
                                 {"success_rate", n ? double(ok) / n : 0.0},
                                 {"no_route", no_route},
                                 {"samples", stats(all_samples)},
                                 {"length_m", stats(column(rows, m, length_of))},
                                 {"ratio_to_optimum", stats(column(rows, m, ratio_of))},
                                 {"seconds", stats(column(rows, m, seconds_of))}};
  }
  return modes;
}

std::string bench_figure_svg(const std::vector<BenchRow>& rows, const BenchSettings& s,
                             const std::string& title) {
  const double W = 900, H = 420, panel_w = 400, top = 50, bottom = 360;
  std::string svg =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(W) + "\" height=\"" + num(H) +
      "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"450\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" + title + "</text>\n";
  const char* colours[] = {"#d95f02", "#7570b3", "#1b9e77"};
  struct Panel {
    const char* label;
    double (*get)(const BenchRow&);
    bool all_runs;
  };
  const Panel panels[] = {{"samples", samples_of, true},
                          {"path length / optimum", ratio_of, false}};
  for (int pi = 0; pi < 2; ++pi) {
    const double x0 = 70 + pi * (panel_w + 60);
    std::vector<BoxStats> boxes;
    double lo = 1e300, hi = -1e300;
    for (snav::Mode m : s.modes) {
      std::vector<double> v;
      for (const BenchRow& r : rows)
        if (r.mode == m && (panels[pi].all_runs || (r.success() && r.optimum)))
          v.push_back(panels[pi].get(r));
      boxes.push_back(box_stats(v));
      if (!v.empty()) {
        lo = std::min(lo, boxes.back().lo_whisker);
        hi = std::max(hi, boxes.back().hi_whisker);
      }
    }
    if (lo > hi) lo = 0, hi = 1;
    const double pad = 0.05 * std::max(hi - lo, 1e-9);
    lo -= pad;
    hi += pad;
    auto y = [&](double v) { return bottom - (v - lo) / (hi - lo) * (bottom - top); };
    svg += "<rect x=\"" + num(x0) + "\" y=\"" + num(top) + "\" width=\"" + num(panel_w) +
           "\" height=\"" + num(bottom - top) + "\" fill=\"none\" stroke=\"#444\"/>\n";
    svg += "<text x=\"" + num(x0 + panel_w / 2) + "\" y=\"" + num(top - 8) +
           "\" text-anchor=\"middle\" font-size=\"13\">" + panels[pi].label + "</text>\n";
    for (int t = 0; t <= 4; ++t) {
      const double v = lo + (hi - lo) * t / 4.0;
      svg += "<line x1=\"" + num(x0 - 4) + "\" x2=\"" + num(x0 + panel_w) + "\" y1=\"" + num(y(v)) +
             "\" y2=\"" + num(y(v)) + "\" stroke=\"#ddd\"/>\n<text x=\"" + num(x0 - 6) + "\" y=\"" +
             num(y(v) + 4) + "\" text-anchor=\"end\" font-size=\"10\">" +
             num(v, pi == 0 ? "%.0f" : "%.3f") + "</text>\n";
    }
    const double slot = panel_w / s.modes.size();
    for (std::size_t k = 0; k < s.modes.size(); ++k) {
      const BoxStats& b = boxes[k];
      const double cx = x0 + slot * (k + 0.5), bw = slot * 0.4;
      const std::string c = colours[k % 3];
      if (b.n > 0) {
        svg += "<line x1=\"" + num(cx) + "\" x2=\"" + num(cx) + "\" y1=\"" + num(y(b.lo_whisker)) +
               "\" y2=\"" + num(y(b.hi_whisker)) + "\" stroke=\"" + c + "\"/>\n";
        svg += "<rect x=\"" + num(cx - bw / 2) + "\" y=\"" + num(y(b.q3)) + "\" width=\"" +
               num(bw) + "\" height=\"" + num(std::max(1.0, y(b.q1) - y(b.q3))) + "\" fill=\"" + c +
               "\" fill-opacity=\"0.35\" stroke=\"" + c + "\"/>\n";
        svg += "<line x1=\"" + num(cx - bw / 2) + "\" x2=\"" + num(cx + bw / 2) + "\" y1=\"" +
               num(y(b.median)) + "\" y2=\"" + num(y(b.median)) +
               "\" stroke=\"black\" stroke-width=\"2\"/>\n";
      }
      svg += "<text x=\"" + num(cx) + "\" y=\"" + num(bottom + 18) +
             "\" text-anchor=\"middle\" font-size=\"12\">" + snav::to_string(s.modes[k]) +
             "</text>\n<text x=\"" + num(cx) + "\" y=\"" + num(bottom + 32) +
             "\" text-anchor=\"middle\" font-size=\"10\" fill=\"#555\">n=" + std::to_string(b.n) +
             "</text>\n";
    }
  }
  return svg + "</svg>\n";
}

}  // namespace snav::eval

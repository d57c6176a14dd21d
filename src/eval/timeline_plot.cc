#include "snav/eval/timeline_plot.h"

#include <algorithm>
#include <cstdio>
#include <functional>

#include "snav/map/map_svg.h"

namespace snav::eval {
namespace {

using map::svg_number;

constexpr double kWidth = 640, kPanel = 150, kLeft = 56, kRight = 16, kTop = 34, kGap = 46;

std::string tick(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

/// One panel: the series `value` of the states against t, in [lo, hi], with a dashed
/// reference line at `ref`.
std::string panel(const sim::RunResult& run, double top, double t_end, double lo, double hi,
                  const std::function<double(const sim::StateSample&)>& value, double ref,
                  const std::string& label, const char* colour) {
  const double w = kWidth - kLeft - kRight;
  const auto x = [&](double t) { return kLeft + t / t_end * w; };
  const auto y = [&](double v) { return top + kPanel - (std::clamp(v, lo, hi) - lo) / (hi - lo) * kPanel; };
  std::string s = "<rect x=\"" + svg_number(kLeft) + "\" y=\"" + svg_number(top) + "\" width=\"" +
                  svg_number(w) + "\" height=\"" + svg_number(kPanel) +
                  "\" fill=\"none\" stroke=\"#444\"/>\n";
  s += "<text x=\"" + svg_number(kLeft) + "\" y=\"" + svg_number(top - 6) +
       "\" font-size=\"12\">" + map::xml_escape(label) + "</text>\n";
  for (int k = 0; k <= 4; ++k) {
    const double v = lo + (hi - lo) * k / 4.0;
    s += "<text x=\"" + svg_number(kLeft - 4) + "\" y=\"" + svg_number(y(v) + 4) +
         "\" font-size=\"10\" text-anchor=\"end\">" + tick(v) + "</text>\n";
  }
  s += "<line x1=\"" + svg_number(kLeft) + "\" x2=\"" + svg_number(kLeft + w) + "\" y1=\"" +
       svg_number(y(ref)) + "\" y2=\"" + svg_number(y(ref)) +
       "\" stroke=\"#888\" stroke-dasharray=\"4 3\"/>\n";
  for (const sim::ContactEvent& c : run.contact_events)
    s += "<line x1=\"" + svg_number(x(c.time)) + "\" x2=\"" + svg_number(x(c.time)) + "\" y1=\"" +
         svg_number(top) + "\" y2=\"" + svg_number(top + kPanel) +
         "\" stroke=\"#c62828\" stroke-width=\"1.5\"/>\n";
  if (!run.states.empty()) {
    s += "<polyline fill=\"none\" stroke=\"" + std::string(colour) + "\" stroke-width=\"1.5\" points=\"";
    // At most ~2 points per pixel column: a long run stays a small file.
    const std::size_t step = std::max<std::size_t>(1, run.states.size() / 1200);
    for (std::size_t k = 0; k < run.states.size(); k += step)
      s += svg_number(x(run.states[k].t)) + "," + svg_number(y(value(run.states[k]))) + " ";
    s += "\"/>\n";
  }
  return s;
}

}  // namespace

std::string timeline_svg(const sim::RunResult& run, const std::string& title) {
  double t_end = 1, v_lo = 0, v_hi = std::max(run.top_speed, 0.1), c_hi = 0.1, c_lo = 0;
  for (const sim::StateSample& s : run.states) {
    t_end = std::max(t_end, s.t);
    v_lo = std::min(v_lo, s.v);
    v_hi = std::max(v_hi, s.v);
    c_hi = std::max(c_hi, s.clearance);
    c_lo = std::min(c_lo, s.clearance);
  }
  // Clearance far from walls says little: the panel shows the first metre.
  c_hi = std::min(c_hi, 1.0);
  const double height = kTop + 2 * kPanel + kGap + 30;
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + svg_number(kWidth) +
                  "\" height=\"" + svg_number(height) + "\" viewBox=\"0 0 " + svg_number(kWidth) +
                  " " + svg_number(height) + "\" font-family=\"sans-serif\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text x=\"" + svg_number(kWidth / 2) + "\" y=\"16\" text-anchor=\"middle\" font-size=\"13\">" +
       map::xml_escape(title) + "</text>\n";
  s += panel(run, kTop, t_end, v_lo, v_hi, [](const sim::StateSample& x) { return x.v; },
             run.top_speed, "speed, m/s (dashed: top speed; red: contacts)", "#1f77b4");
  s += panel(run, kTop + kPanel + kGap, t_end, c_lo, c_hi,
             [](const sim::StateSample& x) { return x.clearance; }, 0.0,
             "clearance of the footprint to the map's walls, m (dashed: touching)", "#2ca02c");
  const double bottom = kTop + 2 * kPanel + kGap;
  for (int k = 0; k <= 4; ++k) {
    const double t = t_end * k / 4.0;
    s += "<text x=\"" + svg_number(kLeft + t / t_end * (kWidth - kLeft - kRight)) + "\" y=\"" +
         svg_number(bottom + 14) + "\" font-size=\"10\" text-anchor=\"middle\">" + tick(t) +
         "</text>\n";
  }
  s += "<text x=\"" + svg_number(kWidth / 2) + "\" y=\"" + svg_number(bottom + 28) +
       "\" text-anchor=\"middle\" font-size=\"11\">simulated time, s</text>\n</svg>\n";
  return s;
}

}  // namespace snav::eval

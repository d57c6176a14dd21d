#include "eval/box_plot.h"

#include <algorithm>
#include <cstdio>

#include "eval/statistics.h"
#include "snav/map/map_svg.h"

namespace snav::eval {
namespace {

std::string num(double v, const char* f = "%.6g") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string panel_svg(const BoxPanel& p, double x0, double top, double w, double h) {
  static const char* colours[] = {"#d95f02", "#7570b3", "#1b9e77", "#e7298a", "#66a61e"};
  const double bottom = top + h;
  std::vector<BoxStats> boxes;
  double lo = 1e300, hi = -1e300;
  for (const BoxSeries& s : p.series) {
    boxes.push_back(box_stats(s.values));
    if (!s.values.empty()) {
      lo = std::min(lo, boxes.back().lo_whisker);
      hi = std::max(hi, boxes.back().hi_whisker);
    }
  }
  if (lo > hi) lo = 0, hi = 1;
  const double pad = 0.05 * std::max(hi - lo, 1e-9);
  lo -= pad;
  hi += pad;
  auto y = [&](double v) { return bottom - (v - lo) / (hi - lo) * h; };
  std::string svg = "<rect x=\"" + num(x0) + "\" y=\"" + num(top) + "\" width=\"" + num(w) +
                    "\" height=\"" + num(h) + "\" fill=\"none\" stroke=\"#444\"/>\n";
  svg += "<text x=\"" + num(x0 + w / 2) + "\" y=\"" + num(top - 8) +
         "\" text-anchor=\"middle\" font-size=\"13\">" + map::xml_escape(p.title) + "</text>\n";
  for (int t = 0; t <= 4; ++t) {
    const double v = lo + (hi - lo) * t / 4.0;
    svg += "<line x1=\"" + num(x0 - 4) + "\" x2=\"" + num(x0 + w) + "\" y1=\"" + num(y(v)) +
           "\" y2=\"" + num(y(v)) + "\" stroke=\"#ddd\"/>\n<text x=\"" + num(x0 - 6) + "\" y=\"" +
           num(y(v) + 4) + "\" text-anchor=\"end\" font-size=\"10\">" +
           num(v, p.tick_format.c_str()) + "</text>\n";
  }
  const double slot = w / std::max<std::size_t>(1, p.series.size());
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const BoxStats& b = boxes[k];
    const double cx = x0 + slot * (k + 0.5), bw = slot * 0.4;
    const std::string c = colours[k % 5];
    if (b.n > 0) {
      svg += "<line x1=\"" + num(cx) + "\" x2=\"" + num(cx) + "\" y1=\"" + num(y(b.lo_whisker)) +
             "\" y2=\"" + num(y(b.hi_whisker)) + "\" stroke=\"" + c + "\"/>\n";
      svg += "<rect x=\"" + num(cx - bw / 2) + "\" y=\"" + num(y(b.q3)) + "\" width=\"" + num(bw) +
             "\" height=\"" + num(std::max(1.0, y(b.q1) - y(b.q3))) + "\" fill=\"" + c +
             "\" fill-opacity=\"0.35\" stroke=\"" + c + "\"/>\n";
      svg += "<line x1=\"" + num(cx - bw / 2) + "\" x2=\"" + num(cx + bw / 2) + "\" y1=\"" +
             num(y(b.median)) + "\" y2=\"" + num(y(b.median)) +
             "\" stroke=\"black\" stroke-width=\"2\"/>\n";
    }
    svg += "<text x=\"" + num(cx) + "\" y=\"" + num(bottom + 18) +
           "\" text-anchor=\"middle\" font-size=\"12\">" + map::xml_escape(p.series[k].label) +
           "</text>\n<text x=\"" + num(cx) + "\" y=\"" + num(bottom + 32) +
           "\" text-anchor=\"middle\" font-size=\"10\" fill=\"#555\">n=" + std::to_string(b.n) +
           "</text>\n";
  }
  return svg;
}

}  // namespace

std::string box_plot_svg(const std::vector<BoxPanel>& panels, const std::string& title,
                         int columns) {
  const double panel_w = 400, panel_h = 310, gap_x = 60, row_h = 400, left = 70, head = 50;
  columns = std::max(1, std::min<int>(columns, static_cast<int>(panels.size())));
  const int rows = static_cast<int>((panels.size() + columns - 1) / columns);
  const double W = left + columns * panel_w + (columns - 1) * gap_x + 30;
  const double H = head + rows * row_h - 30;
  std::string svg =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(W) + "\" height=\"" + num(H) +
      "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + num(W / 2) + "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" +
         map::xml_escape(title) + "</text>\n";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const double x0 = left + (i % columns) * (panel_w + gap_x);
    const double top = head + (i / columns) * row_h;
    svg += panel_svg(panels[i], x0, top, panel_w, panel_h);
  }
  return svg + "</svg>\n";
}

}  // namespace snav::eval

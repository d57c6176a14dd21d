// Box-plot figures as SVG (quartiles, median, Tukey whiskers), one panel per metric and one
// box per series: the benchmark figure and the regression report's plots.
#pragma once

#include <string>
#include <vector>

namespace snav::eval {

struct BoxSeries {
  std::string label;
  std::vector<double> values;
};

struct BoxPanel {
  std::string title;
  std::vector<BoxSeries> series;
  std::string tick_format = "%.3g";  // printf format of the axis labels
};

/// The panels side by side, `columns` per row, under `title`. An empty series draws its
/// label and n=0 without a box.
std::string box_plot_svg(const std::vector<BoxPanel>& panels, const std::string& title,
                         int columns = 2);

}  // namespace snav::eval

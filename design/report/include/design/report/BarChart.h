#pragma once
// Grouped bars: one group per category (a patch of the blade), one bar per series in it.
#include <string>
#include <vector>

namespace plowshare::design::report {

struct BarSeries {
  std::string label;
  std::vector<double> values;  // one per category; NaN: no bar
  std::string colour = "#1f77b4";
};

struct BarChart {
  std::string title, y_label;
  std::vector<std::string> categories;
  std::vector<BarSeries> series;
  double width_px = 520.0, height_px = 300.0;
};

std::string bar_chart_svg(const BarChart& chart);

}  // namespace plowshare::design::report

#pragma once
// Curves over one axis (a load over shaft angle, a torque over time), with marked positions.
#include <optional>
#include <string>
#include <vector>

#include "design/report/PlotFrame.h"

namespace plowshare::design::report {

struct LineSeries {
  std::string label;  // empty: not in the legend
  std::vector<double> x, y;
  std::string colour = "#1f77b4";
  double width_px = 1.0;
  double opacity = 1.0;
};

struct VerticalMarker {
  double x = 0.0;
  std::string label;
};

struct LineChart {
  std::string title, x_label, y_label;
  std::vector<LineSeries> series;
  std::vector<VerticalMarker> markers;
  std::optional<ValueRange> x_range;  // default: the data's
  std::optional<double> x_tick_step;  // default: round ticks of the range
  double width_px = 520.0, height_px = 300.0;
};

std::string line_chart_svg(const LineChart& chart);

}  // namespace plowshare::design::report

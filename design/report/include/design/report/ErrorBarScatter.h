#pragma once
// Designs as points of two objectives with their spread as error bars, the Pareto front joined.
#include <string>
#include <vector>

namespace plowshare::design::report {

struct ScatterPoint {
  std::string label;
  double x = 0.0, y = 0.0;
  double x_error = 0.0, y_error = 0.0;  // half-lengths of the bars (0: none)
  std::string colour = "#1f77b4";
  bool on_front = false;
};

struct ErrorBarScatter {
  std::string title, x_label, y_label;
  std::vector<ScatterPoint> points;
  double width_px = 520.0, height_px = 360.0;
};

std::string error_bar_scatter_svg(const ErrorBarScatter& chart);

}  // namespace plowshare::design::report

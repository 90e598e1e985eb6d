#include "design/report/BarChart.h"

#include <algorithm>
#include <cmath>

#include "design/report/Numbers.h"
#include "design/report/PlotFrame.h"

namespace plowshare::design::report {

std::string bar_chart_svg(const BarChart& c) {
  std::vector<std::vector<double>> values = {{0.0}};
  for (const auto& s : c.series) values.push_back(s.values);
  const ValueRange yr = finite_range(values);
  const double categories = double(std::max<std::size_t>(1, c.categories.size()));
  AxisTicks xt;
  xt.low = 0.0;
  xt.high = categories;
  const PlotFrame frame(c.width_px, c.height_px, xt, round_ticks(yr.low, yr.high, 6));
  SvgDocument svg(c.width_px, c.height_px, c.title);
  svg.text({frame.left(), 18.0}, c.title, "start", 13.0);
  frame.draw_axes(svg, "", c.y_label);
  const double group_px = (frame.right() - frame.left()) / categories;
  const double bar_px = 0.8 * group_px / double(std::max<std::size_t>(1, c.series.size()));
  const double zero_y = frame.at(0.0, 0.0).y;
  for (std::size_t k = 0; k < c.categories.size(); ++k) {
    const double group_left = frame.left() + double(k) * group_px + 0.1 * group_px;
    for (std::size_t s = 0; s < c.series.size(); ++s) {
      if (k >= c.series[s].values.size() || !std::isfinite(c.series[s].values[k])) continue;
      const double v = c.series[s].values[k];
      const double y = frame.at(0.0, v).y;
      svg.begin_group(c.categories[k] + ", " + c.series[s].label + ": " + significant(v));
      svg.rect(group_left + double(s) * bar_px, std::min(y, zero_y), bar_px * 0.92, std::max(std::fabs(zero_y - y), 0.5),
               c.series[s].colour);
      svg.end_group();
    }
    svg.text({group_left + 0.4 * group_px, frame.bottom() + 15.0}, c.categories[k], "middle", 10.0);
  }
  svg.line({frame.left(), zero_y}, {frame.right(), zero_y}, "#444");
  double legend_x = frame.left() + 6.0;
  for (const auto& s : c.series) {
    svg.rect(legend_x, frame.top() + 5.0, 10.0, 10.0, s.colour);
    svg.text({legend_x + 14.0, frame.top() + 14.0}, s.label, "start", 11.0);
    legend_x += 20.0 + 6.5 * double(s.label.size());
  }
  return svg.str();
}

}  // namespace plowshare::design::report

#include "design/report/LineChart.h"

#include <cmath>

namespace plowshare::design::report {

std::string line_chart_svg(const LineChart& c) {
  std::vector<std::vector<double>> xs, ys;
  for (const auto& s : c.series) xs.push_back(s.x), ys.push_back(s.y);
  const ValueRange xr = c.x_range.value_or(finite_range(xs));
  const ValueRange yr = finite_range(ys);
  AxisTicks xt = round_ticks(xr.low, xr.high, 7);
  if (c.x_range) xt.low = xr.low, xt.high = xr.high;  // a given range is kept as it is
  if (c.x_tick_step && *c.x_tick_step > 0.0) {
    xt.step = *c.x_tick_step;
    xt.values.clear();
    for (double v = std::ceil(xt.low / xt.step) * xt.step; v <= xt.high + 1e-9 * xt.step; v += xt.step) xt.values.push_back(v);
  }
  std::erase_if(xt.values, [&](double v) { return v < xt.low - 1e-9 * xt.step || v > xt.high + 1e-9 * xt.step; });
  const PlotFrame frame(c.width_px, c.height_px, xt, round_ticks(yr.low, yr.high, 6));
  SvgDocument svg(c.width_px, c.height_px, c.title);
  svg.text({frame.left(), 18.0}, c.title, "start", 13.0);
  frame.draw_axes(svg, c.x_label, c.y_label);
  for (const auto& m : c.markers) {
    const SvgPoint p = frame.at(m.x, 0.0);
    svg.line({p.x, frame.top()}, {p.x, frame.bottom()}, "#555", 1.0, "4 3");
    if (!m.label.empty()) svg.text({p.x + 3.0, frame.top() + 12.0}, m.label, "start", 10.0, 0.0, "#555");
  }
  for (const auto& s : c.series) {
    std::vector<SvgPoint> points;
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) {
        svg.polyline(points, s.colour, s.width_px, s.opacity);  // a gap, not a line through it
        points.clear();
        continue;
      }
      points.push_back(frame.at(s.x[k], s.y[k]));
    }
    svg.polyline(points, s.colour, s.width_px, s.opacity);
  }
  double legend_y = frame.top() + 14.0;
  for (const auto& s : c.series) {
    if (s.label.empty()) continue;
    svg.line({frame.right() - 120.0, legend_y - 4.0}, {frame.right() - 100.0, legend_y - 4.0}, s.colour, s.width_px);
    svg.text({frame.right() - 96.0, legend_y}, s.label, "start", 11.0);
    legend_y += 15.0;
  }
  return svg.str();
}

}  // namespace plowshare::design::report

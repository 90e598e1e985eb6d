#include "design/report/PlotFrame.h"

#include <algorithm>
#include <cmath>

#include "design/report/Numbers.h"

namespace plowshare::design::report {

AxisTicks round_ticks(double low, double high, int count) {
  if (!std::isfinite(low) || !std::isfinite(high)) low = 0.0, high = 1.0;
  if (low > high) std::swap(low, high);
  if (high - low <= 1e-12 * std::max(1.0, std::fabs(high))) {
    const double half = low == 0.0 ? 1.0 : 0.1 * std::fabs(low);
    low -= half;
    high += half;
  }
  const double raw = (high - low) / double(std::max(1, count - 1));
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  AxisTicks t;
  t.step = step;
  t.low = std::floor(low / step + 1e-9) * step;
  t.high = std::ceil(high / step - 1e-9) * step;
  for (double v = t.low; v <= t.high + 0.5 * step; v += step) t.values.push_back(std::fabs(v) < 1e-12 * step ? 0.0 : v);
  return t;
}

ValueRange finite_range(const std::vector<std::vector<double>>& lists) {
  ValueRange r{INFINITY, -INFINITY};
  for (const auto& list : lists)
    for (double v : list)
      if (std::isfinite(v)) r.low = std::min(r.low, v), r.high = std::max(r.high, v);
  if (!(r.low <= r.high)) return {0.0, 1.0};
  return r;
}

PlotFrame::PlotFrame(double width_px, double height_px, AxisTicks x, AxisTicks y)
    : width_px_(width_px), height_px_(height_px), x_(std::move(x)), y_(std::move(y)) {}

SvgPoint PlotFrame::at(double x, double y) const {
  const double fx = (x - x_.low) / (x_.high - x_.low);
  const double fy = (y - y_.low) / (y_.high - y_.low);
  return {left() + fx * (right() - left()), bottom() - fy * (bottom() - top())};
}

void PlotFrame::draw_axes(SvgDocument& svg, const std::string& x_label, const std::string& y_label) const {
  svg.rect(left(), top(), right() - left(), bottom() - top(), "#fbfbfb", "#999");
  for (double v : x_.values) {
    const SvgPoint p = at(v, y_.low);
    svg.line({p.x, top()}, {p.x, bottom()}, "#e4e4e4");
    svg.text({p.x, bottom() + 15.0}, tick_label(v, x_.step), "middle", 11.0);
  }
  for (double v : y_.values) {
    const SvgPoint p = at(x_.low, v);
    svg.line({left(), p.y}, {right(), p.y}, "#e4e4e4");
    svg.text({left() - 5.0, p.y + 4.0}, tick_label(v, y_.step), "end", 11.0);
  }
  svg.text({0.5 * (left() + right()), height_px_ - 8.0}, x_label, "middle", 12.0);
  svg.text({14.0, 0.5 * (top() + bottom())}, y_label, "middle", 12.0, -90.0);
}

}  // namespace plowshare::design::report

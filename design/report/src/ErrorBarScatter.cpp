#include "design/report/ErrorBarScatter.h"

#include <algorithm>
#include <cmath>

#include "design/report/Numbers.h"
#include "design/report/PlotFrame.h"

namespace plowshare::design::report {

std::string error_bar_scatter_svg(const ErrorBarScatter& c) {
  std::vector<double> xs, ys;
  for (const auto& p : c.points) {
    xs.insert(xs.end(), {p.x - std::fabs(p.x_error), p.x + std::fabs(p.x_error)});
    ys.insert(ys.end(), {p.y - std::fabs(p.y_error), p.y + std::fabs(p.y_error)});
  }
  ValueRange xr = finite_range({xs}), yr = finite_range({ys});
  // Room around the points for their labels.
  const double xpad = 0.08 * std::max(xr.high - xr.low, 1e-9 + 0.05 * std::fabs(xr.high));
  const double ypad = 0.08 * std::max(yr.high - yr.low, 1e-9 + 0.05 * std::fabs(yr.high));
  const PlotFrame frame(c.width_px, c.height_px, round_ticks(xr.low - xpad, xr.high + xpad, 6),
                        round_ticks(yr.low - ypad, yr.high + ypad, 6));
  SvgDocument svg(c.width_px, c.height_px, c.title);
  svg.text({frame.left(), 18.0}, c.title, "start", 13.0);
  frame.draw_axes(svg, c.x_label, c.y_label);

  std::vector<const ScatterPoint*> front;
  for (const auto& p : c.points)
    if (p.on_front && std::isfinite(p.x) && std::isfinite(p.y)) front.push_back(&p);
  std::sort(front.begin(), front.end(), [](const ScatterPoint* a, const ScatterPoint* b) { return a->x < b->x; });
  std::vector<SvgPoint> front_line;
  for (const auto* p : front) front_line.push_back(frame.at(p->x, p->y));
  svg.polyline(front_line, "#888", 1.5, 0.8);

  for (const auto& p : c.points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    const SvgPoint centre = frame.at(p.x, p.y);
    svg.begin_group(p.label + ": " + significant(p.x) + ", " + significant(p.y));
    if (p.x_error > 0.0)
      svg.line(frame.at(p.x - p.x_error, p.y), frame.at(p.x + p.x_error, p.y), p.colour, 1.2);
    if (p.y_error > 0.0)
      svg.line(frame.at(p.x, p.y - p.y_error), frame.at(p.x, p.y + p.y_error), p.colour, 1.2);
    svg.circle(centre, p.on_front ? 6.0 : 4.5, p.colour, p.on_front ? "#000" : "none");
    svg.text({centre.x + 8.0, centre.y - 7.0}, p.label, "start", 11.0);
    svg.end_group();
  }
  if (!front.empty())
    svg.text({frame.right() - 4.0, frame.bottom() - 6.0}, "outlined: Pareto front (rank 1)", "end", 10.0, 0.0, "#555");
  return svg.str();
}

}  // namespace plowshare::design::report

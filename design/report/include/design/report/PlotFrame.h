#pragma once
// The frame of a two-axis plot: data ranges rounded out to round ticks, the mapping from data
// to pixels, and the axes with their ticks, grid and labels.
#include <string>
#include <vector>

#include "design/report/SvgDocument.h"

namespace plowshare::design::report {

struct AxisTicks {
  double low = 0.0;   // the range, rounded out to whole steps
  double high = 1.0;
  double step = 1.0;
  std::vector<double> values;
};

// Round ticks (1, 2 or 5 times a power of ten) covering [low, high] with about `count` of them.
// A range of zero width is widened around its value; non-finite bounds give [0, 1].
AxisTicks round_ticks(double low, double high, int count = 6);

// The smallest and largest finite values of the lists; {0, 1} when there are none.
struct ValueRange {
  double low = 0.0;
  double high = 1.0;
};
ValueRange finite_range(const std::vector<std::vector<double>>& lists);

class PlotFrame {
 public:
  // The plot area is the picture less margins for the tick labels and axis titles.
  PlotFrame(double width_px, double height_px, AxisTicks x, AxisTicks y);

  double left() const { return 64.0; }
  double right() const { return width_px_ - 16.0; }
  double top() const { return 28.0; }
  double bottom() const { return height_px_ - 44.0; }
  SvgPoint at(double x, double y) const;

  void draw_axes(SvgDocument& svg, const std::string& x_label, const std::string& y_label) const;

 private:
  double width_px_, height_px_;
  AxisTicks x_, y_;
};

}  // namespace plowshare::design::report

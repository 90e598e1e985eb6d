#pragma once
// A load history cut into its revolutions and laid over the shaft angle, so that revolutions
// can be drawn on top of each other with their mean.
#include <vector>

namespace plowshare::design::report {

struct RevolutionWindow {
  double start_time_s = 0.0;
  double end_time_s = 0.0;
};

struct RevolutionCurves {
  struct Curve {
    std::vector<double> angle_deg;  // turned since the revolution's start, [0, 360]
    std::vector<double> value;
  };
  std::vector<Curve> revolutions;
  Curve mean;  // at the centres of equal angle bins, each revolution weighted alike
};

// time_s, shaft_angle_rad and value are one history (same length, times increasing; the angle
// grows with time). Each window is one revolution; one that the history does not cover whole
// is left out. Throws std::invalid_argument for lists of different lengths.
RevolutionCurves revolution_curves(const std::vector<double>& time_s, const std::vector<double>& shaft_angle_rad,
                                   const std::vector<double>& value, const std::vector<RevolutionWindow>& windows,
                                   int bins = 120);

}  // namespace plowshare::design::report

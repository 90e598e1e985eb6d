#pragma once
// The paper's plowshare metrics, defined once, from the load history of one plowshare in the
// single-plowshare cell. Definitions (docs/metrics.md says the same):
//
// - moment_nm: the drive moment the shaft must supply for this plowshare, i.e. minus the axial
//   component of the particles' torque on the plowshare mesh about the shaft axis.
// - lateral_force_n: the sideways push. Each wing pushes powder outward, away from the blade's
//   centre; the particles' reaction on the wing points inward. lateral = (axial force on the
//   left wing, +y positive) - (axial force on the right wing). A symmetric blade's net axial
//   force nearly cancels, so net_axial_force_n is reported beside it, never instead of it.
// - "at the bottom": the value interpolated at the instant the rod points straight down (the
//   paper's most loaded position).
// - revolutions are counted after the ramp, from one rod-up instant to the next, so each holds
//   one whole pass through the bed.
// - force_per_moment_at_bottom_1_m = lateral / moment at the same bottom instant;
//   force_per_moment_of_maxima_1_m = max lateral / max moment of the revolution. The paper's
//   Table 3 column matches neither exactly (387.3 / 89.7 = 4.32, not its 4.45).
// - moment_per_area_n_m = max moment / working-surface area; moment_per_width_n = max moment /
//   axial width.
#include <numbers>
#include <string>
#include <vector>

namespace plowshare::design {

// Shaft angle at which the rod points straight up (rod along +x at angle 0, turning towards -z;
// the bottom is half a turn later).
inline constexpr double kRodUpAngle_rad = 1.5 * std::numbers::pi;
// Turns since the rod-up instant at kRodUpAngle_rad: revolution k after it spans [k, k + 1).
inline double turns_since_rod_up(double angle_rad) {
  return (angle_rad - kRodUpAngle_rad) / (2.0 * std::numbers::pi);
}

struct LoadSample {
  double time_s = 0.0;
  double rod_angle_rad = 0.0;  // rod direction from +x, positive in the direction of motion
  double moment_nm = 0.0;      // drive moment (see above)
  double net_axial_force_n = 0.0;
  double left_wing_axial_force_n = 0.0;   // particles' force on the left wing patches, +y
  double right_wing_axial_force_n = 0.0;  // particles' force on the right wing patches, +y
};

struct RevolutionMetrics {
  int index = 0;
  double start_time_s = 0.0;
  double end_time_s = 0.0;
  double moment_max_nm = 0.0;
  double lateral_force_max_n = 0.0;
  double moment_at_bottom_nm = 0.0;
  double lateral_force_at_bottom_n = 0.0;
  double net_axial_force_at_bottom_n = 0.0;
  double force_per_moment_at_bottom_1_m = 0.0;
  double force_per_moment_of_maxima_1_m = 0.0;
  double moment_per_area_n_m = 0.0;
  double moment_per_width_n = 0.0;
};

struct MetricSpread {
  double mean = 0.0;
  double standard_deviation = 0.0;  // sample standard deviation over revolutions
  double min = 0.0;
  double max = 0.0;
  int count = 0;
};

struct PlowshareLoadSummary {
  std::vector<RevolutionMetrics> revolutions;
  MetricSpread moment_max_nm, lateral_force_max_n, moment_at_bottom_nm, lateral_force_at_bottom_n,
      net_axial_force_at_bottom_n, force_per_moment_at_bottom_1_m, force_per_moment_of_maxima_1_m,
      moment_per_area_n_m, moment_per_width_n;
  // The single largest values of the whole evaluated window, as the paper's tables report.
  double peak_moment_nm = 0.0;
  double peak_lateral_force_n = 0.0;
};

struct LoadMetricSettings {
  double ramp_end_time_s = 2.0;      // revolutions are counted from here on
  double working_area_m2 = 0.0;      // for moment per area
  double axial_width_m = 0.0;        // for moment per width
  double smoothing_window_s = 0.0;   // centred moving average before any maximum (0: raw)
  int max_revolutions = 0;           // the first this many complete revolutions (0: all)
};

// Throws std::invalid_argument for unsorted times or non-positive area/width. Revolutions
// that are not complete at the end of the history are left out.
PlowshareLoadSummary summarize_plowshare_loads(const std::vector<LoadSample>& history,
                                               const LoadMetricSettings& settings);

double lateral_force_n(const LoadSample& s);

}  // namespace plowshare::design

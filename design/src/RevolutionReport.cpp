#include "design/RevolutionReport.h"

#include <stdexcept>

#include "design/ShortNumber.h"

namespace plowshare::design {
namespace {

double mean_of_first(const std::vector<RevolutionMetrics>& revolutions, std::size_t n,
                     double RevolutionMetrics::*metric) {
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) sum += revolutions[k].*metric;
  return sum / double(n);
}

}  // namespace

void RevolutionReport::update(std::ostream& out, const std::vector<LoadSample>& history) {
  if (settings_.max_revolutions > 0 && reported_ >= std::size_t(settings_.max_revolutions)) return;
  PlowshareLoadSummary so_far;
  try {
    so_far = summarize_plowshare_loads(history, settings_);
  } catch (const std::invalid_argument&) {
    return;  // the summary at the run's end reports the same error, with the design named
  }
  for (; reported_ < so_far.revolutions.size(); ++reported_) {
    const RevolutionMetrics& r = so_far.revolutions[reported_];
    // With a smoothing window, the last samples of a revolution are final only once the history
    // reaches half a window past its end: shown then, the figures are those of the summary at
    // the run's end.
    if (history.back().time_s < r.end_time_s + 0.5 * settings_.smoothing_window_s) break;
    out << "    " << design_ << ": revolution " << r.index + 1;
    if (settings_.max_revolutions > 0) out << " of " << settings_.max_revolutions;
    out << " (t " << short_number(r.start_time_s, "%.3f") << "-" << short_number(r.end_time_s, "%.3f")
        << " s): moment max " << short_number(r.moment_max_nm) << " N m, at bottom "
        << short_number(r.moment_at_bottom_nm) << " N m; lateral force max " << short_number(r.lateral_force_max_n)
        << " N, at bottom " << short_number(r.lateral_force_at_bottom_n) << " N; force/moment at bottom "
        << short_number(r.force_per_moment_at_bottom_1_m) << " 1/m";
    const std::size_t n = reported_ + 1;
    if (n > 1) {
      out << "; means of " << n << ": moment max "
          << short_number(mean_of_first(so_far.revolutions, n, &RevolutionMetrics::moment_max_nm))
          << " N m, lateral force at bottom "
          << short_number(mean_of_first(so_far.revolutions, n, &RevolutionMetrics::lateral_force_at_bottom_n))
          << " N";
    }
    out << '\n' << std::flush;
  }
}

}  // namespace plowshare::design

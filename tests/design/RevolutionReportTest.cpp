// The revolutions a run reports while it goes: each once, once it is complete, with the
// values of the metric definitions and the means so far.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "../support/SyntheticLoadHistory.h"
#include "design/RevolutionReport.h"

using namespace plowshare::design;
using plowshare::test::load_history;
using plowshare::test::turn_of;
using plowshare::test::unit_blade_settings;

namespace {
double growing_peak(int turn) { return 60.0 + 10.0 * turn; }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string formatted(const char* format, double v) {
  char b[96];
  std::snprintf(b, sizeof b, format, v);
  return b;
}
}  // namespace

TEST(RevolutionReport, EachRevolutionOnceAsItCompletesWithTheMeansSoFar) {
  // Four complete revolutions after the ramp (moment peaks 60 + 10 n), three of them
  // evaluated; each wing pushes 100 (1 + n / 2) N outward at the bottom, so that the lateral
  // force at the bottom is 200 + 100 n N.
  auto h = load_history(2.0 + 4.8 / 3.0, 1e-4, 0.0, growing_peak, 100.0, -100.0);
  for (auto& s : h) {
    s.left_wing_axial_force_n *= 1.0 + 0.5 * turn_of(s.rod_angle_rad);
    s.right_wing_axial_force_n *= 1.0 + 0.5 * turn_of(s.rod_angle_rad);
  }
  LoadMetricSettings s = unit_blade_settings();
  s.max_revolutions = 3;
  const PlowshareLoadSummary full = summarize_plowshare_loads(h, s);
  ASSERT_EQ(full.revolutions.size(), 3u);

  // The history grows as a run's does, and is reported every 100 samples (10 ms).
  RevolutionReport report("v2", s);
  std::ostringstream out;
  std::vector<LoadSample> so_far;
  for (std::size_t end = 1; end <= h.size(); end += 100) {
    so_far.assign(h.begin(), h.begin() + std::ptrdiff_t(end));
    const std::size_t before = report.revolutions_reported();
    report.update(out, so_far);
    for (std::size_t k = before; k < report.revolutions_reported(); ++k) {
      EXPECT_GE(so_far.back().time_s, full.revolutions[k].end_time_s) << "revolution " << k << " shown early";
      EXPECT_LT(so_far.back().time_s, full.revolutions[k].end_time_s + 0.0105) << "revolution " << k << " shown late";
    }
  }
  EXPECT_EQ(report.revolutions_reported(), 3u);

  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 3u) << out.str();
  const int first_turn = int(std::lround((full.revolutions[0].moment_max_nm - 60.0) / 10.0));
  ASSERT_GE(first_turn, 0);
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string& line = lines[k];
    const int n = first_turn + int(k);
    const double moment = 60.0 + 10.0 * n, lateral = 200.0 + 100.0 * n;
    EXPECT_EQ(line.rfind("    v2: revolution " + std::to_string(k + 1) + " of 3 (t ", 0), 0u) << line;
    EXPECT_NE(line.find(formatted("moment max %.3g N m, at bottom ", moment)), std::string::npos) << line;
    EXPECT_NE(line.find(formatted("N m; lateral force max %.3g N, ", lateral)), std::string::npos) << line;
    EXPECT_NE(line.find(formatted("at bottom %.3g N; ", lateral)), std::string::npos) << line;
    EXPECT_NE(line.find(formatted("force/moment at bottom %.3g 1/m", lateral / moment)), std::string::npos)
        << line;
  }
  EXPECT_EQ(lines[0].find("means of"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find(formatted("means of 2: moment max %.3g N m", 60.0 + 10.0 * (first_turn + 0.5))),
            std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find(formatted("lateral force at bottom %.3g N", 200.0 + 100.0 * (first_turn + 0.5))),
            std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find(formatted("means of 3: moment max %.3g N m", 60.0 + 10.0 * (first_turn + 1))),
            std::string::npos) << lines[2];
  EXPECT_NE(lines[2].find(formatted("lateral force at bottom %.3g N", 200.0 + 100.0 * (first_turn + 1))),
            std::string::npos) << lines[2];

  // A run continued in a new process: its report shows the revolutions done before at once.
  RevolutionReport continued("v2", s);
  std::ostringstream again;
  continued.update(again, h);
  EXPECT_EQ(again.str(), out.str());
}

TEST(RevolutionReport, NothingForAHistoryThatCannotBeSummarized) {
  LoadMetricSettings s;  // no area or width
  RevolutionReport report("v2", s);
  std::ostringstream out;
  report.update(out, load_history(3.0, 1e-4, 0.0, growing_peak, 100.0, -100.0));
  EXPECT_TRUE(out.str().empty());
  EXPECT_EQ(report.revolutions_reported(), 0u);
}

TEST(RevolutionReport, WithSmoothingARevolutionWaitsForHalfAWindowPastItsEnd) {
  const auto h = load_history(2.0 + 2.4 / 3.0, 1e-4, 0.0, growing_peak, 100.0, -100.0);
  LoadMetricSettings s = unit_blade_settings();
  s.smoothing_window_s = 0.02;
  const PlowshareLoadSummary full = summarize_plowshare_loads(h, s);
  ASSERT_GE(full.revolutions.size(), 1u);
  const double end = full.revolutions[0].end_time_s;
  RevolutionReport report("v2", s);
  std::ostringstream out;
  std::vector<LoadSample> so_far;
  for (const LoadSample& sample : h) {
    so_far.push_back(sample);
    if (sample.time_s > end + 0.012) break;
    const std::size_t before = report.revolutions_reported();
    if (so_far.size() % 20 == 0) report.update(out, so_far);
    if (report.revolutions_reported() > before) {
      EXPECT_GE(sample.time_s, end + 0.01) << "shown before its last samples were final";
    }
  }
  EXPECT_EQ(report.revolutions_reported(), 1u);
  // Shown then, its line is that of the summary of the whole history.
  RevolutionReport whole("v2", s);
  std::ostringstream all;
  whole.update(all, h);
  EXPECT_EQ(lines_of(all.str()).at(0), lines_of(out.str()).at(0));
}

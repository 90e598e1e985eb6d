// Round ticks and the mapping of data to pixels.
#include <gtest/gtest.h>

#include <cmath>

#include "design/report/PlotFrame.h"

using namespace plowshare::design::report;

TEST(ReportPlotFrame, TicksAreRoundAndCoverTheRange) {
  const AxisTicks t = round_ticks(3.0, 97.0, 6);
  EXPECT_DOUBLE_EQ(t.step, 20.0);
  EXPECT_DOUBLE_EQ(t.low, 0.0);
  EXPECT_DOUBLE_EQ(t.high, 100.0);
  ASSERT_EQ(t.values.size(), 6u);
  EXPECT_DOUBLE_EQ(t.values[3], 60.0);

  const AxisTicks small = round_ticks(1.41, 1.57, 5);
  EXPECT_NEAR(small.step, 0.05, 1e-12);
  EXPECT_NEAR(small.low, 1.40, 1e-12);
  EXPECT_NEAR(small.high, 1.60, 1e-12);
}

TEST(ReportPlotFrame, ADegenerateOrNonFiniteRangeStillHasTicks) {
  const AxisTicks flat = round_ticks(5.0, 5.0);
  EXPECT_LT(flat.low, 5.0);
  EXPECT_GT(flat.high, 5.0);
  const AxisTicks none = round_ticks(NAN, INFINITY);
  EXPECT_DOUBLE_EQ(none.low, 0.0);
  EXPECT_DOUBLE_EQ(none.high, 1.0);
  const ValueRange r = finite_range({{NAN, 2.0, -1.0}, {INFINITY}});
  EXPECT_DOUBLE_EQ(r.low, -1.0);
  EXPECT_DOUBLE_EQ(r.high, 2.0);
}

TEST(ReportPlotFrame, DataMapsOntoThePlotAreaWithYUp) {
  const PlotFrame f(500.0, 300.0, round_ticks(0.0, 10.0), round_ticks(0.0, 100.0));
  EXPECT_DOUBLE_EQ(f.at(0.0, 0.0).x, f.left());
  EXPECT_DOUBLE_EQ(f.at(0.0, 0.0).y, f.bottom());
  EXPECT_DOUBLE_EQ(f.at(10.0, 100.0).x, f.right());
  EXPECT_DOUBLE_EQ(f.at(10.0, 100.0).y, f.top());
  EXPECT_NEAR(f.at(5.0, 50.0).x, 0.5 * (f.left() + f.right()), 1e-9);
}

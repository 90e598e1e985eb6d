// Numbers as the report and ranking.md print them: three significant digits, a spread to the
// mean's last digit.
#include <gtest/gtest.h>

#include <cmath>

#include "design/report/Numbers.h"

using namespace plowshare::design::report;

TEST(ReportNumbers, ThreeSignificantDigits) {
  EXPECT_EQ(significant(180.283), "180");
  EXPECT_EQ(significant(1.4812), "1.48");
  EXPECT_EQ(significant(0.031249), "0.0312");
  EXPECT_EQ(significant(4888.4), "4888");  // no exponent for four integer digits
  EXPECT_EQ(significant(99.96), "100");     // the rounding's carry adds no decimal
  EXPECT_EQ(significant(-0.0004), "-4.00e-04");
  EXPECT_EQ(significant(-0.00001 + 0.00001), "0");
  EXPECT_EQ(significant(NAN), "-");
}

TEST(ReportNumbers, TheSpreadEndsAtTheMeansLastDigit) {
  const char* pm = " \u00b1 ";
  EXPECT_EQ(mean_and_spread(180.283, 5.37565, 3), std::string("180") + pm + "5");
  EXPECT_EQ(mean_and_spread(1.4812, 0.0312, 4), std::string("1.48") + pm + "0.03");
  EXPECT_EQ(mean_and_spread(89.7, 8.97, 3), std::string("89.7") + pm + "9.0");
  // A spread finer than the mean's third digit shows its own first digit (at most two more).
  EXPECT_EQ(mean_and_spread(160.0, 0.04, 4), std::string("160.00") + pm + "0.04");
  EXPECT_EQ(mean_and_spread(160.0, 1e-9, 4), std::string("160.00") + pm + "0.00");
  // One revolution has no spread.
  EXPECT_EQ(mean_and_spread(160.0, 0.0, 1), "160");
  EXPECT_EQ(mean_and_spread(160.0, NAN, 3), "160");
}

TEST(ReportNumbers, TickLabelsTakeTheStepsDecimals) {
  EXPECT_EQ(tick_label(90.0, 90.0), "90");
  EXPECT_EQ(tick_label(0.5, 0.25), "0.50");
  EXPECT_EQ(tick_label(40.0, 10.0), "40");
  EXPECT_EQ(tick_label(-0.0, 0.1), "0.0");
}

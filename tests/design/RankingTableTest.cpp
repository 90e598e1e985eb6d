#include <gtest/gtest.h>

#include "design/RankingTable.h"
#include "design/StudyFile.h"

using namespace plowshare::design;

namespace {
MetricSpread spread(double mean, double sd = 0.0) {
  MetricSpread s;
  s.mean = mean;
  s.standard_deviation = sd;
  s.count = 3;
  return s;
}

DesignResult result(const std::string& name, double moment, double lateral, double area) {
  DesignResult r;
  r.name = name;
  r.parameters = {{"sweep_angle_deg", "35"}};
  r.working_area_m2 = area;
  r.axial_width_m = 0.25;
  r.loads.moment_max_nm = spread(moment, 0.1 * moment);
  r.loads.lateral_force_at_bottom_n = spread(lateral);
  r.loads.lateral_force_max_n = spread(lateral);
  r.loads.moment_at_bottom_nm = spread(moment);
  r.loads.net_axial_force_at_bottom_n = spread(1.0);
  r.loads.force_per_moment_at_bottom_1_m = spread(lateral / moment);
  r.loads.force_per_moment_of_maxima_1_m = spread(lateral / moment);
  r.loads.moment_per_area_n_m = spread(moment / area);
  r.loads.moment_per_width_n = spread(moment / 0.25);
  r.loads.revolutions.resize(3);
  r.loads.peak_moment_nm = 1.1 * moment;
  return r;
}
}  // namespace

TEST(RankingTable, ParetoThenSortThenPromotion) {
  // The paper's Table 3 as synthetic results.
  const std::vector<DesignResult> results = {result("original", 89.7, 387.3, 0.01748),
                                             result("variant1", 103.6, 450.9, 0.02247),
                                             result("variant2", 94.9, 458.2, 0.02475)};
  const std::vector<Objective> goals = {{"lateral_force_at_bottom_n", Goal::maximize},
                                        {"moment_max_nm", Goal::minimize}};
  const auto ranked = rank_designs(results, goals, "force_per_moment_at_bottom_1_m", 1,
                                   "force_per_moment_at_bottom_1_m");
  ASSERT_EQ(ranked.size(), 3u);
  // variant1 is dominated by variant2 (less lateral force, more moment); original and variant2
  // share the front, variant2 first by force per moment.
  EXPECT_EQ(results[ranked[0].result].name, "variant2");
  EXPECT_EQ(ranked[0].pareto_rank, 1);
  EXPECT_TRUE(ranked[0].promoted);
  EXPECT_EQ(results[ranked[1].result].name, "original");
  EXPECT_EQ(ranked[1].pareto_rank, 1);
  EXPECT_FALSE(ranked[1].promoted);
  EXPECT_EQ(results[ranked[2].result].name, "variant1");
  EXPECT_EQ(ranked[2].pareto_rank, 2);

  const std::string csv = ranking_csv(results, ranked);
  EXPECT_EQ(csv.substr(0, csv.find(',')), "design");
  EXPECT_NE(csv.find("variant2,1,yes,35,0.02475"), std::string::npos) << csv;
  EXPECT_NE(csv.find("moment_max_nm_std"), std::string::npos);
  const std::string md = ranking_markdown(results, ranked, goals, "quick");
  EXPECT_NE(md.find("| 1 | variant2 | yes |"), std::string::npos) << md;
  // Three significant digits, the spread to the mean's last digit.
  EXPECT_NE(md.find("89.7 \u00b1 9.0"), std::string::npos) << md;
  EXPECT_EQ(md.find("Force on each patch"), std::string::npos) << "no patch loads, no table";
}

TEST(RankingTable, PatchTableFollowsTheRankingAndMarksMissingPatches) {
  std::vector<DesignResult> results = {result("original", 89.7, 387.3, 0.01748),
                                       result("variant2", 94.9, 458.2, 0.02475)};
  results[0].patch_loads = {{"left_face", 42.94, 130.0}, {"right_face", -42.3, 128.0}};
  results[1].patch_loads = {{"lobe_left", 0.66, 1.1}, {"left_face", 43.9, 132.24}, {"a|b", -0.04, 0.5}};
  const std::vector<Objective> goals = {{"lateral_force_at_bottom_n", Goal::maximize}};
  const auto ranked = rank_designs(results, goals, "lateral_force_at_bottom_n", 0,
                                   "lateral_force_at_bottom_n");
  const std::string md = ranking_markdown(results, ranked, goals, "patches");
  // Columns in the study's order of designs (original's labels first), each label once, a
  // separator in a label escaped; rows in ranking order (variant2 first); a tiny negative
  // value is no "-0.0".
  EXPECT_NE(md.find("| design | left_face | right_face | lobe_left | a\\|b |"), std::string::npos) << md;
  const auto v2 = md.find("| variant2 | 43.9 / 132.2 | - | 0.7 / 1.1 | 0.0 / 0.5 |");
  const auto orig = md.find("| original | 42.9 / 130.0 | -42.3 / 128.0 | - | - |");
  ASSERT_NE(v2, std::string::npos) << md;
  ASSERT_NE(orig, std::string::npos) << md;
  EXPECT_LT(v2, orig) << md;
}

TEST(RankingTable, EveryRankableMetricHasAValueOrAClearRefusal) {
  DesignResult r = result("x", 100.0, 400.0, 0.02);
  for (const auto& name : rankable_metric_names()) {
    if (name.rfind("axial_", 0) == 0) {
      EXPECT_THROW(metric_value(r, name), std::invalid_argument) << name;  // not measured
    } else {
      EXPECT_NO_THROW(metric_value(r, name)) << name;
    }
  }
  r.axial_dispersion_m2_s = 2e-4;
  EXPECT_DOUBLE_EQ(metric_value(r, "axial_dispersion_m2_s"), 2e-4);
  EXPECT_THROW(metric_value(r, "torque"), std::invalid_argument);
}

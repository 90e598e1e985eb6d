#include <gtest/gtest.h>

#include "design/ParetoRanking.h"

using namespace plowshare::design;

TEST(ParetoRanking, PaperLikeTradeOff) {
  // (lateral force, moment): more lateral is better, less moment is better.
  const std::vector<Objective> goals = {{"lateral_force_n", Goal::maximize},
                                        {"moment_nm", Goal::minimize}};
  const std::vector<std::vector<double>> designs = {
      {450.9, 103.6},  // A: dominated by B
      {458.2, 94.9},   // B: front
      {387.3, 89.7},   // C: front (cheapest)
      {380.0, 100.0},  // D: dominated by B and C
  };
  EXPECT_EQ(pareto_ranks(designs, goals), (std::vector<int>{2, 1, 1, 2}));
}

TEST(ParetoRanking, ChainsGiveSuccessiveFrontsAndTiesShareARank) {
  const std::vector<Objective> goals = {{"x", Goal::maximize}, {"y", Goal::maximize}};
  EXPECT_EQ(pareto_ranks({{3, 3}, {2, 2}, {1, 1}, {2, 2}}, goals),
            (std::vector<int>{1, 2, 3, 2}));
  EXPECT_THROW(pareto_ranks({{1.0}}, goals), std::invalid_argument);
}

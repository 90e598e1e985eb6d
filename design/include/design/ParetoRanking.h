#pragma once
// The paper's trade-off as a ranking: a design is better when it moves more powder sideways
// and costs less moment. Non-dominated sorting gives every design a Pareto rank (1 = on the
// front); no single weighted score hides the trade-off.
#include <string>
#include <vector>

namespace plowshare::design {

enum class Goal { maximize, minimize };

struct Objective {
  std::string metric;  // name, for the report
  Goal goal = Goal::maximize;
};

// values[d][k]: design d's value of objective k. Returns the Pareto rank of each design:
// rank 1 is not dominated by any design, rank 2 only by rank-1 designs, and so on. A design
// dominates another when it is at least as good in every objective and better in one.
std::vector<int> pareto_ranks(const std::vector<std::vector<double>>& values,
                              const std::vector<Objective>& objectives);

}  // namespace plowshare::design

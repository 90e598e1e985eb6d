#include "design/ParetoRanking.h"

#include <stdexcept>

namespace plowshare::design {
namespace {

bool dominates(const std::vector<double>& a, const std::vector<double>& b,
               const std::vector<Objective>& objectives) {
  bool strictly = false;
  for (std::size_t k = 0; k < objectives.size(); ++k) {
    const double better = objectives[k].goal == Goal::maximize ? a[k] - b[k] : b[k] - a[k];
    if (better < 0.0) return false;
    if (better > 0.0) strictly = true;
  }
  return strictly;
}

}  // namespace

std::vector<int> pareto_ranks(const std::vector<std::vector<double>>& values,
                              const std::vector<Objective>& objectives) {
  for (const auto& v : values) {
    if (v.size() != objectives.size()) {
      throw std::invalid_argument("pareto_ranks: every design needs one value per objective");
    }
  }
  std::vector<int> rank(values.size(), 0);
  std::size_t ranked = 0;
  for (int level = 1; ranked < values.size(); ++level) {
    std::vector<std::size_t> front;
    for (std::size_t d = 0; d < values.size(); ++d) {
      if (rank[d] != 0) continue;
      bool dominated = false;
      for (std::size_t e = 0; e < values.size() && !dominated; ++e) {
        // Only designs not yet ranked compete for this front.
        if (e != d && rank[e] == 0 && dominates(values[e], values[d], objectives)) {
          dominated = true;
        }
      }
      if (!dominated) front.push_back(d);
    }
    for (auto d : front) rank[d] = level;
    ranked += front.size();
  }
  return rank;
}

}  // namespace plowshare::design

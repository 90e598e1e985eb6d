#pragma once
// From per-design results to the study's ranking: Pareto ranks over the study's objectives,
// order within a rank by the sort metric, the promoted winners, and the ranking.csv /
// ranking.md texts (one row per design: its parameters, area, width, every metric as mean and
// spread over revolutions, Pareto rank, promoted or not; ranking.md also says which patches
// carry the load, so that a design's lateral force can be traced to its parts).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "design/ParetoRanking.h"
#include "design/PlowshareLoadMetrics.h"

namespace plowshare::design {

// The mean force of the particles on one patch label of the blade over the averaged
// revolutions, from the force map (blade frame: y along the shaft).
struct PatchLoad {
  std::string patch;
  double axial_n = 0.0;
  double magnitude_n = 0.0;
};

struct DesignResult {
  std::string name;
  std::vector<std::pair<std::string, std::string>> parameters;  // shown in the table
  double working_area_m2 = 0.0;
  double axial_width_m = 0.0;
  PlowshareLoadSummary loads;
  std::optional<double> axial_displacement_per_pass_m;
  std::optional<double> axial_dispersion_m2_s;
  // In the mesh's label order; an imported mesh without labels has one, "unlabelled".
  std::vector<PatchLoad> patch_loads;
};

struct RankedDesign {
  std::size_t result = 0;  // index into the results
  int pareto_rank = 0;
  bool promoted = false;
};

// The mean over revolutions of a rankable metric (names: rankable_metric_names()). Throws
// std::invalid_argument for an unknown name or a metric the result does not have.
double metric_value(const DesignResult& r, const std::string& metric);

// Sorted by Pareto rank, then by sort_by (larger first when it is a maximized objective or
// not an objective at all; smaller first when minimized). The promotion picks the `count`
// best by `criterion` among the rank-1 designs first, then the next ranks.
std::vector<RankedDesign> rank_designs(const std::vector<DesignResult>& results,
                                       const std::vector<Objective>& objectives,
                                       const std::string& sort_by, int promote_count,
                                       const std::string& promote_criterion);

std::string ranking_csv(const std::vector<DesignResult>& results, const std::vector<RankedDesign>& ranked);
std::string ranking_markdown(const std::vector<DesignResult>& results,
                             const std::vector<RankedDesign>& ranked,
                             const std::vector<Objective>& objectives, const std::string& title);

}  // namespace plowshare::design

#include "design/RankingTable.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "design/report/Numbers.h"

namespace plowshare::design {
namespace {

struct MetricColumn {
  const char* name;
  MetricSpread PlowshareLoadSummary::*spread;
};

const std::vector<MetricColumn>& load_columns() {
  static const std::vector<MetricColumn> columns = {
      {"moment_max_nm", &PlowshareLoadSummary::moment_max_nm},
      {"lateral_force_max_n", &PlowshareLoadSummary::lateral_force_max_n},
      {"moment_at_bottom_nm", &PlowshareLoadSummary::moment_at_bottom_nm},
      {"lateral_force_at_bottom_n", &PlowshareLoadSummary::lateral_force_at_bottom_n},
      {"net_axial_force_at_bottom_n", &PlowshareLoadSummary::net_axial_force_at_bottom_n},
      {"force_per_moment_at_bottom_1_m", &PlowshareLoadSummary::force_per_moment_at_bottom_1_m},
      {"force_per_moment_of_maxima_1_m", &PlowshareLoadSummary::force_per_moment_of_maxima_1_m},
      {"moment_per_area_n_m", &PlowshareLoadSummary::moment_per_area_n_m},
      {"moment_per_width_n", &PlowshareLoadSummary::moment_per_width_n},
  };
  return columns;
}

std::string number(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

// CSV fields with commas or quotes are quoted.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string one_decimal(double v) {
  if (std::fabs(v) < 0.05) v = 0.0;  // no "-0.0"
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << v;
  return s.str();
}

// A label read from a mesh file may hold the table's separator.
std::string table_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

// Rows in ranking order; one column per patch label in the order of the study's designs, so
// that the columns stay put when noise swaps two designs' ranks.
std::string patch_load_markdown(const std::vector<DesignResult>& results,
                                const std::vector<RankedDesign>& ranked) {
  std::vector<std::string> patches;
  for (const auto& r : results)
    for (const auto& p : r.patch_loads)
      if (std::find(patches.begin(), patches.end(), p.patch) == patches.end()) patches.push_back(p.patch);
  if (patches.empty()) return "";
  std::ostringstream out;
  out << "\n## Force on each patch\n\n"
         "Mean force of the particles on each patch over the averaged revolutions, from the "
         "force map in the blade's frame: its axial component (along the shaft; the left wing lies "
         "towards -y, so a left patch that pushes powder outward reads +, a right one -) / its "
         "magnitude, in N. A design without a patch shows a dash.\n\n| design |";
  for (const auto& p : patches) out << ' ' << table_cell(p) << " |";
  out << "\n|---|";
  for (std::size_t k = 0; k < patches.size(); ++k) out << "---|";
  out << '\n';
  for (const auto& rd : ranked) {
    const DesignResult& r = results[rd.result];
    out << "| " << table_cell(r.name) << " |";
    for (const auto& name : patches) {
      const auto it = std::find_if(r.patch_loads.begin(), r.patch_loads.end(),
                                   [&](const PatchLoad& p) { return p.patch == name; });
      if (it == r.patch_loads.end())
        out << " - |";
      else
        out << ' ' << one_decimal(it->axial_n) << " / " << one_decimal(it->magnitude_n) << " |";
    }
    out << '\n';
  }
  return out.str();
}

}  // namespace

double metric_value(const DesignResult& r, const std::string& metric) {
  for (const auto& c : load_columns()) {
    if (metric == c.name) {
      const MetricSpread& s = r.loads.*(c.spread);
      if (s.count == 0) throw std::invalid_argument("design " + r.name + " has no complete revolution for " + metric);
      return s.mean;
    }
  }
  if (metric == "axial_displacement_per_pass_m" || metric == "axial_dispersion_m2_s") {
    const auto& v = metric == "axial_displacement_per_pass_m" ? r.axial_displacement_per_pass_m : r.axial_dispersion_m2_s;
    if (!v) throw std::invalid_argument("design " + r.name + " has no " + metric);
    return *v;
  }
  throw std::invalid_argument("unknown metric '" + metric + "'");
}

std::vector<RankedDesign> rank_designs(const std::vector<DesignResult>& results,
                                       const std::vector<Objective>& objectives,
                                       const std::string& sort_by, int promote_count,
                                       const std::string& promote_criterion) {
  std::vector<std::vector<double>> values;
  for (const auto& r : results) {
    std::vector<double> row;
    for (const auto& o : objectives) row.push_back(metric_value(r, o.metric));
    values.push_back(row);
  }
  const std::vector<int> ranks = pareto_ranks(values, objectives);
  auto smaller_is_better = [&](const std::string& metric) {
    for (const auto& o : objectives) {
      if (o.metric == metric) return o.goal == Goal::minimize;
    }
    return false;
  };
  auto better = [&](const std::string& metric) {
    const bool minimize = smaller_is_better(metric);
    return [&, metric, minimize](std::size_t a, std::size_t b) {
      if (ranks[a] != ranks[b]) return ranks[a] < ranks[b];
      const double va = metric_value(results[a], metric), vb = metric_value(results[b], metric);
      if (va != vb) return minimize ? va < vb : va > vb;
      return results[a].name < results[b].name;
    };
  };
  std::vector<std::size_t> order(results.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::vector<std::size_t> by_promotion = order;
  std::stable_sort(order.begin(), order.end(), better(sort_by));
  std::stable_sort(by_promotion.begin(), by_promotion.end(), better(promote_criterion));
  std::vector<bool> promoted(results.size(), false);
  for (int k = 0; k < promote_count && k < static_cast<int>(by_promotion.size()); ++k) promoted[by_promotion[k]] = true;
  std::vector<RankedDesign> ranked;
  for (auto i : order) ranked.push_back({i, ranks[i], promoted[i]});
  return ranked;
}

std::string ranking_csv(const std::vector<DesignResult>& results, const std::vector<RankedDesign>& ranked) {
  std::vector<std::string> parameter_names;
  for (const auto& r : results) {
    for (const auto& [k, v] : r.parameters) {
      if (std::find(parameter_names.begin(), parameter_names.end(), k) == parameter_names.end()) parameter_names.push_back(k);
    }
  }
  std::ostringstream out;
  out << "design,pareto_rank,promoted";
  for (const auto& p : parameter_names) out << ',' << csv_field(p);
  out << ",working_area_m2,axial_width_m,revolutions";
  for (const auto& c : load_columns()) out << ',' << c.name << "_mean," << c.name << "_std";
  out << ",peak_moment_nm,peak_lateral_force_n,axial_displacement_per_pass_m,axial_dispersion_m2_s\n";
  for (const auto& rd : ranked) {
    const DesignResult& r = results[rd.result];
    out << csv_field(r.name) << ',' << rd.pareto_rank << ',' << (rd.promoted ? "yes" : "no");
    for (const auto& p : parameter_names) {
      std::string value;
      for (const auto& [k, v] : r.parameters) {
        if (k == p) value = v;
      }
      out << ',' << csv_field(value);
    }
    out << ',' << number(r.working_area_m2) << ',' << number(r.axial_width_m) << ',' << r.loads.revolutions.size();
    for (const auto& c : load_columns()) {
      const MetricSpread& s = r.loads.*(c.spread);
      out << ',' << number(s.mean) << ',' << number(s.standard_deviation);
    }
    out << ',' << number(r.loads.peak_moment_nm) << ',' << number(r.loads.peak_lateral_force_n) << ','
        << (r.axial_displacement_per_pass_m ? number(*r.axial_displacement_per_pass_m) : "") << ','
        << (r.axial_dispersion_m2_s ? number(*r.axial_dispersion_m2_s) : "") << '\n';
  }
  return out.str();
}

std::string ranking_markdown(const std::vector<DesignResult>& results,
                             const std::vector<RankedDesign>& ranked,
                             const std::vector<Objective>& objectives, const std::string& title) {
  std::ostringstream out;
  out << "# " << title << "\n\n";
  out << "Pareto ranking over";
  for (std::size_t k = 0; k < objectives.size(); ++k) {
    out << (k ? " and " : " ") << objectives[k].metric << " ("
        << (objectives[k].goal == Goal::maximize ? "more is better" : "less is better") << ")";
  }
  out << ". Rank 1 is the front: no other design is better in one objective without being worse "
         "in another. Values are means over the revolutions after the ramp, \u00b1 their standard "
         "deviation, at three significant digits (ranking.csv has six); definitions in docs/metrics.md.\n\n";
  out << "| rank | design | promoted | area m2 | width m | moment max N m | lateral force at bottom N "
         "| force/moment at bottom 1/m | moment/area N m/m2 | moment/width N m/m | peak moment N m |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto pm = [](const MetricSpread& s) { return report::mean_and_spread(s.mean, s.standard_deviation, s.count); };
  using report::significant;
  for (const auto& rd : ranked) {
    const DesignResult& r = results[rd.result];
    out << "| " << rd.pareto_rank << " | " << r.name << " | " << (rd.promoted ? "yes" : "") << " | "
        << significant(r.working_area_m2) << " | " << significant(r.axial_width_m) << " | " << pm(r.loads.moment_max_nm)
        << " | " << pm(r.loads.lateral_force_at_bottom_n) << " | " << pm(r.loads.force_per_moment_at_bottom_1_m)
        << " | " << pm(r.loads.moment_per_area_n_m) << " | " << pm(r.loads.moment_per_width_n) << " | "
        << significant(r.loads.peak_moment_nm) << " |\n";
  }
  out << patch_load_markdown(results, ranked);
  return out.str();
}

}  // namespace plowshare::design

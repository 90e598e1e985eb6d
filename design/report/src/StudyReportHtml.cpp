#include "design/report/StudyReportHtml.h"

#include <cctype>
#include <cmath>
#include <sstream>

#include "design/report/BarChart.h"
#include "design/report/ErrorBarScatter.h"
#include "design/report/LineChart.h"
#include "design/report/Numbers.h"

namespace plowshare::design::report {
namespace {

constexpr const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                    "#17becf", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22"};

std::string colour_of(std::size_t k) { return kPalette[k % (sizeof kPalette / sizeof *kPalette)]; }

// An id for the design's section: its place in the study (names are unique, but "a.b" and
// "a_b" would map alike), then the name's letters, digits, '-' and '_', the rest '_'.
std::string anchor(const DesignReport& d) {
  std::string a = "design-" + std::to_string(d.study_index) + "-";
  const std::string& name = d.name;
  for (char c : name) a += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return a;
}

struct MetricColumn {
  const char* key;
  const char* label;
  const char* unit;
};

// The ranking table's columns: the paper's Table 3 metrics, definitions in docs/metrics.md.
constexpr MetricColumn kRankingColumns[] = {
    {"moment_max_nm", "moment max", "N m"},
    {"lateral_force_at_bottom_n", "lateral force at bottom", "N"},
    {"force_per_moment_at_bottom_1_m", "lateral force / moment at bottom", "1/m"},
    {"moment_at_bottom_nm", "moment at bottom", "N m"},
    {"moment_per_area_n_m", "moment / area", "N m/m\u00b2"},
    {"moment_per_width_n", "moment / width", "N m/m"},
};

std::string metric_label(const std::string& key) {
  for (const auto& c : kRankingColumns)
    if (key == c.key) return std::string(c.label) + " (" + c.unit + ")";
  return key;
}

std::string metric_cell(const DesignReport& d, const std::string& key) {
  const auto it = d.metrics.find(key);
  if (it == d.metrics.end()) return "-";
  return mean_and_spread(it->second.mean, it->second.standard_deviation, it->second.count);
}

void table_rows(std::ostringstream& h, const TextRows& rows) {
  h << "<table class=\"facts\">\n";
  for (const auto& [k, v] : rows) h << "<tr><th>" << escape_xml(k) << "</th><td>" << escape_xml(v) << "</td></tr>\n";
  h << "</table>\n";
}

void ranking_section(std::ostringstream& h, const StudyReportData& s) {
  h << "<section id=\"ranking\"><h2>Ranking</h2>\n<p>Pareto ranking over";
  for (std::size_t k = 0; k < s.objectives.size(); ++k)
    h << (k ? " and " : " ") << escape_xml(metric_label(s.objectives[k].first)) << " ("
      << (s.objectives[k].second == "maximize" ? "more is better" : "less is better") << ")";
  h << "; rank 1 is the front. Within a rank, sorted by " << escape_xml(metric_label(s.sort_by))
    << ". Values are means over the revolutions after the ramp \u00b1 their standard deviation.</p>\n";
  h << "<table class=\"ranking\"><thead><tr><th>rank</th><th>design</th><th>promoted</th>";
  for (const auto& c : kRankingColumns) h << "<th>" << c.label << "<br>" << c.unit << "</th>";
  h << "<th>axial displacement per pass<br>mm</th></tr></thead><tbody>\n";
  for (const auto& d : s.designs) {
    h << "<tr data-design=\"" << escape_xml(d.name) << "\"><td>" << (d.pareto_rank ? std::to_string(*d.pareto_rank) : "-")
      << "</td><td><a href=\"#" << anchor(d) << "\">" << escape_xml(d.name) << "</a></td><td>"
      << (d.promoted ? "yes" : "") << "</td>";
    if (!d.simulated) {
      h << "<td colspan=\"" << std::size(kRankingColumns) + 1 << "\" class=\"note\">" << escape_xml(d.status) << "</td></tr>\n";
      continue;
    }
    for (const auto& c : kRankingColumns) h << "<td>" << metric_cell(d, c.key) << "</td>";
    h << "<td>" << (d.axial_displacement_per_pass_m ? significant(1000.0 * *d.axial_displacement_per_pass_m) : "-")
      << "</td></tr>\n";
  }
  h << "</tbody></table></section>\n";
}

// x: the objective to keep small, y: the one to make large; the paper's pair otherwise.
std::pair<std::string, std::string> pareto_axes(const StudyReportData& s) {
  std::string x, y;
  for (const auto& [metric, goal] : s.objectives) {
    if (goal == "minimize" && x.empty()) x = metric;
    if (goal == "maximize" && y.empty()) y = metric;
  }
  return {x.empty() ? "moment_max_nm" : x, y.empty() ? "lateral_force_at_bottom_n" : y};
}

void pareto_section(std::ostringstream& h, const StudyReportData& s) {
  const auto [xk, yk] = pareto_axes(s);
  ErrorBarScatter chart;
  chart.title = "Trade-off: " + metric_label(yk) + " against " + metric_label(xk);
  chart.x_label = metric_label(xk);
  chart.y_label = metric_label(yk);
  for (std::size_t k = 0; k < s.designs.size(); ++k) {
    const auto& d = s.designs[k];
    const auto x = d.metrics.find(xk), y = d.metrics.find(yk);
    if (!d.simulated || x == d.metrics.end() || y == d.metrics.end()) continue;
    auto spread = [](const MetricSpreadValue& v) {
      return v.count > 1 && std::isfinite(v.standard_deviation) ? v.standard_deviation : 0.0;
    };
    chart.points.push_back({d.name, x->second.mean, y->second.mean, spread(x->second), spread(y->second), colour_of(d.study_index),
                            d.pareto_rank && *d.pareto_rank == 1});
  }
  if (chart.points.empty()) return;
  h << "<section id=\"pareto\"><h2>Pareto plot</h2>\n<figure>" << error_bar_scatter_svg(chart)
    << "<figcaption>Each design at its means; bars: one standard deviation over the revolutions.</figcaption></figure>"
       "</section>\n";
}

LineChart angle_chart(const std::string& title, const std::string& y_label) {
  LineChart c;
  c.title = title;
  c.x_label = "shaft angle after rod up (deg)";
  c.y_label = y_label;
  c.x_range = ValueRange{0.0, 360.0};
  c.x_tick_step = 90.0;
  c.markers.push_back({180.0, "rod at the bottom"});
  return c;
}

// A design's loads over its revolutions, found once for the comparison and its own section.
struct DesignCurves {
  RevolutionCurves moment, lateral;
};

DesignCurves curves_of(const DesignReport& d) {
  return {revolution_curves(d.time_s, d.shaft_angle_rad, d.moment_nm, d.revolution_windows),
          revolution_curves(d.time_s, d.shaft_angle_rad, d.lateral_force_n, d.revolution_windows)};
}

void comparison_section(std::ostringstream& h, const StudyReportData& s, const std::vector<DesignCurves>& curves) {
  LineChart moment = angle_chart("Moment over a revolution, mean of each design", "moment (N m)");
  LineChart lateral = angle_chart("Lateral force over a revolution, mean of each design", "lateral force (N)");
  for (std::size_t k = 0; k < s.designs.size(); ++k) {
    const auto& d = s.designs[k];
    const RevolutionCurves &m = curves[k].moment, &l = curves[k].lateral;
    if (m.revolutions.empty()) continue;
    moment.series.push_back({d.name, m.mean.angle_deg, m.mean.value, colour_of(d.study_index), 2.0});
    lateral.series.push_back({d.name, l.mean.angle_deg, l.mean.value, colour_of(d.study_index), 2.0});
  }
  if (moment.series.empty()) return;
  h << "<section id=\"compare\"><h2>Designs compared over a revolution</h2>\n<div class=\"row\"><figure>"
    << line_chart_svg(moment) << "</figure><figure>" << line_chart_svg(lateral) << "</figure></div></section>\n";
}

std::string revolution_header(const std::string& column) {
  if (column == "start_time_s") return "from (s)";
  if (column == "end_time_s") return "to (s)";
  if (column == "lateral_force_max_n") return "lateral force max (N)";
  if (column == "moment_at_bottom_nm") return "moment at bottom (N m)";
  return metric_label(column);
}

void design_section(std::ostringstream& h, const DesignReport& d, const DesignCurves& curves, const std::string& colour) {
  h << "<section class=\"design\" id=\"" << anchor(d) << "\" data-design=\"" << escape_xml(d.name) << "\">\n<h2>"
    << escape_xml(d.name) << (d.promoted ? " <span class=\"badge\">promoted</span>" : "") << "</h2>\n";
  table_rows(h, d.facts);
  if (!d.simulated) {
    h << "<p class=\"note\">" << escape_xml(d.status) << "</p></section>\n";
    return;
  }
  const RevolutionCurves &m = curves.moment, &l = curves.lateral;
  if (!m.revolutions.empty()) {
    LineChart moment = angle_chart("Moment over a revolution", "moment (N m)");
    LineChart lateral = angle_chart("Lateral force over a revolution", "lateral force (N)");
    for (std::size_t r = 0; r < m.revolutions.size(); ++r) {
      moment.series.push_back({"", m.revolutions[r].angle_deg, m.revolutions[r].value, colour, 1.0, 0.45});
      lateral.series.push_back({"", l.revolutions[r].angle_deg, l.revolutions[r].value, colour, 1.0, 0.45});
    }
    moment.series.push_back({"mean of " + std::to_string(m.revolutions.size()), m.mean.angle_deg, m.mean.value, colour, 2.5});
    lateral.series.push_back({"mean of " + std::to_string(l.revolutions.size()), l.mean.angle_deg, l.mean.value, colour, 2.5});
    h << "<div class=\"row\"><figure>" << line_chart_svg(moment) << "</figure><figure>" << line_chart_svg(lateral)
      << "</figure></div>\n<p class=\"caption\">Each revolution thin, their mean thick; a revolution runs from one rod-up "
         "instant to the next.</p>\n";
  }
  if (!d.revolution_rows.empty()) {
    h << "<table class=\"revolutions\"><thead><tr><th>revolution</th>";
    for (const auto& c : d.revolution_columns) h << "<th>" << escape_xml(revolution_header(c)) << "</th>";
    h << "</tr></thead><tbody>\n";
    for (std::size_t r = 0; r < d.revolution_rows.size(); ++r) {
      h << "<tr><td>" << r + 1 << "</td>";
      for (double v : d.revolution_rows[r]) h << "<td>" << significant(v) << "</td>";
      h << "</tr>\n";
    }
    h << "</tbody></table>\n";
  }
  if (!d.blade_triangles.empty()) {
    MeshPicture p;
    p.title = "Force map on the blade: mean pressure of the powder over the averaged revolutions";
    p.value_label = "Pa";
    p.vertices = d.blade_vertices_m;
    p.triangles = d.blade_triangles;
    const std::vector<double> areas = triangle_areas_m2(p.vertices, p.triangles);
    for (std::size_t t = 0; t < p.triangles.size(); ++t)
      p.values.push_back(areas[t] > 0.0 ? d.triangle_force_n[t] / areas[t] : 0.0);
    // Blade frame: rod along +x, shaft axis +y, moving towards -z; shown with the rod pointing
    // down, as at the bottom of the drum.
    p.views = {{"from ahead, as the powder meets it", {0.0, 1.0, 0.0}, {-1.0, 0.0, 0.0}},
               {"from the side, moving to the right", {0.0, 0.0, -1.0}, {-1.0, 0.0, 0.0}}};
    h << "<figure>" << mesh_picture_svg(p) << "</figure>\n";
  }
  if (!d.patch_loads.empty()) {
    BarChart b;
    b.title = "Mean force of the powder on each patch";
    b.y_label = "force (N)";
    BarSeries axial{"along the shaft", {}, "#1f77b4"}, magnitude{"magnitude", {}, "#ff7f0e"};
    for (const auto& p : d.patch_loads) {
      b.categories.push_back(p.patch);
      axial.values.push_back(p.axial_n);
      magnitude.values.push_back(p.magnitude_n);
    }
    b.series = {axial, magnitude};
    b.width_px = std::max(520.0, 70.0 * double(b.categories.size()) + 80.0);
    h << "<figure>" << bar_chart_svg(b) << "</figure>\n";
  }
  for (const auto& n : d.notes) h << "<p class=\"note\">" << escape_xml(n) << "</p>\n";
  h << "</section>\n";
}

constexpr const char* kStyle = R"(body{font-family:sans-serif;margin:1.5em auto;max-width:1120px;color:#222;padding:0 1em}
h1{font-size:1.6em}h2{font-size:1.25em;border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:1.6em}
table{border-collapse:collapse;margin:.6em 0;font-size:.92em}th,td{border:1px solid #ccc;padding:.25em .5em;text-align:right}
th{background:#f2f2f2}table.facts th,table.facts td{text-align:left}td:nth-child(2){text-align:left}
.row{display:flex;flex-wrap:wrap;gap:1em}figure{margin:.5em 0}.note{color:#8a4b00}.caption{font-size:.9em;color:#555}
.badge{font-size:.7em;background:#2ca02c;color:#fff;border-radius:.3em;padding:.1em .4em;vertical-align:middle}
)";

}  // namespace

std::string study_report_html(const StudyReportData& s) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Study " << escape_xml(s.name)
    << " - plowshare report</title>\n<style>" << kStyle << "</style></head>\n<body>\n<h1>Study " << escape_xml(s.name)
    << "</h1>\n<p>Plowshares simulated in the single-plowshare cell with DEM. Definitions of every metric: "
       "docs/metrics.md in plowshare; the data behind this page: study.json, ranking.csv and runs/&lt;design&gt;.h5 "
       "in this folder (rebuild it with <code>design-study report FOLDER</code>).</p>\n";
  h << "<section id=\"inputs\"><h2>Inputs</h2>\n";
  table_rows(h, s.inputs);
  h << "<h3>Stages</h3>\n";
  table_rows(h, s.stages);
  h << "</section>\n";
  ranking_section(h, s);
  pareto_section(h, s);
  std::vector<DesignCurves> curves;
  for (const auto& d : s.designs) curves.push_back(curves_of(d));
  comparison_section(h, s, curves);
  for (std::size_t k = 0; k < s.designs.size(); ++k)
    design_section(h, s.designs[k], curves[k], colour_of(s.designs[k].study_index));
  h << "</body></html>\n";
  return h.str();
}

}  // namespace plowshare::design::report

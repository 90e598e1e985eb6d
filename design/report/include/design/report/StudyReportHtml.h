#pragma once
// The study's report as one self-contained HTML page: inline SVG and CSS, no script, no link
// to anything outside the file. Sections appear for the stages that have results.
#include <string>

#include "design/report/StudyReportData.h"

namespace plowshare::design::report {

std::string study_report_html(const StudyReportData& data);

}  // namespace plowshare::design::report

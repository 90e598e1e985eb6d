#include "design/StudyReportFile.h"

#include <exception>

#include "design/AtomicFile.h"
#include "design/report/StudyReportHtml.h"

namespace plowshare::design {

std::optional<std::string> write_study_report(const std::filesystem::path& folder) {
  auto data = report::read_study_report_data(folder);
  if (!data) return data.error();
  try {
    write_text_atomically(folder / "report.html", report::study_report_html(data.value()));
  } catch (const std::exception& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

}  // namespace plowshare::design

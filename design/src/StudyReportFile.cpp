#include "design/StudyReportFile.h"

#include <exception>

#include "design/AtomicFile.h"
#include "design/report/StudyReportHtml.h"

namespace plowshare::design {

std::optional<std::string> write_study_report(const std::filesystem::path& folder) {
  // A damaged run file, a full disk: whatever goes wrong is said, and costs the study nothing.
  try {
    auto data = report::read_study_report_data(folder);
    if (!data) return data.error();
    write_text_atomically(folder / "report.html", report::study_report_html(data.value()));
  } catch (const std::exception& e) {
    return (folder / "report.html").string() + ": " + e.what();
  }
  return std::nullopt;
}

}  // namespace plowshare::design

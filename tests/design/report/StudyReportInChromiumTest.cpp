// The report of a small study, loaded by a real browser: Debian's Chromium, headless, renders
// it and a check script added to a copy reads the DOM it built. No console message, every
// design's row and section with its figures, and every SVG drawn with a non-empty box. The
// checker is shown to catch a script error and an empty picture on a spoiled copy, so a pass
// means something. Skipped, saying why, only where Chromium is not installed or cannot start.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../../support/SmallCases.h"
#include "design/StudyRunner.h"

using namespace plowshare::design;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path chromium_path() {
  if (const char* p = std::getenv("PLOWSHARE_CHROMIUM")) return p;
  return "/usr/bin/chromium";
}

// Collects what the check needs from the rendered page into <pre id="plowshare-check">.
constexpr const char* kCheckScript = R"(<script>
(function () {
  const out = {
    rows: [...document.querySelectorAll("table.ranking tbody tr")].map(r => r.dataset.design),
    sections: [...document.querySelectorAll("section.design")].map(s => ({design: s.dataset.design, svgs: s.querySelectorAll("svg").length})),
    svgs: [...document.querySelectorAll("svg")].map(s => {
      const box = s.getBoundingClientRect(), content = s.getBBox();
      const title = s.querySelector("title");
      return {title: title ? title.textContent : "", width: box.width, height: box.height,
              content_width: content.width, content_height: content.height};
    })
  };
  const pre = document.createElement("pre");
  pre.id = "plowshare-check";
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
})();
</script>
)";

struct BrowserCheck {
  bool ran = false;
  std::string why_not;          // when it did not run
  std::string console_messages;  // Chromium's CONSOLE lines: errors, warnings, logs
  json page;
};

std::string unescape_text(std::string s) {
  const std::pair<const char*, const char*> entities[] = {{"&lt;", "<"}, {"&gt;", ">"}, {"&nbsp;", " "}, {"&amp;", "&"}};
  for (const auto& [from, to] : entities)
    for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + 1)) s.replace(at, std::string(from).size(), to);
  return s;
}

// Loads `html` plus the check script (a copy beside it) in headless Chromium.
BrowserCheck check_in_chromium(const fs::path& html, const std::string& spoil = "") {
  BrowserCheck c;
  std::string page = plowshare::test::file_text(html);
  const auto body_end = page.rfind("</body>");
  if (body_end == std::string::npos) {
    c.why_not = html.string() + " has no </body>";
    return c;
  }
  page.insert(body_end, spoil + kCheckScript);
  const fs::path dir = html.parent_path();
  const fs::path copy = dir / "report-check.html", dom = dir / "dom.html", log = dir / "chromium.log";
  std::ofstream(copy, std::ios::binary) << page;
  const std::string command = "timeout 120 '" + chromium_path().string() +
                              "' --headless --no-sandbox --disable-gpu --no-first-run --user-data-dir='" +
                              (dir / "chromium-profile").string() + "' --enable-logging=stderr --v=0 --dump-dom 'file://" +
                              fs::absolute(copy).string() + "' > '" + dom.string() + "' 2> '" + log.string() + "'";
  const int status = std::system(command.c_str());
  const std::string dumped = plowshare::test::file_text(dom), logged = plowshare::test::file_text(log);
  const std::string tag = "<pre id=\"plowshare-check\">";
  const auto at = dumped.find(tag);
  if (status != 0 || at == std::string::npos) {
    c.why_not = "Chromium did not render the page (exit status " + std::to_string(status) + "): " + logged.substr(0, 2000);
    return c;
  }
  const auto end = dumped.find("</pre>", at);
  c.page = json::parse(unescape_text(dumped.substr(at + tag.size(), end - at - tag.size())));
  std::istringstream lines(logged);
  for (std::string line; std::getline(lines, line);)
    if (line.find(":CONSOLE") != std::string::npos) c.console_messages += line + "\n";
  c.ran = true;
  return c;
}

const std::string kSmallStudy = plowshare::test::small_study_toml(
    "browser", "[[design]]\npreset = \"original\"\n[[design]]\npreset = \"variant1\"\n[[design]]\n"
               "name = \"swept-40\"\npreset = \"variant2\"\nset = { sweep_angle_deg = 40.0 }\n");

}  // namespace

TEST(StudyReportInChromium, ASmallStudysReportRendersWithEveryDesignAndNoConsoleMessage) {
  if (!fs::exists(chromium_path()))
    GTEST_SKIP() << "Chromium is not installed at " << chromium_path() << " (bash scripts/setup.sh installs it)";
  const fs::path dir = plowshare::test::fresh_folder("plowshare-report-in-chromium");
  std::ofstream(dir / "study.toml") << kSmallStudy;
  std::ostringstream out, err;
  ASSERT_EQ(run_study(dir / "study.toml", {}, out, err), 0) << err.str() << out.str();
  const fs::path report = dir / "results" / "report.html";
  ASSERT_TRUE(fs::exists(report)) << out.str();

  const BrowserCheck c = check_in_chromium(report);
  if (!c.ran) GTEST_SKIP() << "Chromium cannot run here: " << c.why_not;
  EXPECT_EQ(c.console_messages, "");
  const std::vector<std::string> designs = {"original", "variant1", "swept-40"};
  std::vector<std::string> rows = c.page["rows"].get<std::vector<std::string>>();
  std::sort(rows.begin(), rows.end());
  std::vector<std::string> expected = designs;
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(rows, expected);
  ASSERT_EQ(c.page["sections"].size(), designs.size());
  for (const auto& s : c.page["sections"]) {
    // Moment and lateral force over the revolution, the force map, the patch bars.
    EXPECT_EQ(s["svgs"].get<int>(), 4) << s.dump();
  }
  // The Pareto plot and the comparison of the designs' means, then four per design.
  ASSERT_EQ(c.page["svgs"].size(), 3 + 4 * designs.size());
  for (const auto& svg : c.page["svgs"]) {
    EXPECT_GT(svg["width"].get<double>(), 50.0) << svg.dump();
    EXPECT_GT(svg["height"].get<double>(), 50.0) << svg.dump();
    EXPECT_GT(svg["content_width"].get<double>(), 50.0) << svg.dump();
    EXPECT_GT(svg["content_height"].get<double>(), 50.0) << svg.dump();
  }

  // The checker itself: a script error reaches the console lines, an empty picture its box.
  const BrowserCheck spoiled =
      check_in_chromium(report, "<svg width=\"0\" height=\"0\"></svg><script>no_such_function();</script>");
  ASSERT_TRUE(spoiled.ran) << spoiled.why_not;
  EXPECT_NE(spoiled.console_messages.find("no_such_function"), std::string::npos) << spoiled.console_messages;
  bool empty_found = false;
  for (const auto& svg : spoiled.page["svgs"]) empty_found = empty_found || svg["content_width"].get<double>() == 0.0;
  EXPECT_TRUE(empty_found);
}

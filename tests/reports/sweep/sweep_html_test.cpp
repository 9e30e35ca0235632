// sweep.html: every kind of plot is there for its mode (histograms, scatter, heat and margin maps
// with the 6 dB / 45° lines, tornado), the page needs no network, and headless Chromium renders
// it without console errors with marks in every plot.

#include "reports/sweep/sweep_html.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "optimize/sweep/sweep_case.hpp"
#include "reports/sweep/sweep_summary.hpp"

namespace dctsync::reports {
namespace {

namespace fs = std::filesystem;

// Runs every case of the sweep given by `sets` in process and returns sweep.html.
std::string SweepPage(std::vector<std::string> sets) {
  const auto setup = optimize::sweep::PrepareSweep({std::nullopt, std::nullopt, std::move(sets)});
  std::string text;
  for (const auto& c : setup.columns) text += (text.empty() ? "" : ",") + c;
  text += "\n";
  for (std::size_t i = 0; i < setup.plan.cases; ++i) text += optimize::sweep::RunSweepCase(setup, i).rows;
  const auto table = html::ParseCsv(text, "results.csv");
  return SweepHtml(table, SweepSummaryJson(table, config::WriteJson(setup.base), {1.0, setup.plan.cases}));
}

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

const std::string& MarginMap() {
  static const std::string page = SweepPage({R"(sweep={"mode": "grid", "analysis": "margins",
      "axes": [{"path": "scenario.truth.factors.actuator_delay", "min": 0.5, "max": 3.0, "count": 6},
               {"path": "scenario.truth.factors.valve_time_constant", "min": 0.5, "max": 2.0, "count": 4}]})"});
  return page;
}

const std::string& TornadoPage() {
  static const std::string page = SweepPage({R"(sweep={"mode": "one_at_a_time", "analysis": "closed_loop",
      "axes": [{"path": "scenario.truth.factors.actuator_delay", "factor_min": 0.5, "factor_max": 1.5},
               {"path": "scenario.truth.factors.cone_friction", "factor_min": 0.7, "factor_max": 1.3},
               {"path": "plant.shafts.input_inertia_kg_m2", "factor_min": 0.8, "factor_max": 1.2}]})"});
  return page;
}

TEST(SweepHtml, ATwoAxisMarginGridHasMarginMapsWithTheSixDbAndFortyFiveDegreeLines) {
  const std::string& page = MarginMap();
  for (const char* state : {"before_sync", "after_sync", "engaging", "disengaging"})
    EXPECT_NE(page.find(std::string("<title>Margin map ") + state + ": gain margin [dB]</title>"), std::string::npos) << state;
  EXPECT_GE(Count(page, ">GM = 6 dB"), 4);
  EXPECT_GE(Count(page, ">PM = 45°"), 4);
  EXPECT_NE(page.find("<title>before_sync.gain_margin_dB</title>"), std::string::npos);  // its histogram
  EXPECT_NE(page.find("<title>before_sync.phase_margin_deg against scenario.truth.factors.actuator_delay</title>"),
            std::string::npos);
  EXPECT_EQ(page.find("Tornado"), std::string::npos);
}

TEST(SweepHtml, OneAtATimeHasATornadoPerMetric) {
  const std::string& page = TornadoPage();
  EXPECT_NE(page.find("<title>Tornado: positive.sync_time_s</title>"), std::string::npos);
  EXPECT_NE(page.find(">scenario.truth.factors.cone_friction</text>"), std::string::npos);  // a bar's label
  EXPECT_EQ(page.find("Margin map"), std::string::npos);
}

// A closed-loop sweep shows the outcome probabilities with their Wilson intervals (summary.json's).
TEST(SweepHtml, ClosedLoopSweepShowsTheOutcomeProbabilities) {
  const std::string& page = TornadoPage();
  EXPECT_NE(page.find("95 % Wilson interval"), std::string::npos);
  for (const char* event : {"positive.engaged_cleanly", "positive.clash", "negative.bounced"})
    EXPECT_NE(page.find(std::string(">") + event + "<"), std::string::npos) << event;
  EXPECT_EQ(MarginMap().find("95 % Wilson interval"), std::string::npos);  // margins only: no outcomes
}

TEST(SweepHtml, OpensOfflineAndRendersInHeadlessChromiumWithMarksInEveryPlot) {
  std::string chromium;
  for (const char* candidate : {"/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome"})
    if (fs::exists(candidate)) chromium = candidate;
  if (chromium.empty()) GTEST_SKIP() << "no chromium binary (scripts/setup.sh installs Debian's chromium)";
  // Checks run in the page: errors and console.error calls recorded, each plot's marks counted
  // inside its data viewport (bars, cells, dots, lines).
  const std::string probe = R"(<script>
window.__errors = [];
window.addEventListener('error', e => window.__errors.push(String(e.message || e.target.outerHTML)), true);
const original = console.error; console.error = (...a) => { window.__errors.push(a.join(' ')); original(...a); };
</script>)";
  const std::string check = R"(<script>
const plots = [...document.querySelectorAll('svg.plot')];
const marks = plots.map(svg => { const data = svg.querySelector(':scope > svg'); if (!data) return 0;
  return [...data.children].filter(e => (e.tagName === 'rect' && +e.getAttribute('width') > 0 && +e.getAttribute('height') > 0) ||
    e.tagName === 'circle' || (e.tagName === 'path' && (e.getAttribute('d') || '').length > 0)).length; });
document.body.setAttribute('data-check', JSON.stringify({plots: plots.length, empty: marks.filter(m => m === 0).length,
  errors: window.__errors}));
</script>)";
  const fs::path dir = fs::temp_directory_path() / ("sweep_html_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  int page_index = 0;
  for (const std::string* page : {&MarginMap(), &TornadoPage()}) {
    // Nothing is fetched: no external scripts, styles, images or fonts.
    EXPECT_FALSE(std::regex_search(*page, std::regex(R"((src|href)\s*=\s*"(https?:)?//)"))) << "external resource";
    std::string probed = std::regex_replace(*page, std::regex("<head>"), "<head>" + probe, std::regex_constants::format_first_only);
    probed = std::regex_replace(probed, std::regex("</body>"), check + "</body>");
    const fs::path file = dir / ("sweep" + std::to_string(page_index) + ".html");
    std::ofstream(file) << probed;
    const fs::path dom = dir / "dom.html", log = dir / "log.txt";
    const std::string flags = " --headless --no-sandbox --disable-gpu --no-first-run --disable-extensions "
                              "--virtual-time-budget=5000 ";
    const std::string run = chromium + flags + "--dump-dom file://" + file.string() + " > " + dom.string() + " 2> " + log.string();
    ASSERT_EQ(std::system(run.c_str()), 0) << run;
    std::stringstream text;
    text << std::ifstream(dom).rdbuf();
    std::smatch m;
    const std::string out = text.str();
    ASSERT_TRUE(std::regex_search(out, m, std::regex(R"(data-check="([^"]*)\")"))) << out.substr(0, 400);
    const std::string json = std::regex_replace(m[1].str(), std::regex("&quot;"), "\"");
    const auto check_json = nlohmann::json::parse(json);
    EXPECT_GT(check_json["plots"].get<int>(), 10) << json;
    EXPECT_EQ(check_json["plots"].get<int>(), Count(*page, "<svg xmlns"));
    EXPECT_EQ(check_json["empty"], 0) << json;
    EXPECT_TRUE(check_json["errors"].empty()) << json;
    // A screenshot to look at (kept in the temporary folder's sibling for a person to open).
    const std::string shot = chromium + flags + "--window-size=1100,2600 --screenshot=" +
                             (fs::temp_directory_path() / ("sweep_html_" + std::to_string(page_index) + ".png")).string() +
                             " file://" + fs::absolute(dir / ("plain" + std::to_string(page_index) + ".html")).string() +
                             " > /dev/null 2>&1";
    std::ofstream(dir / ("plain" + std::to_string(page_index) + ".html")) << *page;
    EXPECT_EQ(std::system(shot.c_str()), 0);
    ++page_index;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dctsync::reports

// tune.html: the convergence, line-scan and Pareto plots from tune.json, and the gain table.

#include "reports/tune/tune_html.hpp"

#include <gtest/gtest.h>

#include "reports/tune/gain_table.hpp"
#include "reports/tune/tune_json.hpp"
#include "tests/reports/tune/tune_result_fixture.hpp"

namespace dctsync::reports {
namespace {

// Per point: 8 distributions and the 5 trace plots of the one figure case of the fixture.
constexpr int kValidationPlots = 8 + 5;

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::string Html(const optimize::TuneResult& result) {
  const config::Config base = testing::FixtureBase();
  return TuneHtml(TuneJson(result, base), GainTableJson(result, base));
}

TEST(TuneHtml, HasThePlotsOfEachOperatingPoint) {
  const std::string html = Html(testing::FixtureResult({{3.125e-3, 60.0}, {5e-3, 10.0}}));
  EXPECT_EQ(Count(html, "<svg xmlns"), 2 * (3 + kValidationPlots));
  EXPECT_EQ(Count(html, "<title>Convergence: objective per evaluation</title>"), 2);
  EXPECT_EQ(Count(html, "<title>Objective along the line baseline → tuned</title>"), 2);
  EXPECT_EQ(Count(html, "<title>Pareto front: mean engagement time vs worst end-stop speed</title>"), 2);
  EXPECT_NE(html.find("best feasible so far"), std::string::npos);
  EXPECT_NE(html.find("Tuning at T_s = 5 ms, oil 10 °C"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);  // self-contained
}

TEST(TuneHtml, WithoutParetoPointsThereIsNoParetoPlot) {
  optimize::TuneResult result = testing::FixtureResult();
  result.points[0].pareto.clear();
  const std::string html = Html(result);
  EXPECT_EQ(Count(html, "<svg xmlns"), 2 + kValidationPlots);
  EXPECT_EQ(html.find("Pareto front"), std::string::npos);
}

TEST(TuneHtml, ShowsTheGainTableAndTheAggregates) {
  const std::string html = Html(testing::FixtureResult());
  EXPECT_NE(html.find("Gain table at T_s = 3.125 ms, oil 60 °C"), std::string::npos);
  EXPECT_NE(html.find("<th>K [N/m] tuned</th>"), std::string::npos);
  EXPECT_NE(html.find("<td>before_sync (±1)</td><td class=\"num\">1000</td><td class=\"num\">1500</td>"),
            std::string::npos);
  EXPECT_NE(html.find("<td>f_max (f_max_N)</td><td>N</td><td class=\"num\">150</td><td class=\"num\">200</td>"),
            std::string::npos);
  EXPECT_NE(html.find("<td>worst_sleeve_speed_at_end_stop_m_per_s</td><td class=\"num\">0.45</td>"
                      "<td class=\"num\">0.3</td>"),
            std::string::npos);
  // The tuned phase-margin constraint (0.25 > 0) is violated, the gain-margin one (-0.5) holds.
  EXPECT_NE(html.find("<td>phase_margin_before_sync</td><td class=\"num\">-5</td><td class=\"fail\">0.25</td>"),
            std::string::npos);
  EXPECT_NE(html.find("<td class=\"pass\">-0.5</td>"), std::string::npos);
  EXPECT_NE(html.find("t_sync / t_min"), std::string::npos);
}

TEST(TuneHtml, ShowsTheValidationAsTableDistributionsAndTraces) {
  const std::string html = Html(testing::FixtureResult());
  EXPECT_NE(html.find("Held-out validation"), std::string::npos);
  EXPECT_NE(html.find("<td>engages_where_baseline_engages</td><td class=\"fail\">FAIL</td><td>lost: validation_1</td>"),
            std::string::npos);
  EXPECT_NE(html.find("does worse than the baseline (engaged → not, clean → unclean): normal, validation_1"),
            std::string::npos);
  EXPECT_NE(html.find("<td>validation_1</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"fail\">NOT engaged</td>"), std::string::npos);
  EXPECT_EQ(Count(html, "<title>Distribution over the validation cases: "), 8);
  EXPECT_EQ(Count(html, "<title>normal: "), 5);
  EXPECT_NE(html.find("<title>normal: Synchronization force</title>"), std::string::npos);
  EXPECT_NE(html.find("scenario.truth.factors.detent_position"), std::string::npos);  // the uncertainty set
}

}  // namespace
}  // namespace dctsync::reports

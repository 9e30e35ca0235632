// dctsync report over a tune folder: tune.json and gain_table.json get their own sections.

#include <gtest/gtest.h>

#include <filesystem>

#include "reports/html/index_page.hpp"
#include "reports/io/atomic_file.hpp"
#include "reports/tune/gain_table.hpp"
#include "reports/tune/tune_json.hpp"
#include "sim/config/input_error.hpp"
#include "tests/reports/tune/tune_result_fixture.hpp"

namespace dctsync::reports {
namespace {

std::filesystem::path Folder(const std::string& name) {
  const auto folder = std::filesystem::path(DCTSYNC_BINARY_DIR) / "test-output" / name;
  std::filesystem::remove_all(folder);
  return folder;
}

TEST(IndexPageTune, TuneFolderHasPlotsAndGainTable) {
  const auto folder = Folder("index_page_tune");
  const config::Config base = testing::FixtureBase();
  const optimize::TuneResult result = testing::FixtureResult();
  WriteOutputs(folder, {{"tune.json", TuneJson(result, base).dump(2)},
                        {"gain_table.json", GainTableJson(result, base).dump(2)},
                        {"gain_table.csv", GainTableCsv(result)},
                        {"gain_table.md", GainTableMarkdown(result)}});
  const std::string html = html::IndexHtml(folder);
  EXPECT_NE(html.find("Tuning (tune.json)"), std::string::npos);
  EXPECT_NE(html.find("<title>Convergence: objective per evaluation</title>"), std::string::npos);
  EXPECT_NE(html.find("<title>Objective along the line baseline → tuned</title>"), std::string::npos);
  EXPECT_NE(html.find("<title>Pareto front: mean engagement time vs worst end-stop speed</title>"), std::string::npos);
  EXPECT_NE(html.find("Gain table at T_s = 3.125 ms, oil 60 °C"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"num\">1500</td>"), std::string::npos);
  EXPECT_NE(html.find("2 result file(s)"), std::string::npos);  // the .csv and .md are companions
  EXPECT_EQ(html.find("not reported"), std::string::npos);
}

// Tune runs in subfolders (scripts/delay_compensation_study.sh) get one table of their validation,
// read from each run's own tune.json: the fixture's baseline → tuned mean objective 2 → 6.6 is +230 %.
TEST(IndexPageTune, TuneRunsInSubfoldersAreComparedByTheirValidation) {
  const auto folder = Folder("index_page_tune_runs");
  config::Config smith = testing::FixtureBase();
  smith.controller.transport.feedback = sim::TransportFeedback::kSmith;
  const optimize::TuneResult result = testing::FixtureResult();
  WriteOutputs(folder / "a_measured", {{"tune.json", TuneJson(result, testing::FixtureBase()).dump(2)}});
  WriteOutputs(folder / "b_smith", {{"tune.json", TuneJson(result, smith).dump(2)}});
  const std::string html = html::IndexHtml(folder);
  const auto table = html.find("Tune runs compared on their held-out validation");
  ASSERT_NE(table, std::string::npos);
  const auto measured = html.find("<td>a_measured</td><td>measured</td>", table);
  const auto smith_row = html.find("<td>b_smith</td><td>smith</td>", table);
  ASSERT_NE(measured, std::string::npos) << html.substr(table, 3000);
  ASSERT_NE(smith_row, std::string::npos);
  EXPECT_LT(measured, smith_row);
  EXPECT_NE(html.find("(230 %)", measured), std::string::npos) << html.substr(measured, 1500);
  EXPECT_NE(html.find("<td>2: normal, validation_1</td>", measured), std::string::npos);  // the lost cases
  EXPECT_NE(html.find("<td class=\"pass\">yes</td>", measured), std::string::npos);     // tuned usable
  EXPECT_NE(html.find("2 result file(s)"), std::string::npos);
  EXPECT_EQ(html.find("not reported"), std::string::npos);  // the run folders are the compared runs
}

TEST(IndexPageTune, ATuneRunWithoutValidationIsRejectedByPath) {
  const auto folder = Folder("index_page_tune_run_bad");
  WriteOutputs(folder / "run", {{"tune.json", R"({"operating_points": []})"}});
  try {
    html::IndexHtml(folder);
    FAIL() << "no error";
  } catch (const config::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run/tune.json: not a tune.json of dctsync tune (no \"validation\")"),
              std::string::npos)
        << e.what();
  }
}

TEST(IndexPageTune, ATuneJsonWithoutOperatingPointsIsRejectedByName) {
  const auto folder = Folder("index_page_bad_tune");
  WriteOutputs(folder, {{"tune.json", R"({"solver": "nlopt:LN_BOBYQA"})"}});
  try {
    html::IndexHtml(folder);
    FAIL() << "no error";
  } catch (const config::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tune.json of dctsync tune (no \"operating_points\")"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace dctsync::reports

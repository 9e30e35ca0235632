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

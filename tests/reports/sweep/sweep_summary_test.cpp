// summary.json's probabilities: the engagement outcomes and the tooth events as shares of rows with
// their Wilson intervals (values from Wilson's closed form), and no probability for a numeric column
// that happens to hold only 0 and 1.

#include "reports/sweep/sweep_summary.hpp"

#include <gtest/gtest.h>

#include "reports/html/csv_table.hpp"

namespace dctsync::reports {
namespace {

TEST(SweepSummary, ProbabilitiesAreTheOutcomesAndToothEventsOnly) {
  const auto table = html::ParseCsv(
      "case,scenario,status,positive.engaged,positive.dog_teeth.teeth_ratcheted,positive.dog_teeth.bounces,"
      "positive.saturated_time_s\n"
      "0,normal,ok,1,0,0,0\n"
      "1,normal,ok,1,2,3,1\n"
      "2,normal,ok,0,0,1,0\n"
      "3,normal,ok,1,1,0,1\n",
      "results.csv");
  const config::Json summary = SweepSummaryJson(table, config::Json{{"seed", 1}}, {1.0, 4});
  const config::Json& p = summary.at("probabilities");
  // 3 of 4 engaged: Wilson [0.300642, 0.954413]; 2 of 4 with a tooth ratcheted and 2 of 4 bounced:
  // [0.150039, 0.849961].
  EXPECT_DOUBLE_EQ(p.at("positive.engaged_probability").get<double>(), 0.75);
  EXPECT_NEAR(p.at("positive.engaged_wilson95")[0].get<double>(), 0.300642, 1e-6);
  EXPECT_NEAR(p.at("positive.engaged_wilson95")[1].get<double>(), 0.954413, 1e-6);
  EXPECT_DOUBLE_EQ(p.at("positive.clash_probability").get<double>(), 0.5);
  EXPECT_NEAR(p.at("positive.clash_wilson95")[0].get<double>(), 0.150039, 1e-6);
  EXPECT_DOUBLE_EQ(p.at("positive.bounced_probability").get<double>(), 0.5);
  EXPECT_FALSE(p.contains("positive.saturated_time_s_probability"));
  EXPECT_FALSE(p.contains("positive.dog_teeth.teeth_ratcheted_probability"));
  EXPECT_EQ(p.size(), 6u);  // three events, each a share and an interval
}

}  // namespace
}  // namespace dctsync::reports

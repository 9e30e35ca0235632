// `dctsync reproduce` writes every row of docs/reference.md with its verdict.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>
#include <string>

#include "tests/apps/run_dctsync.hpp"

namespace dctsync::testing {
namespace {

// The rows that pass on the built-in defaults (the closing notes and
// docs/studies/2026-12-24-dog-teeth-geometry.md give the physics of the others).
const std::set<std::string> kPassingRows = {"T1", "T2", "T3", "T4", "T5", "T6", "T7", "S1",
                                             "S2", "S4", "S6", "C1", "C2", "V1"};

TEST(ReproduceCommand, WritesEveryReferenceRowInOrder) {
  const std::string out = MakeTempFolder("dctsync_reproduce") + "/out";
  const auto run = RunDctsync({"reproduce", "--out", out});
  const auto j = nlohmann::json::parse(ReadText(out + "/reproduction.json"));
  bool all_pass = true;
  std::vector<std::string> ids;
  for (const auto& row : j["rows"]) {
    ids.push_back(row["id"]);
    for (const char* key : {"quantity", "unit", "thesis", "ours", "tolerance", "pass"}) EXPECT_TRUE(row.contains(key));
    all_pass = all_pass && row["pass"].get<bool>();
  }
  EXPECT_EQ(ids, (std::vector<std::string>{"T1", "T2", "T3", "T4", "T5", "T6", "T7", "S1", "S2", "S3", "S4", "S5",
                                           "S6", "C1", "C2", "D1", "D2", "V1", "P1", "G1", "E1", "Q1"}));
  EXPECT_EQ(j["all_pass"].get<bool>(), all_pass);
  EXPECT_EQ(run.status, all_pass ? 0 : 1) << run.err;  // failing rows are a result the user must see
  // The suite guards reproduction: exactly these rows pass. A commit that earns a new pass, or
  // accepts a new failure with its physics in the closing note, updates the set.
  std::set<std::string> passing;
  for (const auto& row : j["rows"])
    if (row["pass"].get<bool>()) passing.insert(row["id"].get<std::string>());
  EXPECT_EQ(passing, kPassingRows);
  EXPECT_NE(ReadText(out + "/reproduction.md").find("| T4 |"), std::string::npos);

  // The delay-compensation section: every option over the same scenarios; its measured normal
  // case is what `dctsync simulate` measures.
  const auto& dc = j["delay_compensation"];
  for (const char* option : {"measured", "smith", "kalman"}) {
    ASSERT_TRUE(dc.contains(option)) << option;
    EXPECT_EQ(dc[option]["cases"].size(), 11u) << option;
    EXPECT_EQ(dc[option]["requested"], dc["measured"]["requested"]) << option;
    EXPECT_LE(dc[option]["engaged_cleanly"].get<int>(), dc[option]["engaged"].get<int>()) << option;
  }
  const std::string sim_out = MakeTempFolder("dctsync_reproduce_normal") + "/out";
  ASSERT_EQ(RunDctsync({"simulate", "--scenario", "normal", "--out", sim_out}).status, 0);
  const auto metrics = nlohmann::json::parse(ReadText(sim_out + "/metrics.json"));
  const auto& normal = dc["measured"]["cases"][0];
  ASSERT_EQ(normal["scenario"], "normal");
  ASSERT_EQ(normal["engagements"].size(), metrics["engagements"].size());
  for (std::size_t i = 0; i < metrics["engagements"].size(); ++i) {
    const auto& e = metrics["engagements"][i];
    EXPECT_DOUBLE_EQ(normal["engagements"][i]["engagement_time_s"].get<double>(), e["engagement_time_s"].get<double>());
    EXPECT_DOUBLE_EQ(normal["engagements"][i]["sleeve_speed_at_end_stop_m_per_s"].get<double>(),
                     std::abs(e["sleeve_speed_at_end_stop_m_per_s"].get<double>()));
  }
  EXPECT_NE(ReadText(out + "/reproduction.html").find("Delay-compensating feedback"), std::string::npos);
  EXPECT_NE(ReadText(out + "/reproduction.md").find("| kalman |"), std::string::npos);
}

}  // namespace
}  // namespace dctsync::testing

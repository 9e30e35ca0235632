// `dctsync simulate` (closed loop and --open-loop), run as a user would.

#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "tests/apps/run_dctsync.hpp"

namespace dctsync::testing {
namespace {

TEST(SimulateCommand, NormalScenarioWritesMetricsAndTraceAndExitsZero) {
  const std::string out = MakeTempFolder("dctsync_sim");
  const auto run = RunDctsync({"simulate", "--scenario", "normal", "--out", out});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto metrics = nlohmann::json::parse(ReadText(out + "/metrics.json"));
  EXPECT_EQ(metrics["status"], "ok");
  EXPECT_EQ(metrics["scenario"], "normal");
  EXPECT_EQ(metrics["dctsync_version"], DCTSYNC_VERSION);
  EXPECT_TRUE(metrics["config"]["plant"].contains("hydraulics"));
  EXPECT_TRUE(metrics.contains("max_pressure_Pa"));
  ASSERT_EQ(metrics["engagements"].size(), 2u);
  for (const char* key : {"gear", "requested_at_s", "engaged", "sync_start_s", "sync_end_s", "sync_time_s",
                          "slip_at_sync_start_rad_per_s", "engaged_at_s", "engagement_time_s",
                          "sleeve_speed_at_sync_m_per_s", "sleeve_speed_at_end_stop_m_per_s", "peak_sync_force_N"})
    EXPECT_TRUE(metrics["engagements"][0].contains(key)) << key;
  EXPECT_EQ(metrics["engagements"][0]["gear"], "positive");
  EXPECT_EQ(metrics["engagements"][1]["gear"], "negative");
  const std::string trace = ReadText(out + "/trace.csv");
  const std::string header = trace.substr(0, trace.find('\n'));
  for (const char* column :
       {"t_s", "state", "gear_request", "fork_position_m", "measured_position_m", "sleeve_position_m",
        "sleeve_velocity_m_per_s", "p1_Pa", "p2_Pa", "p1_req_Pa", "p2_req_Pa", "actuator_force_N", "sync_force_N",
        "detent_force_N", "dogging_force_N", "controller_force_N", "input_speed_rad_per_s", "slip_rad_per_s",
        "slip_positive_rad_per_s", "slip_negative_rad_per_s", "sync_torque_Nm", "drag_torque_Nm",
        "position_reference_m"})
    EXPECT_NE(("," + header + ",").find(std::string(",") + column + ","), std::string::npos) << column;
}

TEST(SimulateCommand, GearThatDoesNotEngageExitsOne) {
  const std::string out = MakeTempFolder("dctsync_sim");
  // A cone without friction cannot synchronize: the blocked sleeve never reaches the gear.
  const auto run = RunDctsync({"simulate", "--out", out, "--set", "scenario.truth.factors.cone_friction=0.001",
                               "--set", "scenario.duration_s=0.5"});
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_NE(run.err.find("did not engage"), std::string::npos) << run.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/metrics.json"));
}

TEST(SimulateCommand, UnknownScenarioExitsTwoNamingItAndListingTheNames) {
  const std::string out = MakeTempFolder("dctsync_sim");
  const auto run = RunDctsync({"simulate", "--scenario", "frozen", "--out", out});
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("frozen"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("cold_negative_slip"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/metrics.json"));
}

TEST(SimulateCommand, GearScheduleNotIncreasingExitsTwoNamingTheField) {
  const std::string out = MakeTempFolder("dctsync_sim");
  const auto run = RunDctsync({"simulate", "--out", out, "--set", "scenario.gear_requests[1].time_s=0.05"});
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("scenario.gear_requests[1].time_s"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/metrics.json"));
}

TEST(SimulateCommand, OpenLoopStillWorks) {
  const std::string out = MakeTempFolder("dctsync_sim");
  const auto run = RunDctsync({"simulate", "--open-loop", "--out", out});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(nlohmann::json::parse(ReadText(out + "/metrics.json"))["open_loop"], true);
}

TEST(ScenariosCommand, ListsTheChapterFiveCases) {
  const auto run = RunDctsync({"scenarios"});
  ASSERT_EQ(run.status, 0);
  for (const char* name : {"normal", "cold_positive_slip", "cold_negative_slip", "sample_time_half",
                           "sample_time_double", "detent_none", "detent_wrong", "param_variation_1",
                           "param_variation_2", "param_variation_3", "prediction"})
    EXPECT_NE(run.out.find(name), std::string::npos) << name;
}

}  // namespace
}  // namespace dctsync::testing

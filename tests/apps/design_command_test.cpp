// `dctsync design` as a user runs it: defaults, a user plant, and bad input.

#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "tests/apps/run_dctsync.hpp"

namespace dctsync::testing {
namespace {

TEST(DesignCommand, DefaultsWriteTheContractFiles) {
  const std::string out = MakeTempFolder("dctsync_design") + "/out";
  const auto run = RunDctsync({"design", "--out", out});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto j = nlohmann::json::parse(ReadText(out + "/design.json"));
  EXPECT_EQ(j["dctsync_version"], DCTSYNC_VERSION);
  EXPECT_TRUE(j["config"].contains("plant"));
  EXPECT_DOUBLE_EQ(j["sample_time_s"].get<double>(), 3.125e-3);
  EXPECT_DOUBLE_EQ(j["plant"]["continuous"]["input_delay_s"].get<double>(), 6.5e-3);
  EXPECT_EQ(j["plant"]["discrete"]["delay_samples"].get<int>(), 2);
  for (const char* loop : {"PID", "PD"}) {
    const auto& l = j["loops"][loop];
    for (const char* key : {"K", "Ki_per_s", "Kd_s", "k_max", "margins", "step"}) EXPECT_TRUE(l.contains(key)) << key;
    for (const char* key : {"gain_margin", "gain_margin_dB", "phase_margin_deg", "delay_margin_s", "Ms", "Mt",
                            "gain_crossover_rad_per_s", "phase_crossover_rad_per_s"})
      EXPECT_TRUE(l["margins"].contains(key)) << key;
  }
  EXPECT_TRUE(j["tuning"].contains("ziegler_nichols_step"));
  EXPECT_TRUE(j["integrating_model"].contains("b_m_per_N_s"));
  EXPECT_NE(ReadText(out + "/design.md").find("## Verdict"), std::string::npos);
}

TEST(DesignCommand, UserPlantFromTheContractExample) {
  const std::string folder = MakeTempFolder("dctsync_design");
  WriteText(folder + "/user.json", R"({"design": {"plant": {"num": [24], "den": [1, 6, 11, 6], "input_delay_s": 0.0},
      "domain": "discrete", "sample_time_s": 0.3, "control_delay_samples": 0,
      "controllers": [{"name": "P", "type": "gain", "K": 1.0},
                      {"name": "PID", "type": "pid", "K": 1.0, "Ki_per_s": 0.5, "Kd_s": 0.1}]}})");
  const auto run = RunDctsync({"design", "--config", folder + "/user.json", "--out", folder + "/out"});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto j = nlohmann::json::parse(ReadText(folder + "/out/design.json"));
  EXPECT_NEAR(j["loops"]["P"]["margins"]["gain_margin"].get<double>(), 1.412, 0.005 * 1.412);
  EXPECT_TRUE(j["loops"].contains("PID"));
  EXPECT_TRUE(j["integrating_model"].is_null());
}

struct BadCase {
  const char* set;
  const char* expected;  // a fragment of the message
};

TEST(DesignCommand, BadInputExitsTwoAndWritesNothing) {
  const std::string folder = MakeTempFolder("dctsync_design");
  WriteText(folder + "/user.json", R"({"design": {"plant": {"num": [1], "den": [1, 1]}, "sample_time_s": 0.1,
      "controllers": [{"name": "P", "type": "gain", "K": 1.0}]}})");
  const std::vector<BadCase> cases = {
      {"design.plant.den=[5]", "degree 0"},
      {"design.plant.den=[0, 1, 1]", "design.plant.den[0] = 0; leading coefficient must be nonzero"},
      {"design.plant.num=[1, 0, 0]", "must be proper"},
      {"design.plant.num=[1e999]", "must be a finite number"},
      {"design.plant.input_delay_s=-0.1", "design.plant.input_delay_s = -0.1 s; must be >= 0"},
      {"design.sample_time_s=0", "design.sample_time_s = 0 s; must be finite, > 0"},
      {"design.controllers[0].type=pidd", "unknown value 'pidd'"},
      {"design.controllers[0].gain=2", "unknown key (did you mean"},
      {"design.controllers[0].K=\"one\"", "expected a number"},
      {"design.controllers[0].Ki_per_s=0.5", "must be 0 for a controller without integral action"},
  };
  for (const auto& c : cases) {
    const std::string out = folder + "/out";
    const auto run = RunDctsync({"design", "--config", folder + "/user.json", "--set", c.set, "--out", out});
    EXPECT_EQ(run.status, 2) << c.set;
    EXPECT_NE(run.err.find(c.expected), std::string::npos) << c.set << ": " << run.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.set;
  }
}

}  // namespace
}  // namespace dctsync::testing

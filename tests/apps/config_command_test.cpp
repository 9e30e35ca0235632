// `dctsync config` and the shared options, run as a user would.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/apps/run_dctsync.hpp"

namespace dctsync::testing {
namespace {

TEST(ConfigCommand, DumpPrintsEveryFieldAndAppliesSetLast) {
  const auto run = RunDctsync({"config", "--dump", "--set", "plant.hydraulics.delay_s=0.008"});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto dumped = nlohmann::json::parse(run.out);
  EXPECT_DOUBLE_EQ(dumped["plant"]["hydraulics"]["delay_s"].get<double>(), 0.008);
  EXPECT_DOUBLE_EQ(dumped["controller"]["sample_time_s"].get<double>(), 3.125e-3);
  EXPECT_TRUE(dumped.contains("seed"));
}

TEST(ConfigCommand, ConfigFileIsMergedOntoTheBaseline) {
  const std::string folder = MakeTempFolder("dctsync_cfg");
  WriteText(folder + "/c.json", R"({"scenario": {"oil_temperature_C": 10}})");
  const auto run = RunDctsync({"config", "--dump", "--config", folder + "/c.json"});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto dumped = nlohmann::json::parse(run.out);
  EXPECT_DOUBLE_EQ(dumped["scenario"]["oil_temperature_C"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(dumped["plant"]["fork"]["mass_kg"].get<double>(), 0.30);
}

TEST(ConfigCommand, BadInputExitsTwoNamingFileFieldValueAndRule) {
  const std::string folder = MakeTempFolder("dctsync_cfg");
  WriteText(folder + "/bad.json", R"({"plant": {"fork": {"mass_kg": -0.4}}})");
  const auto run = RunDctsync({"config", "--dump", "--config", folder + "/bad.json"});
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(run.out.empty());
  EXPECT_NE(run.err.find(folder + "/bad.json: plant.fork.mass_kg = -0.4 kg; must be > 0"), std::string::npos) << run.err;

  const auto missing = RunDctsync({"config", "--config", folder + "/absent.json"});
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("absent.json: cannot open"), std::string::npos) << missing.err;

  const auto unknown_option = RunDctsync({"config", "--frobnicate"});
  EXPECT_EQ(unknown_option.status, 2);
}

TEST(Cli, VersionAndHelp) {
  const auto version = RunDctsync({"--version"});
  EXPECT_EQ(version.status, 0);
  EXPECT_NE(version.out.find("dctsync " DCTSYNC_VERSION), std::string::npos);
  const auto help = RunDctsync({"--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("design"), std::string::npos);
  EXPECT_EQ(RunDctsync({}).status, 2);  // a command is required
}

}  // namespace
}  // namespace dctsync::testing

// `dctsync calibrate`, run as a user would: a simulated trace.csv is itself a valid log, the fit
// finds the hidden delay, calibrated_config.json drives `simulate`, and every bad log or
// parameter exits 2 naming what is wrong, with nothing written.

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include <nlohmann/json.hpp>

#include "tests/apps/run_dctsync.hpp"

namespace dctsync::testing {
namespace {

using nlohmann::json;

const char* const kTruth = R"({"plant": {"hydraulics": {"delay_s": 0.008}, "fork": {"viscous_friction_N_s_per_m": 250}},
  "simulation": {"trace_interval_s": 0.001},
  "scenario": {"duration_s": 0.3, "gear_requests": [],
               "pressure_profile": {"t_s": [0, 0.02, 0.04, 0.15, 0.17, 0.3],
                                    "p1_req_Pa": [0, 2.6e5, 0, 0, 0, 0], "p2_req_Pa": [0, 0, 0, 3.0e5, 0, 0]}}})";

// A calibrate config for `log`, fitting p1 and y1 (quantised to 0.01 mm by the default sensor).
json CalibrateConfig(const std::string& log) {
  return json::parse(R"({"calibrate": {
    "experiments": [{"file": ")" + log + R"(", "kind": "open_loop", "fit": ["p1_Pa", "measured_position_m"],
                     "noise": {"p1_Pa": 2000, "measured_position_m": 1e-6},
                     "resolution": {"measured_position_m": 1e-5}}],
    "parameters": [{"path": "plant.hydraulics.delay_s", "min": 0.003, "max": 0.012},
                   {"path": "plant.fork.viscous_friction_N_s_per_m", "min": 100, "max": 400, "log": true}],
    "solver": {"multi_start": 1, "max_evaluations": 400}}})");
}

// Simulates the truth in open loop into `folder`/truth and returns its trace.csv.
std::string SimulatedLog(const std::string& folder) {
  WriteText(folder + "/truth.json", kTruth);
  const auto sim = RunDctsync({"simulate", "--open-loop", "--config", folder + "/truth.json", "--out", folder + "/truth"});
  EXPECT_EQ(sim.status, 0) << sim.err;
  return folder + "/truth/trace.csv";
}

TEST(CalibrateCommand, FitsTheHiddenDelayFromASimulatedTraceAndWritesItsResults) {
  const std::string folder = MakeTempFolder("dctsync_calibrate");
  const std::string log = SimulatedLog(folder);
  WriteText(folder + "/calibrate.json", CalibrateConfig(log).dump());
  const auto run = RunDctsync({"calibrate", "--config", folder + "/calibrate.json", "--out", folder + "/out"});
  ASSERT_EQ(run.status, 0) << run.err;
  const json result = json::parse(ReadText(folder + "/out/calibrate.json"));
  EXPECT_EQ(result["dctsync_version"], DCTSYNC_VERSION);
  EXPECT_TRUE(result["config"].contains("calibrate"));
  const json& delay = result["estimates"]["plant.hydraulics.delay_s"];
  for (const char* key : {"value", "std_error", "ci95", "identifiable"}) EXPECT_TRUE(delay.contains(key)) << key;
  EXPECT_NEAR(delay["value"].get<double>(), 0.008, 2e-4);
  EXPECT_TRUE(delay["identifiable"].get<bool>());
  EXPECT_NEAR(result["estimates"]["plant.fork.viscous_friction_N_s_per_m"]["value"].get<double>(), 250.0, 10.0);
  for (const char* key : {"correlation", "singular_values", "unidentifiable", "experiments", "holdout", "solver", "wall_s", "seed"})
    EXPECT_TRUE(result.contains(key)) << key;
  EXPECT_EQ(result["correlation"].size(), 2u);
  const json& p1 = result["experiments"][0]["signals"]["p1_Pa"];
  EXPECT_LT(p1["rms_after"].get<double>(), 0.2 * p1["rms_before"].get<double>());
  EXPECT_TRUE(std::filesystem::exists(folder + "/out/calibrate.html"));

  const json leaves = json::parse(ReadText(folder + "/out/calibrated_config.json"));
  EXPECT_EQ(leaves.size(), 1u);
  EXPECT_EQ(leaves["plant"].size(), 2u);
  EXPECT_EQ(leaves["plant"]["hydraulics"].size(), 1u);
  const auto dump = RunDctsync({"config", "--dump", "--config", folder + "/out/calibrated_config.json"});
  ASSERT_EQ(dump.status, 0) << dump.err;
  EXPECT_EQ(json::parse(dump.out)["plant"]["hydraulics"]["delay_s"], leaves["plant"]["hydraulics"]["delay_s"]);
  const auto simulate = RunDctsync({"simulate", "--config", folder + "/out/calibrated_config.json", "--out", folder + "/sim"});
  EXPECT_EQ(simulate.status, 0) << simulate.err;
}

// Runs calibrate on `log_text` with the config patched by `patch(log path)` and returns its stderr
// after checking the exit status 2 and that nothing was written.
std::string BadInputError(const std::string& log_text, const std::function<json(const std::string&)>& patch = {}) {
  const std::string folder = MakeTempFolder("dctsync_calibrate_bad");
  WriteText(folder + "/rig.csv", log_text);
  json config = CalibrateConfig(folder + "/rig.csv");
  if (patch) config.merge_patch(patch(folder + "/rig.csv"));
  WriteText(folder + "/calibrate.json", config.dump());
  const auto run = RunDctsync({"calibrate", "--config", folder + "/calibrate.json", "--out", folder + "/out"});
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_FALSE(std::filesystem::exists(folder + "/out")) << "written despite bad input";
  return run.err;
}

const char* const kGoodLog = "t_s,p1_req_Pa,p2_req_Pa,p1_Pa,measured_position_m\n0,0,0,0,0\n0.001,1e5,0,0,0\n0.002,0,0,1e4,0\n";

TEST(CalibrateCommand, BadLogsExitTwoNamingFileLineColumnAndRule) {
  EXPECT_NE(BadInputError("").find("rig.csv: line 1: the file is empty"), std::string::npos);
  std::string e = BadInputError("t_s,p1_req_Pa,p2_req_Pa,p1_Pa,measured_positon_m\n0,0,0,0,0\n0.001,0,0,0,0\n");
  EXPECT_NE(e.find("rig.csv: line 1 (header): no column 'measured_position_m'"), std::string::npos) << e;
  e = BadInputError("t_s,p1_req_Pa,p2_req_Pa,p1_Pa,measured_position_m\n0,0,0,0,0\n0.001,0,0,0,0\n0.0005,0,0,0,0\n");
  EXPECT_NE(e.find("rig.csv: line 4, column 1 ('t_s'): t = 0.0005 s is not after the previous row's 0.001 s; time must increase strictly"),
            std::string::npos) << e;
  e = BadInputError(kGoodLog, [](const std::string&) { return json{{"calibrate", {{"experiments", {{{"file", ""}}}}}}}; });
  EXPECT_NE(e.find("calibrate.experiments[0].file: is empty"), std::string::npos) << e;
}

TEST(CalibrateCommand, BadUnitsAndColumnMapsExitTwo) {
  auto with_experiment = [](const char* key, json value) {
    return [key, value](const std::string& log) {
      json experiment = CalibrateConfig(log)["calibrate"]["experiments"][0];
      experiment[key] = value;
      return json{{"calibrate", {{"experiments", {experiment}}}}};
    };
  };
  std::string e = BadInputError(kGoodLog, with_experiment("units", {{"p1_Pa", "psi"}}));
  EXPECT_NE(e.find("column 4 ('p1_Pa'): calibrate.experiments[0].units.p1_Pa = \"psi\"; the unit does not parse for p1_Pa; "
                   "expected one of Pa, kPa, MPa, bar"),
            std::string::npos) << e;
  e = BadInputError(kGoodLog, with_experiment("columns", {{"p1_Pa_", "p1"}}));
  EXPECT_NE(e.find("calibrate.experiments[0].columns.p1_Pa_: unknown key (did you mean 'p1_Pa'?)"), std::string::npos) << e;
}

TEST(CalibrateCommand, BadParametersExitTwo) {
  auto with_parameter = [](json p) {
    return [p](const std::string&) { return json{{"calibrate", {{"parameters", {p}}}}}; };
  };
  std::string e = BadInputError(kGoodLog, with_parameter({{"path", "plant.fork.friction_N"}, {"min", 0}, {"max", 1}}));
  EXPECT_NE(e.find("calibrate.parameters[0].path = \"plant.fork.friction_N\"; no such configuration field"), std::string::npos) << e;
  e = BadInputError(kGoodLog, with_parameter({{"path", "plant.sleeve.detent"}, {"min", 0}, {"max", 1}}));
  EXPECT_NE(e.find("the field is not numeric"), std::string::npos) << e;
  e = BadInputError(kGoodLog, with_parameter({{"path", "plant.hydraulics.delay_s"}, {"min", 0.007}, {"max", 0.01}}));
  EXPECT_NE(e.find("the nominal value of plant.hydraulics.delay_s = 0.0065 is outside [min, max] = [0.007, 0.01]"),
            std::string::npos) << e;
  e = BadInputError(kGoodLog, with_parameter({{"path", "plant.hydraulics.delay_s"}, {"min", 0.01}, {"max", 0.003}}));
  EXPECT_NE(e.find("calibrate.parameters[0].min = 0.01; must be < max (0.003)"), std::string::npos) << e;
}

}  // namespace
}  // namespace dctsync::testing

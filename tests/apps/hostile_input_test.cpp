// Inputs that ask for absurd work or are ambiguous: each is refused with exit 2 within seconds,
// the message naming the limit or the rule, and nothing is written.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/apps/run_dctsync.hpp"

namespace dctsync::testing {
namespace {

// The longest a refusal may take (reading a 10⁷-element JSON list is the slowest).
#if defined(__SANITIZE_ADDRESS__)
constexpr double kRefusalBudget_s = 60.0;
#else
constexpr double kRefusalBudget_s = 20.0;
#endif

struct Refusal {
  RunResult run;
  double wall_s;
};

Refusal TimedRun(const std::vector<std::string>& arguments, const std::string& folder) {
  const auto start = std::chrono::steady_clock::now();
  RunResult run = RunDctsync(arguments, folder);
  return {std::move(run), std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

// Runs `command` with the arguments in a fresh folder and checks the refusal.
void ExpectRefused(const std::string& command, std::vector<std::string> arguments, const std::string& message,
                   const std::string& folder = MakeTempFolder("dctsync_hostile")) {
  arguments.insert(arguments.begin(), command);
  arguments.insert(arguments.end(), {"--out", folder + "/out"});
  const Refusal r = TimedRun(arguments, folder);
  EXPECT_EQ(r.run.status, 2) << command << ": " << r.run.err;
  EXPECT_NE(r.run.err.find(message), std::string::npos) << command << ": " << r.run.err;
  EXPECT_LT(r.wall_s, kRefusalBudget_s) << command << ": " << r.run.err;
  EXPECT_FALSE(std::filesystem::exists(folder + "/out") && !std::filesystem::is_empty(folder + "/out"))
      << command << " wrote output for refused input";
}

TEST(HostileInput, AKeyGivenTwiceNamesTheKeyAndBothLines) {
  const std::string folder = MakeTempFolder("dctsync_hostile");
  WriteText(folder + "/twice.json", "{\"plant\": {\n  \"fork\": {\n    \"mass_kg\": 0.3,\n    \"mass_kg\": 0.4\n  }\n}}\n");
  ExpectRefused("config", {"--dump", "--config", folder + "/twice.json"},
                "twice.json:4: plant.fork.mass_kg: key 'mass_kg' given twice in one object (lines 3 and 4)", folder);
  // The same rule for a --set value that is a JSON object.
  ExpectRefused("config", {"--dump", "--set", R"(design.plant={"num": [1], "num": [2]})"}, "key 'num' given twice");
}

TEST(HostileInput, JsonNested100000DeepIsRefusedNamingTheLimit) {
  const std::string folder = MakeTempFolder("dctsync_hostile");
  WriteText(folder + "/deep.json", "{\"plant\": " + std::string(100000, '[') + std::string(100000, ']') + "}");
  ExpectRefused("config", {"--dump", "--config", folder + "/deep.json"}, "the limit on JSON nesting depth", folder);
}

TEST(HostileInput, ATwoGigabyteFileIsRefusedWithoutReadingIt) {
  const std::string folder = MakeTempFolder("dctsync_hostile");
  std::ofstream(folder + "/huge.json").close();
  std::filesystem::resize_file(folder + "/huge.json", std::uintmax_t{2} << 30);  // sparse: no disk used
  ExpectRefused("config", {"--dump", "--config", folder + "/huge.json"}, "the input-file size limit", folder);
}

TEST(HostileInput, HugeOrEndlessCalibrationLogsAreRefusedNamingTheLimit) {
  const std::string folder = MakeTempFolder("dctsync_hostile");
  const auto experiment = [&](const std::string& file) {
    return "calibrate.experiments=[{\"file\": \"" + folder + "/" + file +
           R"(", "fit": ["measured_position_m"], "noise": {"measured_position_m": 1e-5}}])";
  };
  std::ofstream(folder + "/huge.csv").close();
  std::filesystem::resize_file(folder + "/huge.csv", std::uintmax_t{2} << 30);  // sparse: no disk used
  ExpectRefused("calibrate", {"--set", experiment("huge.csv")}, "the input-file size limit", folder);
  WriteText(folder + "/endless.csv", "t_s,p1_req_Pa,p2_req_Pa,measured_position_m\n0,0,0,0\n1e9,0,0,0\n");
  ExpectRefused("calibrate", {"--set", experiment("endless.csv")}, "must be <= 3600 s (the limit on a log's duration", folder);
  WriteText(folder + "/long.csv", "t_s,p1_req_Pa,p2_req_Pa,measured_position_m\n0,0,0,0\n1000,0,0,0\n");
  ExpectRefused("calibrate",
                {"--set", experiment("long.csv"), "--set", "simulation.max_step_s=1e-9", "--set", "scenario.duration_s=0.05"},
                "the limit on simulation steps", folder);
}

TEST(HostileInput, AbsurdSimulationsAreRefusedNamingTheLimit) {
  ExpectRefused("simulate", {"--set", "simulation.trace_interval_s=1e-15"}, "the limit on trace rows");
  ExpectRefused("simulate", {"--set", "scenario.duration_s=1e9"}, "must be finite, > 0 and <= 3600");
  ExpectRefused("simulate", {"--set", "simulation.max_step_s=1e-15", "--set", "scenario.duration_s=3000"},
                "the limit on simulation steps");
}

TEST(HostileInput, AbsurdStudiesAreRefusedNamingTheLimit) {
  ExpectRefused("tune", {"--set", "tune.monte_carlo_draws=1000000000"}, "tune.monte_carlo_draws = ");
  ExpectRefused("tune", {"--set", "tune.monte_carlo_draws=1000000000"}, "<= 10000");
  const std::string axis = R"({"path": "plant.fork.mass_kg", "min": 0.2, "max": 0.4, "count": 10000})";
  const std::string grid = R"(sweep={"mode": "grid", "axes": [)" + axis + "," +
                           R"({"path": "plant.sleeve.mass_kg", "min": 0.2, "max": 0.4, "count": 10000},)" +
                           R"({"path": "plant.hydraulics.delay_s", "min": 0.004, "max": 0.009, "count": 10000}]})";
  ExpectRefused("sweep", {"--set", grid}, "the limit on sweep cases");
  ExpectRefused("sweep", {"--set", "sweep.cases=1000000000000"}, "sweep.cases = 1000000000000 (number); expected an integer between");
}

TEST(HostileInput, HugeTablesAreRefusedNamingTheLimit) {
  const std::string folder = MakeTempFolder("dctsync_hostile");
  std::string positions = "[", forces = "[";
  for (int i = 0; i < 10000000; ++i) {
    positions += (i ? "," : "") + std::to_string(i);
    forces += i ? ",0" : "0";
  }
  WriteText(folder + "/detent.json", R"({"plant": {"sleeve": {"detent": {"positions_m": )" + positions +
                                         "], \"forces_N\": " + forces + "]}}}}");
  ExpectRefused("simulate", {"--config", folder + "/detent.json"},
                "plant.sleeve.detent.positions_m has 10000000 elements; must have at most 10000", folder);
  std::string den = "[1";
  for (int i = 0; i < 10000; ++i) den += ",1";
  ExpectRefused("design", {"--set", R"(design.plant={"num": [1], "den": )" + den + "]}", "--set", "design.domain=continuous"},
                "design.plant.den has 10001 elements; must have at most 101");
}

// The issue's example: a continuous PID on a 1 ms lag with 20 s of input delay (the delay phase
// turns through 2·10⁶ rad below 100× the lag's corner) took 10 s and 370 MB, with 200 s 110 s and
// 3.4 GB; both are refused at once. A neutral-type loop (|L(j∞)| = K·K_d/0.001 = 10 > 1 with a
// delay: unstable for any delay) within the limit is analysed in seconds and found unstable.
TEST(HostileInput, LongDelaysOfContinuousLoopsAreBounded) {
  for (const char* delay : {"20", "200"})
    ExpectRefused("design",
                  {"--set", std::string(R"(design.plant={"num": [1], "den": [0.001, 1], "input_delay_s": )") + delay + "}",
                   "--set", "design.domain=continuous", "--set",
                   R"(design.controllers=[{"name": "PID", "type": "pid", "K": 1, "Ki_per_s": 1, "Kd_s": 0.0001}])"},
                  "the limit on delay × bandwidth of a continuous analysis");
  const std::string folder = MakeTempFolder("dctsync_hostile");
  const Refusal neutral = TimedRun({"design", "--out", folder + "/out", "--set",
                               R"(design.plant={"num": [1], "den": [0.001, 1], "input_delay_s": 0.05})", "--set",
                               "design.domain=continuous", "--set",
                               R"(design.controllers=[{"name": "PID", "type": "pid", "K": 1, "Ki_per_s": 1, "Kd_s": 0.01}])"},
                              folder);
  EXPECT_LT(neutral.wall_s, kRefusalBudget_s) << neutral.run.err;
  ASSERT_LE(neutral.run.status, 1) << neutral.run.err;
  const auto design = nlohmann::json::parse(ReadText(folder + "/out/design.json"));
  EXPECT_FALSE(design["loops"]["PID"]["closed_loop_stable"].get<bool>());
}

}  // namespace
}  // namespace dctsync::testing

// `dctsync design` against an independent implementation of the same discrete-loop analysis in
// NumPy/SciPy (bench/python/scipy_loop_analysis.py: ZOH with the fractional delay from one matrix
// exponential, k_max by bisection on np.roots, crossovers by brentq on a 2000-point grid, Ms/Mt by
// a bounded search). The two share no code: agreement checks the ZOH, the exact k_max, the margins
// and the peaks of dctsync against a second derivation. python3-scipy comes from scripts/setup.sh.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/apps/run_dctsync.hpp"

namespace dctsync::testing {
namespace {

// Returns the standard output of `command` and sets `status` to its exit status.
std::string Capture(const std::string& command, int& status) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  if (!pipe) return out;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe.get())) out.append(buffer, n);
  status = pclose(pipe.release());
  return out;
}

// Runs both analyses of the loop in `config` and compares what both report.
void ExpectSameAnalysis(const std::string& name, const nlohmann::json& config) {
  SCOPED_TRACE(name);
  const std::string dir = MakeTempFolder("dctsync_scipy_" + name);
  const std::string file = dir + "/loop.json";
  WriteText(file, config.dump());
  const auto run = RunDctsync({"design", "--config", file, "--out", dir + "/out"});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto ours = nlohmann::json::parse(ReadText(dir + "/out/design.json"))["loops"]["PID"];
  const int step_samples = static_cast<int>(ours["step_response"]["y"].size());
  int status = -1;
  const std::string script = std::string(DCTSYNC_SOURCE_DIR) + "/bench/python/scipy_loop_analysis.py";
  const std::string text = Capture("/usr/bin/python3 " + script + " " + file + " 1 " + std::to_string(step_samples), status);
  ASSERT_EQ(status, 0) << "scipy_loop_analysis.py failed (python3-scipy is installed by scripts/setup.sh): " << text;
  const auto theirs = nlohmann::json::parse(text);

  // bisection and brentq stop at relative 1e-9 and ~1e-12; the grid maxima are refined to 1e-10 rad/s.
  auto same = [](double a, double b, double rel) { return std::fabs(a - b) <= rel * std::fabs(b); };
  const auto& m = ours["margins"];
  EXPECT_PRED3(same, ours["k_max"].get<double>(), theirs["k_max"].get<double>(), 2e-9);
  EXPECT_PRED3(same, m["phase_margin_deg"].get<double>(), theirs["phase_margin_deg"].get<double>(), 1e-9);
  EXPECT_PRED3(same, m["gain_margin_dB"].get<double>(), theirs["gain_margin_dB"].get<double>(), 1e-9);
  EXPECT_PRED3(same, m["gain_crossover_rad_per_s"].get<double>(), theirs["gain_crossover_rad_per_s"].get<double>(), 1e-9);
  EXPECT_PRED3(same, m["phase_crossover_rad_per_s"].get<double>(), theirs["phase_crossover_rad_per_s"].get<double>(), 1e-9);
  EXPECT_PRED3(same, m["Ms"].get<double>(), theirs["ms"].get<double>(), 1e-9);
  // Mt may peak at ω → 0 (integral action: T(1) = 1), below the low end of the script's grid.
  EXPECT_PRED3(same, m["Mt"].get<double>(), theirs["mt"].get<double>(), 1e-5);
  EXPECT_PRED3(same, ours["step"]["final_value"].get<double>(), 1.0, 1e-12);
}

TEST(DesignScipyCrossCheck, TheBenchmarkDctPlantWithItsFractionalDelay) {
  // bench/design_bench.cpp's plant (τ = 6.5 ms, 2.08 samples at T = 3.125 ms) and PID, as the
  // scipy timing comparison (bench/compare_scipy.sh) analyses it.
  ExpectSameAnalysis("dct", nlohmann::json::parse(ReadText(std::string(DCTSYNC_SOURCE_DIR) + "/bench/python/bench_loop.json")));
}

TEST(DesignScipyCrossCheck, AThirdOrderLagWithADelayOfOneAndAHalfSamples) {
  ExpectSameAnalysis("lag", {{"design",
                              {{"plant", {{"num", {24.0}}, {"den", {1.0, 6.0, 11.0, 6.0}}, {"input_delay_s", 0.45}}},
                               {"domain", "discrete"},
                               {"sample_time_s", 0.3},
                               {"control_delay_samples", 1},
                               {"controllers", {{{"name", "PID"}, {"type", "pid"}, {"K", 0.2},
                                                 {"Ki_per_s", 0.3}, {"Kd_s", 0.1}}}}}}});
}

}  // namespace
}  // namespace dctsync::testing

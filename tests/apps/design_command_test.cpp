// `dctsync design` as a user runs it: defaults, a user plant, and bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <random>

#include <nlohmann/json.hpp>

#include "design/polynomial.hpp"
#include "reports/design/design_html.hpp"
#include "reports/design/design_report.hpp"
#include "sim/analysis/design_study.hpp"
#include "sim/config/config_loader.hpp"
#include "sim/config/input_error.hpp"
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

TEST(DesignCommand, ReportsTheManualControllersForceDelayAgainstTheModel) {
  const std::string out = MakeTempFolder("dctsync_design_td") + "/out";
  ASSERT_EQ(RunDctsync({"design", "--out", out}).status, 0);
  const auto j = nlohmann::json::parse(ReadText(out + "/design.json"));
  // T_ad + T_cd + a_h + μ_a,vf/k_fs of the default plant, assumed when the user gives no value.
  const double identified = 6.5e-3 + 3.125e-3 + 1.5e-3 + 200.0 / 1.0e6;
  EXPECT_NEAR(j["force_delay"]["identified_s"].get<double>(), identified, 1e-15);
  EXPECT_NEAR(j["force_delay"]["assumed_s"].get<double>(), identified, 1e-15);
  const std::string out2 = MakeTempFolder("dctsync_design_td10") + "/out";
  ASSERT_EQ(RunDctsync({"design", "--set", "controller.sync.force_dynamics_delay_s=0.01", "--out", out2}).status, 0);
  const auto k = nlohmann::json::parse(ReadText(out2 + "/design.json"));
  EXPECT_NEAR(k["force_delay"]["assumed_s"].get<double>(), 6.5e-3 + 3.125e-3 + 10e-3, 1e-15);  // the thesis' 10 ms
  EXPECT_NEAR(k["force_delay"]["identified_s"].get<double>(), identified, 1e-15);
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

// A type-1 plant without dead time: every result that can be computed is, and the rules that
// need a dead time say why they do not apply (their L_s would be 0).
TEST(DesignCommand, IntegratingPlantWithoutDelayRunsTheWholeAnalysis) {
  for (const char* domain : {"discrete", "continuous"}) {
    const std::string folder = MakeTempFolder("dctsync_design");
    WriteText(folder + "/f.json", std::string(R"({"design": {"plant": {"num": [2], "den": [1, 3, 2, 0], "input_delay_s": 0.0},
        "domain": ")") + domain + R"(", "sample_time_s": 0.05, "controllers": [{"name": "P", "type": "gain", "K": 1.0}]}})");
    const auto run = RunDctsync({"design", "--config", folder + "/f.json", "--out", folder + "/out"});
    ASSERT_EQ(run.status, 0) << domain << ": " << run.err;
    const auto j = nlohmann::json::parse(ReadText(folder + "/out/design.json"));
    const auto& zn = j["tuning"]["ziegler_nichols_step"];
    EXPECT_FALSE(zn["applicable"].get<bool>());
    EXPECT_NE(zn["reason"].get<std::string>().find("no dead time"), std::string::npos);
    EXPECT_TRUE(zn["K"].is_null());
    EXPECT_TRUE(j["tuning"]["ziegler_nichols_ultimate"]["applicable"].get<bool>());
    EXPECT_DOUBLE_EQ(j["integrating_model"]["L_s"].get<double>(), 0.0);
    const auto& p = j["loops"]["P"];
    EXPECT_TRUE(p["closed_loop_stable"].get<bool>());
    EXPECT_GT(p["disk_margin"]["alpha"].get<double>(), 0.0);
    EXPECT_FALSE(p["stability_region"]["boundary"].empty());
    if (std::string(domain) == "continuous") {
      // 2/(s(s + 1)(s + 2)): s³ + 3s² + 2s + 2K, Routh: k_max = 3.
      EXPECT_NEAR(p["k_max"].get<double>(), 3.0, 1e-9);
    }
    EXPECT_NE(ReadText(folder + "/out/design.html").find("Stabilizing regions"), std::string::npos);
  }
}

// A plant given in z: K·0.1/(z − 0.9)·z^-1 has z² − 0.9z + 0.1K, stable (Jury) iff K < 10.
TEST(DesignCommand, DiscretePlantGivenInZ) {
  const std::string folder = MakeTempFolder("dctsync_design");
  WriteText(folder + "/z.json", R"({"design": {"plant": {"num": [0.1], "den": [1, -0.9], "variable": "z",
      "delay_samples": 1}, "sample_time_s": 0.1, "controllers": [{"name": "P", "type": "gain", "K": 1.0}]}})");
  const auto run = RunDctsync({"design", "--config", folder + "/z.json", "--out", folder + "/out"});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto j = nlohmann::json::parse(ReadText(folder + "/out/design.json"));
  EXPECT_FALSE(j["plant"].contains("continuous"));
  EXPECT_EQ(j["plant"]["discrete"]["delay_samples"].get<int>(), 1);
  EXPECT_NEAR(j["loops"]["P"]["k_max"].get<double>(), 10.0, 1e-9);
  EXPECT_FALSE(j["tuning"]["amigo"]["applicable"].get<bool>());
}

TEST(DesignCommand, ImpossibleDesignCombinationsExitTwo) {
  const std::string folder = MakeTempFolder("dctsync_design");
  WriteText(folder + "/user.json", R"({"design": {"plant": {"num": [1], "den": [1, 1, 0]}, "sample_time_s": 0.1,
      "controllers": [{"name": "C", "type": "pid", "K": 1.0, "Ki_per_s": 0.1, "Kd_s": 0.1}]}})");
  const std::vector<std::vector<std::string>> cases = {
      {"design.plant.variable=\"z\"", "design.domain=\"continuous\"", "design.domain"},
      {"design.plant.variable=\"z\"", "design.plant.input_delay_s=0.01", "design.plant.input_delay_s"},
      {"design.plant.delay_samples=2", "design.domain=\"discrete\"", "design.plant.delay_samples"},
      {"design.plant.num=[1, 0, 1]", "design.domain=\"continuous\"", "design.controllers[0].Kd_s"},
  };
  for (const auto& c : cases) {
    const auto run = RunDctsync({"design", "--config", folder + "/user.json", "--set", c[0], "--set", c[1], "--out",
                                 folder + "/out"});
    EXPECT_EQ(run.status, 2) << c[0] << " " << c[1] << ": " << run.err;
    EXPECT_NE(run.err.find(c[2]), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(folder + "/out"));
  }
}

// Random plants: the JSON a user could write, the study and every report the command writes.
// Any exception other than InputError would be exit status 3.
std::string RandomDesignInput(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto log_uniform = [&](double lo, double hi) { return std::pow(10.0, std::log10(lo) + u(rng) * std::log10(hi / lo)); };
  const bool z_plant = rng() % 8 == 0;
  const double T = log_uniform(1e-3, 1.0);
  auto roots = [&](int count, bool unit_circle, int integrators) {
    std::vector<std::complex<double>> r(static_cast<std::size_t>(integrators), unit_circle ? 1.0 : 0.0);
    while (static_cast<int>(r.size()) < count) {
      const double scale = unit_circle ? 1.0 : log_uniform(1e-2, 1e2);
      const double re = unit_circle ? u(rng) * 2.4 - 1.2 : scale * (u(rng) < 0.2 ? u(rng) : -u(rng));
      if (count - static_cast<int>(r.size()) >= 2 && rng() % 2) {
        const double im = unit_circle ? u(rng) : scale * u(rng) * 3;
        r.emplace_back(re, im);
        r.emplace_back(re, -im);
      } else {
        r.emplace_back(re, 0.0);
      }
    }
    return r;
  };
  const int n = 1 + static_cast<int>(rng() % 8);
  const int integrators = static_cast<int>(rng() % std::min(3, n + 1));
  const int m = static_cast<int>(rng() % (n + 1));
  nlohmann::json den = design::Polynomial::FromRoots(roots(n, z_plant, integrators)).Descending();
  auto num_poly = design::Polynomial::FromRoots(roots(m, z_plant, 0));
  const double gain = (rng() % 2 ? 1 : -1) * log_uniform(1e-4, 1e4);
  nlohmann::json num = (gain * num_poly).Descending();
  nlohmann::json plant = {{"num", num}, {"den", den}};
  if (z_plant) {
    plant["variable"] = "z";
    plant["delay_samples"] = rng() % 4;
  } else {
    const int kind = static_cast<int>(rng() % 3);
    plant["input_delay_s"] = kind == 0 ? 0.0 : kind == 1 ? T * static_cast<double>(rng() % 3) : u(rng) * 3 * T;
  }
  nlohmann::json controllers = nlohmann::json::array();
  const char* types[] = {"gain", "pi", "pd", "pid"};
  for (int i = 0, count = 1 + static_cast<int>(rng() % 2); i < count; ++i) {
    const std::string type = types[rng() % 4];
    nlohmann::json c = {{"name", "C" + std::to_string(i)}, {"type", type}, {"K", log_uniform(1e-3, 1e3)}};
    if (type == "pi" || type == "pid") c["Ki_per_s"] = log_uniform(1e-3, 1e2);
    if (type == "pd" || type == "pid") c["Kd_s"] = log_uniform(1e-4, 1.0);
    controllers.push_back(c);
  }
  const bool discrete = z_plant || rng() % 3 != 0;
  return nlohmann::json{{"design",
                         {{"plant", plant},
                          {"domain", discrete ? "discrete" : "continuous"},
                          {"sample_time_s", T},
                          {"control_delay_samples", rng() % 3},
                          {"controllers", controllers},
                          {"frequency_points", 10},
                          {"region_points", 8}}}}
      .dump();
}

// 1000 plants by default, in four shards that ctest runs in parallel (continuous loops with long
// delays cost up to seconds each: their margins and Nyquist counts sweep the delay's phase);
// DCTSYNC_DESIGN_PROPERTY_TRIALS sets another total. Shard k takes trials k, k + 4, ... of one
// seeded sequence, so the set of plants does not depend on the sharding.
constexpr int kPropertyShards = 4;

class DesignCommandProperty : public ::testing::TestWithParam<int> {};

TEST_P(DesignCommandProperty, NoDesignInputIsAnInternalError) {
  std::mt19937 rng(14);
  const char* env = std::getenv("DCTSYNC_DESIGN_PROPERTY_TRIALS");
  const int trials = env ? std::atoi(env) : 1000;
  int analysed = 0, rejected = 0, mine = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const std::string input = RandomDesignInput(rng);
    if (trial % kPropertyShards != GetParam()) continue;
    ++mine;
    try {
      config::ResolvedConfig r;
      config::ApplyPatch(config::Json::parse(input), "property", r);
      config::Validate(r.config, "", r.sources);
      const auto study = sim::RunDesignStudy(r.config);
      const auto json = reports::DesignJson(study, r.config);
      reports::DesignMarkdown(study);
      reports::DesignHtml(json);
      ++analysed;
    } catch (const config::InputError&) {
      ++rejected;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "trial " << trial << ": " << e.what() << "\n" << input;
    }
  }
  EXPECT_GT(analysed, mine * 3 / 4);
  std::cout << "analysed " << analysed << ", rejected as input errors " << rejected << "\n";
}

INSTANTIATE_TEST_SUITE_P(Shards, DesignCommandProperty, ::testing::Range(0, kPropertyShards));

}  // namespace
}  // namespace dctsync::testing

// The thesis' linear results (docs/reference.md T1–T6) and the public reference loops, through the
// same analysis `dctsync design` runs.

#include "sim/analysis/design_study.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/config/config_loader.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::sim {
namespace {

const LoopStudy& Loop(const DesignStudy& s, const std::string& name) {
  for (const auto& loop : s.loops)
    if (loop.name == name) return loop;
  throw std::runtime_error("no loop " + name);
}

const TuningRow& Rule(const DesignStudy& s, const std::string& id) {
  for (const auto& row : s.tuning)
    if (row.id == id) return row;
  throw std::runtime_error("no rule " + id);
}

TEST(DesignStudyThesis, ZieglerNicholsSeedMatchesTable45) {
  const auto s = RunDesignStudy(config::Config{});
  const auto& zn = Rule(s, "ziegler_nichols_step").setting;
  EXPECT_NEAR(zn.K, 3.74e4, 0.02 * 3.74e4);       // T1
  EXPECT_NEAR(zn.Ti_s, 1.93e-2, 0.02 * 1.93e-2);  // T2 (erratum 1: the table's K_i column is T_i)
  EXPECT_NEAR(zn.Td_s, 4.81e-3, 0.02 * 4.81e-3);  // T3
}

TEST(DesignStudyThesis, LargestStableGainsMatchFigure46AndSection431) {
  const auto s = RunDesignStudy(config::Config{});
  const auto& pid = Loop(s, "PID").analysis;
  const auto& pd = Loop(s, "PD").analysis;
  ASSERT_TRUE(pid.gain_limit.k_max && pd.gain_limit.k_max);
  EXPECT_NEAR(*pid.gain_limit.k_max, 3.1e4, 0.05 * 3.1e4);  // T4
  EXPECT_NEAR(*pd.gain_limit.k_max, 3.5e4, 0.05 * 3.5e4);   // T5
  EXPECT_LT(*pid.gain_limit.k_max, *pd.gain_limit.k_max);
  // Both loops run at K = 0.3·K̃ with K_i = 1/T_i for the PID and the same K_d.
  EXPECT_DOUBLE_EQ(pid.controller.K, pd.controller.K);
  EXPECT_DOUBLE_EQ(pid.controller.Kd_s, pd.controller.Kd_s);
  EXPECT_DOUBLE_EQ(pd.controller.Ki_per_s, 0.0);
  EXPECT_NEAR(pid.controller.Ki_per_s, 1.0 / 1.925e-2, 1e-9);
  EXPECT_TRUE(pid.closed_loop_stable && pd.closed_loop_stable);
}

TEST(DesignStudyThesis, PidOvershootsFarMoreThanPd) {
  const auto s = RunDesignStudy(config::Config{});
  const auto& pid = Loop(s, "PID").analysis.step.info;
  const auto& pd = Loop(s, "PD").analysis.step.info;
  ASSERT_TRUE(pid.overshoot_pct && pd.overshoot_pct);
  EXPECT_GT(*pid.overshoot_pct, *pd.overshoot_pct + 30.0);  // T6, fig. 4.7
}

TEST(DesignStudyThesis, DiscretePlantIsTheZohOfTheDelayedModel) {
  const auto s = RunDesignStudy(config::Config{});
  ASSERT_TRUE(s.discrete.has_value());
  // T_ad = 6.5 ms = 2 samples + 0.08·T_s: two whole samples of extra delay, the fraction in num.
  EXPECT_EQ(s.discrete->delay_samples, 2);
  EXPECT_EQ(s.control_delay_samples, 1);
  // DC: the ZOH model keeps the free integrator with the same slope b·T_s per sample.
  const double b = s.integrating->model.b;
  const auto& d = *s.discrete;
  const double residue = d.num(1.0) / d.den.Derivative()(1.0);  // lim (z−1)G(z) at z = 1
  EXPECT_NEAR(residue, b * s.sample_time_s, 1e-6 * b * s.sample_time_s);
}

config::Config UserLoops(const std::string& domain) {
  config::ResolvedConfig r;
  config::ApplyPatch(config::Json::parse(R"({"design": {"plant": {"num": [24], "den": [1, 6, 11, 6]},
      "sample_time_s": 0.3, "domain": ")" + domain + R"(",
      "controllers": [{"name": "P", "type": "gain", "K": 1.0}]}})"),
                     "test", r);
  config::Validate(r.config, "", r.sources);
  return r.config;
}

TEST(DesignStudyUserPlant, OctaveMarginReferences) {
  // GNU Octave control package margin test (docs/reference.md), within 0.5%.
  const auto continuous = RunDesignStudy(UserLoops("continuous"));
  const auto& mc = Loop(continuous, "P").analysis.margins;
  EXPECT_NEAR(*mc.gain_margin, 2.50, 0.005 * 2.50);
  EXPECT_NEAR(*mc.phase_crossover_rad_per_s, 3.317, 0.005 * 3.317);
  EXPECT_NEAR(*mc.phase_margin_deg, 35.43, 0.005 * 35.43);
  EXPECT_NEAR(*mc.gain_crossover_rad_per_s, 2.064, 0.005 * 2.064);
  const auto discrete = RunDesignStudy(UserLoops("discrete"));
  const auto& md = Loop(discrete, "P").analysis.margins;
  EXPECT_NEAR(*md.gain_margin, 1.412, 0.005 * 1.412);
  EXPECT_NEAR(*md.phase_margin_deg, 18.60, 0.005 * 18.60);
  // P control: k_max equals the gain margin.
  EXPECT_NEAR(*Loop(discrete, "P").analysis.gain_limit.k_max, *md.gain_margin, 1e-6);
  // No free integrator: only the ultimate-cycle rule applies; the others say why not.
  EXPECT_FALSE(discrete.integrating.has_value());
  for (const auto& row : discrete.tuning) {
    EXPECT_EQ(row.applicable, row.id == "ziegler_nichols_ultimate") << row.id;
    EXPECT_EQ(row.reason.empty(), row.applicable) << row.id;
  }
  EXPECT_NEAR(discrete.ultimate->Ku, 1.412, 0.005 * 1.412);
}

// The Kalman loop of `dctsync design` on the defaults: present for each loop of the
// transport model, stable, its S and T at the plant input add to one; the model's delay error
// (design.kalman_model_delay_factor) changes it and a user plant has none.
TEST(DesignStudyPredictors, KalmanLoopOfTheTransportModelAndItsDelayError) {
  auto study_with = [](std::vector<std::string> sets) {
    return RunDesignStudy(config::ResolveConfig({std::nullopt, std::nullopt, std::move(sets)}, BuiltinScenarioPatch).config);
  };
  const DesignStudy nominal = study_with({});
  for (const char* name : {"PID", "PD"}) {
    const LoopStudy& loop = Loop(nominal, name);
    ASSERT_TRUE(loop.kalman && loop.smith) << name;
    EXPECT_TRUE(loop.kalman->closed_loop_stable) << name;
    const auto& st = loop.kalman->sensitivities;
    ASSERT_FALSE(st.sensitivity.value.empty());
    for (std::size_t i = 0; i < st.sensitivity.value.size(); ++i)
      EXPECT_LT(std::abs(st.sensitivity.value[i] + st.complementary.value[i] - 1.0), 1e-9);
    EXPECT_EQ(loop.smith->sensitivities.sensitivity.value.size(), loop.smith->sensitivities.complementary.value.size());
  }
  const DesignStudy late = study_with({"design.kalman_model_delay_factor=1.5"});
  const auto& a = Loop(nominal, "PID").kalman->margins;
  const auto& b = Loop(late, "PID").kalman->margins;
  ASSERT_TRUE(a.phase_margin_deg && b.phase_margin_deg);
  EXPECT_NE(*a.phase_margin_deg, *b.phase_margin_deg);
  // The Smith loop ignores the Kalman factor.
  EXPECT_EQ(*Loop(nominal, "PID").smith->margins.phase_margin_deg, *Loop(late, "PID").smith->margins.phase_margin_deg);
  const DesignStudy user = RunDesignStudy(UserLoops("discrete"));
  for (const auto& loop : user.loops) EXPECT_FALSE(loop.kalman) << loop.name;
}

}  // namespace
}  // namespace dctsync::sim

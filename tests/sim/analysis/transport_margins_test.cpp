// Per-state transport-loop margins agree with the design study and flag an unstable gain set.

#include "sim/analysis/transport_margins.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "design/margins.hpp"
#include "design/pid.hpp"
#include "design/stability.hpp"
#include "design/root_locus.hpp"
#include "design/zoh.hpp"
#include "sim/analysis/design_study.hpp"
#include "sim/config/config_loader.hpp"
#include "sim/model/transport_model.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::sim {
namespace {

config::Config Resolved(std::vector<std::string> sets = {}) {
  return config::ResolveConfig({std::nullopt, std::nullopt, std::move(sets)}, BuiltinScenarioPatch).config;
}

TEST(TransportMargins, BeforeSyncLoopIsTheDesignStudysPidLoop) {
  // K = 0.3·K̃, K_i = 1/T_i, K_d = T_d is exactly the PID loop of section 4.3.1.
  const auto config = Resolved();
  const auto margins = TransportLoopMargins(config.plant, config.controller);
  const auto study = RunDesignStudy(config);
  const auto& pid = study.loops[0].analysis;
  ASSERT_EQ(study.loops[0].name, "PID");
  EXPECT_TRUE(margins[0].stable);
  EXPECT_NEAR(*margins[0].gain_margin_dB, *pid.margins.gain_margin_dB, 1e-6);
  EXPECT_NEAR(*margins[0].phase_margin_deg, *pid.margins.phase_margin_deg, 1e-6);
  // The engaging state runs at 0.05·K̃: six times less gain, 15.6 dB more gain margin.
  EXPECT_NEAR(*margins[2].gain_margin_dB - *margins[0].gain_margin_dB, 20.0 * std::log10(6.0), 0.5);
}

TEST(TransportMargins, AGainAboveKmaxIsUnstableWithNegativeGainMargin) {
  // k_max of the PID shape is ≈ 3.14e4 (design study); 4e4 must be unstable.
  const auto config = Resolved({"controller.transport.derive_from_model=false",
                                "controller.transport.after_sync.K_N_per_m=40000",
                                "controller.transport.after_sync.Ki_per_s=51.95",
                                "controller.transport.after_sync.Kd_s=0.0048125"});
  const auto margins = TransportLoopMargins(config.plant, config.controller);
  EXPECT_FALSE(margins[1].stable);
  ASSERT_TRUE(margins[1].gain_margin_dB.has_value());
  EXPECT_LT(*margins[1].gain_margin_dB, 0.0);
}

// With a predictor the tuner constrains the loop the predictor is in: the Smith loop on the
// nominal plant (a perfect model) has the delay-free loop's k_max, and the Kalman state's
// margins are the design study's Kalman loop at the same gains; a measured state is unchanged.
TEST(TransportMargins, PredictorStatesAnalyseTheLoopWithThePredictor) {
  const auto measured = TransportLoopMargins(Resolved().plant, Resolved().controller, {.gain_limits = true});
  const auto config = Resolved({"controller.transport.feedback=smith", "controller.transport.feedback_per_state.after_sync=kalman",
                                "controller.transport.feedback_per_state.engaging=measured"});
  const auto margins = TransportLoopMargins(config.plant, config.controller, {.gain_limits = true});
  ASSERT_EQ(margins.size(), 4u);
  EXPECT_EQ(margins[0].feedback, TransportFeedback::kSmith);
  EXPECT_EQ(margins[1].feedback, TransportFeedback::kKalman);
  EXPECT_EQ(margins[2].feedback, TransportFeedback::kMeasured);

  const double ts = config.controller.sample_time_s;
  design::TransferFunction g0 = TransportModel(config.plant);
  g0.input_delay_s = 0.0;
  const auto delay_free = design::LargestStableGain(
      design::Series(design::DiscretePid({1.0, margins[0].Ki_per_s, margins[0].Kd_s}, ts), design::Discretize(g0, ts)));
  ASSERT_TRUE(margins[0].k_max && delay_free.k_max && measured[0].k_max);
  EXPECT_NEAR(*margins[0].k_max, *delay_free.k_max, 1e-6 * *delay_free.k_max);
  EXPECT_GT(*margins[0].k_max, 2.0 * *measured[0].k_max);
  EXPECT_TRUE(margins[0].stable);

  const auto study = RunDesignStudy(config);  // its PID loop has the after_sync gains (0.3·K̃)
  ASSERT_TRUE(study.loops[0].kalman);
  const auto& kalman = *study.loops[0].kalman;
  EXPECT_NEAR(margins[1].K_N_per_m, study.loops[0].analysis.controller.K, 1e-9 * margins[1].K_N_per_m);
  EXPECT_EQ(margins[1].stable, kalman.closed_loop_stable);
  EXPECT_NEAR(*margins[1].phase_margin_deg, *kalman.margins.phase_margin_deg, 1e-9);
  EXPECT_NEAR(*margins[1].k_max, *kalman.gain_limit.k_max, 1e-9 * *kalman.gain_limit.k_max);
  EXPECT_NE(*margins[1].phase_margin_deg, *measured[1].phase_margin_deg);

  EXPECT_EQ(*margins[2].gain_margin_dB, *measured[2].gain_margin_dB);  // engaging: measured, as before
  EXPECT_EQ(*margins[2].k_max, *measured[2].k_max);
}

// The margins come from the plant part sampled once per loop plant (design::LoopFamily); they
// must be those of the series loop analysed directly, for PID and PD states at random gains.
TEST(TransportMargins, SharedPlantSamplesGiveTheDirectLoopsMargins) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> decades(-1.0, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    config::Config config = Resolved({"controller.transport.derive_from_model=false"});
    StatePid* states[] = {&config.controller.transport.before_sync, &config.controller.transport.after_sync,
                          &config.controller.transport.engaging, &config.controller.transport.disengaging};
    for (StatePid* s : states) {
      s->K_N_per_m = 1.0e4 * std::pow(10.0, 0.6 * decades(rng));
      s->Ki_per_s = trial % 3 == 0 ? 0.0 : 50.0 * std::pow(10.0, decades(rng));
      s->Kd_s = 5e-3 * std::pow(10.0, decades(rng));
    }
    const auto margins = TransportLoopMargins(config.plant, config.controller);
    const double ts = config.controller.sample_time_s;
    const auto plant = TransportLoopPlant(config.plant, ts, config.controller.control_delay_samples);
    design::MarginOptions crossovers;
    crossovers.peaks = false;
    for (std::size_t i = 0; i < 4; ++i) {
      const auto loop = design::Series(design::DiscretePid({states[i]->K_N_per_m, states[i]->Ki_per_s, states[i]->Kd_s}, ts), plant);
      const auto direct = design::ComputeMargins(loop, crossovers);
      SCOPED_TRACE(::testing::Message() << "trial " << trial << " state " << i);
      EXPECT_EQ(margins[i].stable, design::ClosedLoopPoles(loop).size() > 0 &&
                                       std::ranges::all_of(design::ClosedLoopPoles(loop), [](auto p) { return std::abs(p) < 1.0; }));
      for (const auto& [a, b] : {std::pair{margins[i].gain_margin_dB, direct.gain_margin_dB},
                                 std::pair{margins[i].phase_margin_deg, direct.phase_margin_deg},
                                 std::pair{margins[i].delay_margin_s, direct.delay_margin_s}}) {
        ASSERT_EQ(a.has_value(), b.has_value());
        if (a) {
          EXPECT_LE(std::abs(*a - *b), 1e-12 * std::abs(*b));
        }
      }
    }
  }
}

}  // namespace
}  // namespace dctsync::sim

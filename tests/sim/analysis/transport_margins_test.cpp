// Per-state transport-loop margins agree with the design study and flag an unstable gain set.

#include "sim/analysis/transport_margins.hpp"

#include <gtest/gtest.h>

#include "sim/analysis/design_study.hpp"
#include "sim/config/config_loader.hpp"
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

}  // namespace
}  // namespace dctsync::sim

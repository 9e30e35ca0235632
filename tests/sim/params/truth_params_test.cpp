// The plant's truth: what each factor does to the true plant, and that the true plant is checked
// by the nominal plant's rules with the user's source in the message.

#include "sim/params/scenario_params.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/config/config_loader.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::sim {
namespace {

config::Config Resolve(const std::optional<std::string>& scenario, std::vector<std::string> sets) {
  return config::ResolveConfig({scenario, std::nullopt, std::move(sets)}, BuiltinScenarioPatch).config;
}

// The message of the InputError `sets` raise on `scenario`, or "" when they resolve.
std::string ErrorOf(const std::optional<std::string>& scenario, std::vector<std::string> sets) {
  try {
    Resolve(scenario, std::move(sets));
  } catch (const config::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TruthParams, DragFactorScalesTheTorqueAndTheViscosityFactorMovesOnlyTheTemperatureLaw) {
  const PlantParams nominal;
  TruthParams truth;
  truth.factors.drag = 1.4;
  truth.factors.drag_viscosity_100C = 0.7;
  const PlantParams p = truth.ApplyTo(nominal);
  // At 40 °C the viscosity ratio is 1 whatever ν(100 °C) is: the torque is exactly 1.4× the nominal.
  for (double w : {-300.0, 5.0, 120.0, 300.0})
    EXPECT_NEAR(p.shafts.drag.TorqueAt(w, 40.0), 1.4 * nominal.shafts.drag.TorqueAt(w, 40.0),
                1e-12 * std::fabs(nominal.shafts.drag.TorqueAt(w, 40.0)));
  // The Walther law returns its own end points to rounding (log log and back: ~1e-15 relative).
  EXPECT_NEAR(p.shafts.drag.ViscosityAt(100.0), 0.7 * 7.4, 1e-12);
  EXPECT_NEAR(p.shafts.drag.ViscosityAt(40.0), nominal.shafts.drag.ViscosityAt(40.0), 1e-12);
  // Thinner hot oil: less drag than the scale alone at 60 °C, so the compensation's law is off.
  EXPECT_LT(std::fabs(p.shafts.drag.TorqueAt(300.0, 60.0)), 1.4 * std::fabs(nominal.shafts.drag.TorqueAt(300.0, 60.0)));
}

TEST(TruthParams, MassesInertiaAndDetentFollowTheirFactorsOnTheTrueTable) {
  const PlantParams nominal;
  TruthParams truth;
  truth.factors.fork_mass = 1.2;
  truth.factors.sleeve_mass = 1.5;
  truth.factors.input_inertia = 0.8;
  truth.factors.detent_force = 0.5;
  truth.factors.detent_position = 1.1;
  truth.detent = DetentTable{{-2e-3, 0.0, 2e-3}, {-10.0, 0.0, 10.0}};
  const PlantParams p = truth.ApplyTo(nominal);
  EXPECT_DOUBLE_EQ(p.fork.mass_kg, 1.2 * nominal.fork.mass_kg);
  EXPECT_DOUBLE_EQ(p.sleeve.mass_kg, 1.5 * nominal.sleeve.mass_kg);
  EXPECT_DOUBLE_EQ(p.shafts.input_inertia_kg_m2, 0.8 * nominal.shafts.input_inertia_kg_m2);
  EXPECT_EQ(p.sleeve.detent.positions_m, (std::vector<double>{-2.2e-3, 0.0, 2.2e-3}));
  EXPECT_EQ(p.sleeve.detent.forces_N, (std::vector<double>{-5.0, 0.0, 5.0}));
  // The force at a scaled position is the scaled force at the original one.
  EXPECT_DOUBLE_EQ(p.sleeve.detent.ForceAt(1.1e-3), 0.5 * truth.detent->ForceAt(1.0e-3));
}

TEST(TruthParams, EveryBuiltinScenarioHasAValidTruth) {
  for (const auto& s : BuiltinScenarios()) EXPECT_EQ(ErrorOf(s.name, {}), "") << s.name;
}

TEST(TruthParams, ASelfLockingTrueConeIsRejectedNamingTheSet) {
  const std::string error = ErrorOf(std::nullopt, {"scenario.truth.factors.cone_friction=1.3"});
  // μ/sin θ = 0.09·1.3/sin 6.5° = 1.03.
  EXPECT_NE(error.find("--set scenario.truth.factors.cone_friction=1.3"), std::string::npos) << error;
  EXPECT_NE(error.find("plant.synchronizer.cone_friction = 0.117"), std::string::npos) << error;
  EXPECT_NE(error.find("true plant"), std::string::npos) << error;
  EXPECT_NE(error.find("1.03"), std::string::npos) << error;
}

TEST(TruthParams, ANominalChangeThatBreaksAScenarioTruthNamesBothSources) {
  // param_variation_3 scales μ_cone by 1.19: a nominal 0.1 is fine (0.88) but its truth is not (1.05).
  EXPECT_EQ(ErrorOf(std::nullopt, {"plant.synchronizer.cone_friction=0.1"}), "");
  const std::string error = ErrorOf("param_variation_3", {"plant.synchronizer.cone_friction=0.1"});
  EXPECT_NE(error.find("--set plant.synchronizer.cone_friction=0.1"), std::string::npos) << error;
  EXPECT_NE(error.find("scenario 'param_variation_3'"), std::string::npos) << error;
}

TEST(TruthParams, AnInvertedTrueTemperatureLawIsRejected) {
  const std::string error = ErrorOf(std::nullopt, {"scenario.truth.factors.drag_viscosity_100C=5"});
  EXPECT_NE(error.find("--set scenario.truth.factors.drag_viscosity_100C=5"), std::string::npos) << error;
  EXPECT_NE(error.find("plant.shafts.drag.viscosity_100C_mm2_per_s = 37"), std::string::npos) << error;
}

TEST(TruthParams, AnUnreachableForceIsBlamedOnItsSource) {
  const std::string error = ErrorOf(std::nullopt, {"controller.sync.f_max_N=470"});
  EXPECT_EQ(error.find("built-in default"), std::string::npos) << error;
  EXPECT_NE(error.find("--set controller.sync.f_max_N=470: controller.sync.f_max_N = 470 N"), std::string::npos)
      << error;
}

}  // namespace
}  // namespace dctsync::sim

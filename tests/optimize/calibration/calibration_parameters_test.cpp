// Binding fitted parameters to config paths: bad paths and bounds are input errors naming the field.

#include <gtest/gtest.h>

#include "optimize/calibration/calibration_parameters.hpp"
#include "sim/config/input_error.hpp"

namespace dctsync::optimize::calibration {
namespace {

std::string ErrorOf(const sim::CalibrateParameterParams& p) {
  try {
    CalibrationParameters({p}, config::Config{}, "calibrate.parameters");
  } catch (const config::InputError& e) {
    return e.what();
  }
  return "";
}

sim::CalibrateParameterParams P(const char* path, double min, double max) {
  return {path, min, max, false, std::nullopt, std::nullopt};
}

TEST(CalibrationParameters, RejectsPathsThatDoNotExistAreNotNumericOrAreNotPlantLeaves) {
  EXPECT_EQ(ErrorOf(P("plant.fork.mass_gk", 0.1, 1.0)),
            "calibrate.parameters[0].path = \"plant.fork.mass_gk\"; no such configuration field (see `dctsync config --dump`)");
  EXPECT_EQ(ErrorOf(P("plant.fork", 0.1, 1.0)).find("calibrate.parameters[0].path = \"plant.fork\"; the field is not numeric"), 0u);
  EXPECT_EQ(ErrorOf(P("controller.sample_time_s", 0.001, 0.01)),
            "calibrate.parameters[0].path = \"controller.sample_time_s\"; must name a plant leaf (plant.…; see `dctsync config --dump`)");
}

TEST(CalibrationParameters, RejectsBoundsThatExcludeTheNominal) {
  EXPECT_EQ(ErrorOf(P("plant.fork.mass_kg", 0.4, 1.0)),
            "calibrate.parameters[0]: the nominal value of plant.fork.mass_kg = 0.3 is outside [min, max] = [0.4, 1]; the "
            "bounds must include it");
  EXPECT_NE(ErrorOf(P("plant.sleeve.detent.forces_N", 1.1, 2.0)).find("(a factor on the list) is outside"), std::string::npos);
}

TEST(CalibrationParameters, AListIsScaledWholeSoItsRulesKeepHolding) {
  const config::Config base;
  const CalibrationParameters p({P("plant.sleeve.detent.forces_N", 0.5, 1.5), P("plant.fork.mass_kg", 0.2, 1.0)}, base,
                                "calibrate.parameters");
  const config::Config c = p.Apply(base, {0.8, 0.45});
  ASSERT_EQ(c.plant.sleeve.detent.forces_N.size(), base.plant.sleeve.detent.forces_N.size());
  for (std::size_t k = 0; k < c.plant.sleeve.detent.forces_N.size(); ++k)
    EXPECT_DOUBLE_EQ(c.plant.sleeve.detent.forces_N[k], 0.8 * base.plant.sleeve.detent.forces_N[k]);
  EXPECT_DOUBLE_EQ(c.plant.fork.mass_kg, 0.45);
  const auto leaves = p.LeavesJson(c);
  EXPECT_EQ(leaves.dump(), config::Json({{"plant", {{"sleeve", {{"detent", {{"forces_N", c.plant.sleeve.detent.forces_N}}}}},
                                                     {"fork", {{"mass_kg", 0.45}}}}}})
                               .dump());
  EXPECT_THROW(p.Apply(base, {0.8, -1.0}), config::InputError);
}

}  // namespace
}  // namespace dctsync::optimize::calibration

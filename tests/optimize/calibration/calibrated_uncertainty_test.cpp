// tune.uncertainty_from: a calibrate.json's 95 % intervals become the uncertainty set's ranges.

#include <gtest/gtest.h>

#include "optimize/calibration/calibrated_uncertainty.hpp"
#include "sim/config/input_error.hpp"

namespace dctsync::optimize::calibration {
namespace {

const UncertainParameter& Named(const std::vector<UncertainParameter>& set, const std::string& name) {
  for (const auto& p : set)
    if (p.name == name) return p;
  throw std::out_of_range(name);
}

TEST(CalibratedUncertainty, IdentifiableIntervalsReplaceTheRangesOfTheirFactors) {
  const config::Config nominal;  // delay 6.5 ms
  const auto set = UncertaintySet(nominal.plant, 0.5, 1.5);
  const config::Json calibrate = config::Json::parse(R"({"estimates": {
      "plant.hydraulics.delay_s": {"value": 0.0066, "ci95": [0.0063, 0.0069], "identifiable": true},
      "plant.sleeve.detent.forces_N": {"value": 0.8, "ci95": [0.76, 0.84], "identifiable": true},
      "plant.sensor.backlash_m": {"value": 1e-5, "ci95": [-2e-5, 4e-5], "identifiable": true},
      "plant.fork.coulomb_friction_N": {"value": 5.0, "ci95": [0, 8], "identifiable": false}}})");
  const auto narrowed = NarrowToCalibration(set, nominal, calibrate, "cal/calibrate.json");
  ASSERT_EQ(narrowed.size(), set.size());
  const auto& delay = Named(narrowed, "actuator_delay");
  EXPECT_DOUBLE_EQ(delay.low, 0.0063 / 0.0065);
  EXPECT_DOUBLE_EQ(delay.high, 0.0069 / 0.0065);
  EXPECT_EQ(delay.reason, "the 95 % interval of plant.hydraulics.delay_s in cal/calibrate.json");
  const auto& detent = Named(narrowed, "detent_force");
  EXPECT_DOUBLE_EQ(detent.low, 0.76 / 0.8);  // a list leaf: over the estimate (the calibrated table)
  EXPECT_DOUBLE_EQ(detent.high, 0.84 / 0.8);
  const auto& backlash = Named(narrowed, "backlash_m");
  EXPECT_EQ(backlash.low, 0.0);
  EXPECT_EQ(backlash.high, 4e-5);
  // Not identifiable: the set's own range stays.
  EXPECT_EQ(Named(narrowed, "fork_coulomb_friction").low, Named(set, "fork_coulomb_friction").low);
  EXPECT_EQ(Named(narrowed, "fork_coulomb_friction").high, Named(set, "fork_coulomb_friction").high);
}

TEST(CalibratedUncertainty, ADocumentWithoutEstimatesIsAnInputError) {
  const config::Config nominal;
  EXPECT_THROW(NarrowToCalibration(UncertaintySet(nominal.plant, 0.5, 1.5), nominal, config::Json::object(), "x.json"),
               config::InputError);
}

}  // namespace
}  // namespace dctsync::optimize::calibration

// The design vector maps configuration paths both ways and rejects bad variables up front.

#include "optimize/tuning/design_vector.hpp"

#include <gtest/gtest.h>

#include "sim/config/input_error.hpp"

namespace dctsync::optimize {
namespace {

TEST(DesignVector, MapsPathsBothWays) {
  config::Config base;
  DesignVector v({{"controller.sync.f_max_N", 100.0, 400.0},
                  {"plant.hydraulics.delay_s", 1e-3, 1e-2},
                  {"scenario.gear_requests[1].time_s", 0.5, 1.0},
                  {"plant.synchronizer.friction_surfaces", 1, 3}},
                 base, "tune.variables");
  EXPECT_EQ(v.start(), (std::vector<double>{base.controller.sync.f_max_N, base.plant.hydraulics.delay_s,
                                            base.scenario.gear_requests[1].time_s, 1.0}));
  EXPECT_DOUBLE_EQ(v.variables()[0].scale, 300.0);
  const config::Config moved = v.Apply({250.0, 8e-3, 0.9, 2.2});
  EXPECT_DOUBLE_EQ(moved.controller.sync.f_max_N, 250.0);
  EXPECT_DOUBLE_EQ(moved.plant.hydraulics.delay_s, 8e-3);
  EXPECT_DOUBLE_EQ(moved.scenario.gear_requests[1].time_s, 0.9);
  EXPECT_EQ(moved.plant.synchronizer.friction_surfaces, 2);  // integers round
  EXPECT_DOUBLE_EQ(moved.scenario.gear_requests[0].time_s, 0.1);  // the rest is the base
  EXPECT_EQ(v.Read(moved), (std::vector<double>{250.0, 8e-3, 0.9, 2.0}));
}

std::string ErrorOf(const DesignVariable& variable) {
  try {
    DesignVector({variable}, config::Config{}, "tune.variables");
  } catch (const config::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DesignVector, RejectsBadVariablesNamingThem) {
  EXPECT_NE(ErrorOf({"controller.sync.f_maxx_N", 0, 1}).find("no such configuration field"), std::string::npos);
  EXPECT_NE(ErrorOf({"scenario.name", 0, 1}).find("not numeric"), std::string::npos);
  EXPECT_NE(ErrorOf({"controller.sync.f_max_N", 500, 400}).find("tune.variables[0].lower = 500 > upper = 400"),
            std::string::npos);
  EXPECT_NE(ErrorOf({"controller.sync.f_max_N", 400, 500}).find("outside [400, 500]"), std::string::npos);
  EXPECT_NE(ErrorOf({"controller.sync.f_max_N", -INFINITY, 500}).find("must be finite"), std::string::npos);
}

TEST(DesignVector, ApplyRejectsAPointThatBreaksAConfigurationRule) {
  DesignVector v({{"controller.sync.f_end_N", 1.0, 1000.0}}, config::Config{}, "tune.variables");
  EXPECT_THROW(v.Apply({500.0}), config::InputError);  // f_end > f_max
}

}  // namespace
}  // namespace dctsync::optimize

// The design vector maps configuration paths both ways and rejects bad variables up front.

#include "optimize/tuning/design_vector.hpp"

#include <gtest/gtest.h>

#include <random>

#include "optimize/tuning/default_design_vector.hpp"
#include "sim/config/config_loader.hpp"
#include "sim/config/input_error.hpp"
#include "sim/config/json_path.hpp"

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

// The configuration as reading the whole base back from JSON with the variables patched in
// gives it (the route Apply took before it set the fields in place), or the error it throws.
std::string ThroughJson(const DesignVector& v, const config::Config& base, const std::vector<double>& x) {
  config::Json j = config::WriteJson(base);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto pointer = config::PointerOfPath(v.variables()[i].path);
    if (j.at(pointer).is_number_integer()) j[pointer] = static_cast<long long>(std::llround(x[i]));
    else j[pointer] = x[i];
  }
  try {
    config::ResolvedConfig resolved;
    config::ApplyPatch(j, "design vector", resolved);
    resolved.sources.clear();
    for (const auto& variable : v.variables()) resolved.sources[variable.path] = "design vector";
    config::Validate(resolved.config, "", resolved.sources);
    config::ResolveDerivedFields(resolved);
    return config::WriteJson(resolved.config).dump();
  } catch (const config::InputError& e) {
    return e.what();
  }
}

std::string InPlace(const DesignVector& v, const config::Config& base, const std::vector<double>& x) {
  try {
    return config::WriteJson(v.ApplyTo(base, x)).dump();
  } catch (const config::InputError& e) {
    return e.what();
  }
}

TEST(DesignVector, ApplyGivesWhatReadingThePatchedJsonGives) {
  config::ResolvedConfig resolved;
  config::ResolveDerivedFields(resolved);
  int valid = 0, rejected = 0;
  for (bool derive : {false, true}) {  // derived gains: a given transport gain contradicts them
    config::Config base = resolved.config;
    base.controller.transport.derive_from_model = derive;
    base.seed = 12345;
    std::vector<DesignVariable> variables = DefaultDesignVariables(base);
    variables.push_back({"scenario.gear_requests[1].time_s", 0.5, 1.0});
    variables.push_back({"plant.synchronizer.friction_surfaces", 1, 3});
    variables.push_back({"plant.sleeve.detent.positions_m[2]", base.plant.sleeve.detent.positions_m[2],
                         base.plant.sleeve.detent.positions_m[2]});
    variables.push_back({"plant.hydraulics.delay_s", -1e-3, 2e-2});  // a negative delay breaks its rule
    variables.push_back({"seed", 0.0, 1e9});
    const DesignVector v(variables, base, "tune.variables");
    std::mt19937_64 random(7);
    for (int draw = 0; draw < 30; ++draw) {
      std::vector<double> x;
      for (const auto& variable : v.variables())
        x.push_back(std::uniform_real_distribution<double>(variable.lower, variable.upper)(random));
      const std::string expected = ThroughJson(v, base, x);
      EXPECT_EQ(InPlace(v, base, x), expected) << "derive " << derive << ", draw " << draw;
      (expected.front() == '{' ? valid : rejected) += 1;
    }
  }
  // Both outcomes occur: points that give a configuration and points a rule rejects.
  EXPECT_GT(valid, 0);
  EXPECT_GT(rejected, 0);
}

TEST(DesignVector, SetNumberFindsOnlyNumericLeaves) {
  config::Config c;
  EXPECT_TRUE(config::SetNumber(c, config::SplitPath("controller.sync.f_max_N", "test"), 321.0, "p"));
  EXPECT_EQ(c.controller.sync.f_max_N, 321.0);
  EXPECT_TRUE(config::SetNumber(c, config::SplitPath("scenario.gear_requests[0].time_s", "test"), 0.25, "p"));
  EXPECT_EQ(c.scenario.gear_requests[0].time_s, 0.25);
  EXPECT_FALSE(config::SetNumber(c, config::SplitPath("scenario.name", "test"), 1.0, "p"));
  EXPECT_FALSE(config::SetNumber(c, config::SplitPath("controller.sync", "test"), 1.0, "p"));
  EXPECT_FALSE(config::SetNumber(c, config::SplitPath("controller.sync.f_max_N.x", "test"), 1.0, "p"));
  EXPECT_FALSE(config::SetNumber(c, config::SplitPath("scenario.gear_requests[99].time_s", "test"), 1.0, "p"));
  EXPECT_FALSE(config::SetNumber(c, config::SplitPath("controller[0].sync.f_max_N", "test"), 1.0, "p"));
  EXPECT_THROW(config::SetNumber(c, config::SplitPath("seed", "test"), -2.0, "seed"), config::InputError);
}

}  // namespace
}  // namespace dctsync::optimize

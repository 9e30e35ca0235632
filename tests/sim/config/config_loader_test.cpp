// Configuration: defaults are valid, dump and load agree, and bad input is named precisely.

#include "sim/config/config_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/config/input_limits.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::config {
namespace {

ResolvedConfig Resolve(std::vector<std::string> sets, std::optional<std::string> file = {}) {
  return ResolveConfig(ConfigRequest{std::nullopt, std::move(file), std::move(sets)}, sim::BuiltinScenarioPatch);
}

// Returns the InputError message of resolving with these --set arguments ("" if none is thrown).
std::string ErrorOf(std::vector<std::string> sets) {
  try {
    Resolve(std::move(sets));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigDefaults, AreValidAndRoundTripThroughJson) {
  const ResolvedConfig resolved = Resolve({});
  const Json dumped = WriteJson(resolved.config);
  ResolvedConfig reloaded;
  ApplyPatch(dumped, "dump", reloaded);
  EXPECT_EQ(WriteJson(reloaded.config), dumped);
  EXPECT_TRUE(dumped.contains("seed"));
  // The fixed paths of docs/formats.md (the configuration) exist.
  for (const char* pointer : {"/controller/sample_time_s", "/controller/control_delay_samples",
                              "/plant/hydraulics/delay_s", "/plant/hydraulics/valve_time_constant_s",
                              "/plant/hydraulics/max_pressure_Pa", "/plant/hydraulics/area_1_m2",
                              "/plant/hydraulics/area_2_m2", "/plant/synchronizer/cone_friction",
                              "/plant/synchronizer/cone_mean_radius_m", "/plant/synchronizer/cone_half_angle_deg",
                              "/plant/synchronizer/friction_surfaces", "/plant/shafts/input_inertia_kg_m2",
                              "/scenario/oil_temperature_C", "/simulation/max_step_s", "/seed"})
    EXPECT_TRUE(dumped.contains(Json::json_pointer(pointer))) << pointer;
}

TEST(ConfigSet, OverridesNestedFieldsAndListElements) {
  const auto resolved = Resolve({"plant.hydraulics.delay_s=0.008", "scenario.gear_requests[1].time_s=0.9",
                                 "scenario.gear_requests[1].gear=positive", "controller.sync.mode=pid"});
  EXPECT_DOUBLE_EQ(resolved.config.plant.hydraulics.delay_s, 0.008);
  EXPECT_DOUBLE_EQ(resolved.config.scenario.gear_requests[1].time_s, 0.9);
  EXPECT_EQ(resolved.config.scenario.gear_requests[1].gear, sim::Gear::kPositive);
  EXPECT_DOUBLE_EQ(resolved.config.scenario.gear_requests[0].time_s, 0.1);  // the rest of the list is kept
  EXPECT_EQ(resolved.config.controller.sync.mode, sim::SyncMode::kPid);
  EXPECT_DOUBLE_EQ(resolved.config.plant.hydraulics.valve_time_constant_s, 1.5e-3);  // untouched
}

TEST(ConfigErrors, UnknownKeySuggestsTheClosestName) {
  EXPECT_EQ(ErrorOf({"plant.fork.mas_kg=1"}),
            "--set plant.fork.mas_kg=1: plant.fork.mas_kg: unknown key (did you mean 'mass_kg'?)");
  EXPECT_NE(ErrorOf({"plant.hydraulic.delay_s=1"}).find("did you mean 'hydraulics'"), std::string::npos);
}

// A --set value that is not JSON is a plain string, and every configuration string is UTF-8:
// other bytes are refused (they made every later dump of the configuration throw).
TEST(ConfigErrors, APlainStringValueThatIsNotUtf8IsRefused) {
  EXPECT_EQ(ErrorOf({"scenario.description=y1\xc4\x01"}),
            "--set scenario.description=...: the value is neither JSON nor UTF-8 text (invalid UTF-8 byte at index 3: "
            "0x01); a plain string value must be UTF-8");
  EXPECT_EQ(ErrorOf({"scenario.description=60 \xc2\xb0" "C"}), "");
}

// Every rule accepts a friction of the largest double, but the transport gain derived from that
// plant overflows: refused, rather than a configuration whose dump (null) does not read back.
TEST(ConfigErrors, ADerivedGainThatIsNotFiniteIsRefused) {
  const std::string error = ErrorOf({"plant.fork.viscous_friction_N_s_per_m=1.7976931348623157e+308"});
  EXPECT_NE(error.find("controller.transport.before_sync.K_N_per_m: the gain derived from the nominal plant is"),
            std::string::npos) << error;
  EXPECT_NE(error.find("not finite"), std::string::npos) << error;
  EXPECT_EQ(ErrorOf({"plant.fork.viscous_friction_N_s_per_m=100"}), "");
}

TEST(ConfigErrors, WrongTypeNamesFieldValueAndExpectedType) {
  EXPECT_EQ(ErrorOf({"plant.fork.mass_kg=\"heavy\""}),
            "--set plant.fork.mass_kg=\"heavy\": plant.fork.mass_kg = \"heavy\" (string); expected a number in kg");
  EXPECT_NE(ErrorOf({"plant.synchronizer.friction_surfaces=1.5"}).find("expected an integer"), std::string::npos);
  EXPECT_NE(ErrorOf({"controller.sync.mode=fuzzy"}).find("unknown value 'fuzzy'; expected one of 'manual', 'pid'"),
            std::string::npos);
}

TEST(ConfigErrors, EachRuleIsReportedWithPathValueUnitAndRule) {
  EXPECT_EQ(ErrorOf({"plant.fork.mass_kg=-0.4"}), "--set plant.fork.mass_kg=-0.4: plant.fork.mass_kg = -0.4 kg; must be > 0");
  EXPECT_NE(ErrorOf({"plant.hydraulics.area_1_m2=0"}).find("plant.hydraulics.area_1_m2 = 0 m2; must be > 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf({"plant.shafts.input_inertia_kg_m2=0"}).find("must be > 0"), std::string::npos);
  EXPECT_NE(ErrorOf({"plant.hydraulics.max_pressure_Pa=-1"}).find("must be > 0"), std::string::npos);
  EXPECT_NE(ErrorOf({"controller.sample_time_s=0"}).find("controller.sample_time_s = 0 s; must be finite, > 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf({"plant.fork.coulomb_friction_N=9"}).find("must be <= static_friction_N (8 N)"), std::string::npos);
  EXPECT_NE(ErrorOf({"plant.sleeve.sync_position_m=0.004"}).find("must be < the tooth tips' position"),
            std::string::npos);
  EXPECT_NE(ErrorOf({"plant.sleeve.dogging_end_m=0.009"}).find("must be < end_stop_m"), std::string::npos);
  EXPECT_NE(ErrorOf({"scenario.gear_requests[1].time_s=0.05"}).find("schedule strictly increasing"), std::string::npos);
  EXPECT_NE(ErrorOf({"scenario.pressure_profile.t_s=[0, 0.2, 0.1]"}).find("times strictly increasing"),
            std::string::npos);
  EXPECT_NE(ErrorOf({"controller.sync.f_end_N=400"}).find("must be <= f_max_N"), std::string::npos);
  EXPECT_NE(ErrorOf({"controller.sync.k_s_lo_N_per_s=0"}).find("must be > 0"), std::string::npos);
  EXPECT_NE(ErrorOf({"controller.sync.omega_end_rad_per_s=-1"}).find("must be >= 0"), std::string::npos);
}

TEST(ConfigErrors, TransportFeedbackChoiceAndKalmanNoiseAreChecked) {
  EXPECT_EQ(Resolve({"controller.transport.feedback=kalman"}).config.controller.transport.feedback,
            sim::TransportFeedback::kKalman);
  EXPECT_NE(ErrorOf({"controller.transport.feedback=smyth"}).find("controller.transport.feedback"), std::string::npos);
  EXPECT_EQ(ErrorOf({"controller.transport.kalman.position_noise_m=0"}),
            "--set controller.transport.kalman.position_noise_m=0: controller.transport.kalman.position_noise_m = 0 m; "
            "must be > 0");
  EXPECT_NE(ErrorOf({"controller.transport.kalman.force_noise_N=-1"})
                .find("controller.transport.kalman.force_noise_N = -1 N; must be >= 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf({"controller.transport.kalman.bias_rate_N_per_sqrt_s=0"}).find("must be > 0"), std::string::npos);
  EXPECT_NE(ErrorOf({"controller.transport.feedback=smith", "controller.observer.prediction_for_feedback=true"})
                .find("controller.observer.prediction_for_feedback: must be false when controller.transport.feedback"),
            std::string::npos);
}

TEST(ConfigErrors, FeedbackPerStateOverridesTheSingleFeedbackAndIsChecked) {
  const sim::TransportParams all = Resolve({"controller.transport.feedback=kalman"}).config.controller.transport;
  for (auto state : {&sim::FeedbackByState::before_sync, &sim::FeedbackByState::after_sync,
                     &sim::FeedbackByState::engaging, &sim::FeedbackByState::disengaging})
    EXPECT_EQ(all.FeedbackOf(state), sim::TransportFeedback::kKalman);
  const sim::TransportParams mixed =
      Resolve({"controller.transport.feedback=kalman", "controller.transport.feedback_per_state.engaging=measured"})
          .config.controller.transport;
  EXPECT_EQ(mixed.FeedbackOf(&sim::FeedbackByState::engaging), sim::TransportFeedback::kMeasured);
  EXPECT_EQ(mixed.FeedbackOf(&sim::FeedbackByState::after_sync), sim::TransportFeedback::kKalman);
  EXPECT_TRUE(mixed.Uses(sim::TransportFeedback::kMeasured));
  EXPECT_FALSE(mixed.Uses(sim::TransportFeedback::kSmith));
  // null gives the state back to controller.transport.feedback.
  const sim::TransportParams reset = Resolve({"controller.transport.feedback_per_state.engaging=smith",
                                              "controller.transport.feedback_per_state.engaging=null"})
                                         .config.controller.transport;
  EXPECT_FALSE(reset.feedback_per_state.engaging.has_value());
  EXPECT_EQ(ErrorOf({"controller.transport.feedback_per_state.engaging=smyth"}),
            "--set controller.transport.feedback_per_state.engaging=smyth: "
            "controller.transport.feedback_per_state.engaging = \"smyth\" (string); unknown value 'smyth'; expected one "
            "of 'measured', 'smith', 'kalman' (did you mean 'smith'?)");
  EXPECT_NE(ErrorOf({"controller.transport.feedback_per_state.engaging=3"}).find("expected one of 'measured'"),
            std::string::npos);
  EXPECT_NE(ErrorOf({"controller.transport.feedback_per_state.engagin=smith"}).find("did you mean 'engaging'"),
            std::string::npos);
  // A predictor in one state and the thesis prediction as feedback cannot both be the feedback.
  EXPECT_NE(ErrorOf({"controller.transport.feedback_per_state.after_sync=kalman",
                     "controller.observer.prediction_for_feedback=true"})
                .find("controller.observer.prediction_for_feedback: must be false when"),
            std::string::npos);
  // The dump names every state, null where it follows the single feedback, and loads back.
  const Json dumped = WriteJson(Resolve({"controller.transport.feedback_per_state.before_sync=smith"}).config);
  const Json& per_state = dumped.at("controller").at("transport").at("feedback_per_state");
  EXPECT_EQ(per_state.at("before_sync"), "smith");
  EXPECT_TRUE(per_state.at("engaging").is_null());
}

TEST(ConfigErrors, DetentTableMustIncreaseAndBeAntisymmetric) {
  EXPECT_NE(ErrorOf({"plant.sleeve.detent.positions_m=[-1e-3, 1e-3, 0.5e-3]",
                     "plant.sleeve.detent.forces_N=[1, -1, 0]"})
                .find("strictly increasing"),
            std::string::npos);
  EXPECT_NE(ErrorOf({"plant.sleeve.detent.positions_m=[-1e-3, 0, 1e-3]", "plant.sleeve.detent.forces_N=[5, 0, -4]"})
                .find("antisymmetric"),
            std::string::npos);
  EXPECT_NE(ErrorOf({"plant.sleeve.detent.forces_N=[1, 2]"}).find("must be the same length"), std::string::npos);
}

TEST(ConfigErrors, NonFiniteValuesAreRejected) {
  // JSON has no infinity; a huge literal overflows to inf in the parser and must be refused.
  EXPECT_NE(ErrorOf({"plant.fork.mass_kg=1e999"}).find("plant.fork.mass_kg"), std::string::npos);
}

TEST(ConfigErrors, MalformedFileReportsLineAndColumn) {
  const auto path = std::filesystem::temp_directory_path() / "dctsync_malformed_config.json";
  std::ofstream(path) << "{\n  \"plant\": {\n    \"fork\": {\"mass_kg\": 0.3,}\n  }\n}\n";
  try {
    Resolve({}, path.string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path.string() + ":3:", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("malformed JSON"), std::string::npos);
  }
  std::filesystem::remove(path);
  EXPECT_THROW(Resolve({}, "/nonexistent/dctsync.json"), InputError);
}

// Returns the InputError message of parsing `text` strictly ("" if none is thrown).
std::string ParseErrorOf(const std::string& text) {
  try {
    ParseJsonText(text, "t.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(StrictJson, AKeyGivenTwiceInOneObjectIsAnErrorNamingItsPathAndLines) {
  EXPECT_EQ(ParseErrorOf("{\"a\": [{\"b\": {\n\"c\": 1,\n\n \"c\": 2}}]}"),
            "t.json:4: a[0].b.c: key 'c' given twice in one object (lines 2 and 4); which one is meant is ambiguous, keep one");
  // The same key in different objects, and keys that differ, are fine; escapes are decoded first.
  EXPECT_EQ(ParseErrorOf(R"({"a": {"c": 1}, "b": {"c": 1}, "c": [{"c": 1}, {"c": 2}]})"), "");
  EXPECT_NE(ParseErrorOf(R"({"ab": 1, "a\u0062": 2})").find("key 'ab' given twice"), std::string::npos);
}

TEST(StrictJson, KeepsOrderValuesAndTypesAsTheLibraryParserDoes) {
  const std::string text = R"({"z": [1, -2, 3.5, true, null, "s", {}, []], "a": {"y": 18446744073709551615, "x": -9223372036854775808}})";
  EXPECT_EQ(ParseJsonText(text, "t.json"), Json::parse(text));
  EXPECT_EQ(ParseJsonText(text, "t.json").dump(), Json::parse(text).dump());
  EXPECT_EQ(ParseJsonText("7", "t.json"), Json(7));
}

TEST(StrictJson, NestingIsLimitedAndNamed) {
  auto nested = [](std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); };
  EXPECT_EQ(ParseErrorOf(nested(kMaxJsonDepth)), "");
  EXPECT_NE(ParseErrorOf(nested(kMaxJsonDepth + 1)).find("the limit on JSON nesting depth"), std::string::npos);
  EXPECT_NE(ParseErrorOf(std::string(1000000, '[')).find("the limit on JSON nesting depth"), std::string::npos);
}

TEST(StrictJson, OverflowAndSyntaxErrorsNameLineAndColumn) {
  EXPECT_EQ(ParseErrorOf("{\n  \"a\": 1e999}").rfind("t.json:2:", 0), 0u);
  EXPECT_NE(ParseErrorOf("{\"a\": 1e999}").find("must be a finite number"), std::string::npos);
  EXPECT_NE(ParseErrorOf("").find("malformed JSON"), std::string::npos);
  EXPECT_NE(ParseErrorOf("{\"a\": 1} x").find("malformed JSON"), std::string::npos);
}

TEST(ConfigErrors, IntegersOutsideTheFieldTypeAreRefused) {
  EXPECT_NE(ErrorOf({"sweep.cases=1000000000000"}).find("sweep.cases = 1000000000000 (number); expected an integer between"),
            std::string::npos);
  EXPECT_NE(ErrorOf({"seed=-1"}).find("expected a non-negative integer"), std::string::npos);
  EXPECT_EQ(ErrorOf({"seed=18446744073709551615"}), "");
}

TEST(ConfigErrors, ListsLongerThanTheirLimitAreRefused) {
  std::string den = "[1";
  for (std::size_t i = 0; i < sim::kMaxPlantDegree + 1; ++i) den += ",1";
  EXPECT_NE(ErrorOf({"design.plant={\"num\": [1], \"den\": " + den + "]}"}).find("design.plant.den has 102 elements; must have at most 101"),
            std::string::npos);
}

TEST(ConfigErrors, FileValuesAreAttributedToTheFile) {
  const auto path = std::filesystem::temp_directory_path() / "dctsync_bad_value.json";
  std::ofstream(path) << R"({"plant": {"sleeve": {"mass_kg": 0}}})";
  try {
    Resolve({}, path.string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": plant.sleeve.mass_kg = 0 kg; must be > 0");
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace dctsync::config

namespace dctsync::config {
namespace {

TEST(ConfigDerived, TransportGainsFollowTable45AndTheSampleTime) {
  const auto baseline = Resolve({});
  const auto& before = baseline.config.controller.transport.before_sync;
  const double L = 6.5e-3 + 3.125e-3;
  EXPECT_NEAR(before.K_N_per_m, 0.3 * 1.2 * 300.0 / L, 1e-6);  // 0.3·K̃ with b = 1/300 m/(N s)
  EXPECT_NEAR(before.Ki_per_s, 1.0 / (2.0 * L), 1e-9);
  EXPECT_NEAR(before.Kd_s, L / 2.0, 1e-12);
  EXPECT_NEAR(baseline.config.controller.transport.engaging.K_N_per_m, 0.05 * 1.2 * 300.0 / L, 1e-6);
  // Section 5.3: the gains are recomputed for another sample time (L = T_ad + T_s).
  const auto half = Resolve({"controller.sample_time_s=0.0015625"});
  EXPECT_NEAR(half.config.controller.transport.before_sync.Kd_s, (6.5e-3 + 1.5625e-3) / 2.0, 1e-12);
}

TEST(ConfigDerived, GivenGainsMustAgreeOrDerivationBeOff) {
  EXPECT_NE(ErrorOf({"controller.transport.after_sync.K_N_per_m=5000"}).find("contradicts"), std::string::npos);
  const auto explicit_gains =
      Resolve({"controller.transport.derive_from_model=false", "controller.transport.after_sync.K_N_per_m=5000"});
  EXPECT_DOUBLE_EQ(explicit_gains.config.controller.transport.after_sync.K_N_per_m, 5000.0);
  // A dump re-loads: its gains equal the derived ones.
  ResolvedConfig again;
  ApplyPatch(WriteJson(Resolve({}).config), "dump.json", again);
  ResolveDerivedFields(again);
  EXPECT_EQ(WriteJson(again.config), WriteJson(Resolve({}).config));
}

}  // namespace
}  // namespace dctsync::config

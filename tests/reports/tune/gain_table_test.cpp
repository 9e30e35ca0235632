// gain_table.csv/.md/.json: the PID gains per state and the manual parameters, baseline beside
// tuned, with units; one CSV row per operating point.

#include "reports/tune/gain_table.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "reports/html/csv_table.hpp"
#include "tests/reports/tune/tune_result_fixture.hpp"

namespace dctsync::reports {
namespace {

using config::Json;

bool Contains(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

double Cell(const html::CsvTable& table, std::size_t row, const std::string& column) {
  const auto c = table.Column(column);
  if (!c) throw std::runtime_error("no column " + column);
  return table.Numbers(*c).at(row);
}

TEST(GainTableCsv, HeaderListsEveryParameterWithBaselineBesideTuned) {
  const html::CsvTable csv = html::ParseCsv(GainTableCsv(testing::FixtureResult()), "gain_table.csv");
  ASSERT_EQ(csv.header.size(), 5u + 4 * 4 * 2 + (7 + 2) * 2);
  EXPECT_EQ(std::vector<std::string>(csv.header.begin(), csv.header.begin() + 9),
            (std::vector<std::string>{"sample_time_s", "oil_temperature_C", "status", "objective_baseline",
                                      "objective_tuned", "before_sync.K_N_per_m.baseline",
                                      "before_sync.K_N_per_m.tuned", "before_sync.Ki_per_s.baseline",
                                      "before_sync.Ki_per_s.tuned"}));
  for (const char* state : {"after_sync", "engaging", "disengaging"})
    EXPECT_TRUE(csv.Column(std::string(state) + ".Kd_s.tuned")) << state;
  EXPECT_TRUE(csv.Column("engaging.integral_delay_s.tuned"));
  EXPECT_TRUE(csv.Column("sync.omega_end_rad_per_s.tuned"));
  EXPECT_EQ(csv.header[csv.header.size() - 2], "state_machine.engage_transition_offset_m.baseline");
  EXPECT_EQ(csv.header.back(), "state_machine.engage_transition_offset_m.tuned");
}

TEST(GainTableCsv, OneRowPerOperatingPointWithItsValues) {
  const html::CsvTable csv =
      html::ParseCsv(GainTableCsv(testing::FixtureResult({{3.125e-3, 60.0}, {5e-3, 10.0}})), "gain_table.csv");
  ASSERT_EQ(csv.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(Cell(csv, 0, "sample_time_s"), 3.125e-3);
  EXPECT_DOUBLE_EQ(Cell(csv, 1, "sample_time_s"), 5e-3);
  EXPECT_DOUBLE_EQ(Cell(csv, 1, "oil_temperature_C"), 10.0);
  EXPECT_EQ(csv.rows[0][2], "converged_xtol");
  EXPECT_DOUBLE_EQ(Cell(csv, 0, "objective_baseline"), 2.0);
  EXPECT_DOUBLE_EQ(Cell(csv, 0, "objective_tuned"), 1.5);
  EXPECT_DOUBLE_EQ(Cell(csv, 0, "before_sync.K_N_per_m.baseline"), 1000.0);
  EXPECT_DOUBLE_EQ(Cell(csv, 0, "before_sync.K_N_per_m.tuned"), 1500.0);
  EXPECT_DOUBLE_EQ(Cell(csv, 0, "engaging.K_N_per_m.tuned"), 166.7);
  EXPECT_DOUBLE_EQ(Cell(csv, 0, "disengaging.Ki_per_s.baseline"), 52.0);
  EXPECT_DOUBLE_EQ(Cell(csv, 0, "after_sync.Kd_s.tuned"), 0.00481);
  EXPECT_DOUBLE_EQ(Cell(csv, 0, "sync.f_max_N.baseline"), 150.0);
  EXPECT_DOUBLE_EQ(Cell(csv, 0, "sync.f_max_N.tuned"), 200.0);
  EXPECT_DOUBLE_EQ(Cell(csv, 1, "sync.k_s_hi_N_per_s.tuned"), 2.5e4);
  EXPECT_DOUBLE_EQ(Cell(csv, 1, "sync.f_0_N.tuned"), 15.0);
}

TEST(GainTableCsv, NonFiniteObjectiveIsAnEmptyCell) {
  optimize::TuneResult result = testing::FixtureResult();
  result.points[0].tuned.objective = std::numeric_limits<double>::quiet_NaN();
  const html::CsvTable csv = html::ParseCsv(GainTableCsv(result), "gain_table.csv");
  EXPECT_EQ(csv.rows[0][*csv.Column("objective_tuned")], "");
}

TEST(GainTableMarkdown, ShowsTheNumbersWithUnits) {
  const std::string md = GainTableMarkdown(testing::FixtureResult({{3.125e-3, 60.0}, {5e-3, 10.0}}));
  EXPECT_TRUE(Contains(md, "## T_s = 3.125 ms, oil 60 °C")) << md;
  EXPECT_TRUE(Contains(md, "## T_s = 5 ms, oil 10 °C"));
  EXPECT_TRUE(Contains(md, "| state | K [N/m] baseline | K [N/m] tuned | K_i [1/s] baseline | K_i [1/s] tuned | "
                           "K_d [s] baseline | K_d [s] tuned |"));
  EXPECT_TRUE(Contains(md, "| before_sync (±1) | 1000 | 1500 | 52 | 52 | 0.00481 | 0.00481 | 0.05 | 0.05 |"));
  EXPECT_TRUE(Contains(md, "| engaging (±4) | 166.7 | 166.7 |"));
  EXPECT_TRUE(Contains(md, "| disengaging (10) |"));
  EXPECT_TRUE(Contains(md, "| parameter | unit | baseline | tuned | change [%] |"));
  EXPECT_TRUE(Contains(md, "| f_max (f_max_N) | N | 150 | 200 | +33.3 |"));
  EXPECT_TRUE(Contains(md, "| k_s,hi (k_s_hi_N_per_s) | N/s | 20000 | 25000 | +25.0 |"));
  EXPECT_TRUE(Contains(md, "| Ω_end (omega_end_rad_per_s) | rad/s | 5 | 5 | +0.0 |"));
  EXPECT_TRUE(Contains(md, "objective 2 (baseline) → 1.5 (tuned), change -25.0 %"));
  EXPECT_TRUE(Contains(md, "| state | GM [dB] baseline | GM [dB] tuned | PM [°] baseline | PM [°] tuned |"));
  EXPECT_TRUE(Contains(md, "| before_sync (±1) | 8 | 8 | 50 | 50 |"));
  EXPECT_TRUE(Contains(md, "| engaging (±4) | — | — | 52 | 52 |"));
}

TEST(GainTableJson, HoldsBaselineAndTunedPerStateAndParameter) {
  const config::Config base = testing::FixtureBase();
  const Json j = Json::parse(GainTableJson(testing::FixtureResult({{3.125e-3, 60.0}, {5e-3, 10.0}}), base).dump());
  EXPECT_EQ(j.at("dctsync_version"), DCTSYNC_VERSION);
  EXPECT_EQ(j.at("config"), config::WriteJson(base));
  ASSERT_EQ(j.at("points").size(), 2u);
  const Json& p = j.at("points")[1];
  EXPECT_DOUBLE_EQ(p.at("sample_time_s").get<double>(), 5e-3);
  EXPECT_DOUBLE_EQ(p.at("oil_temperature_C").get<double>(), 10.0);
  EXPECT_EQ(p.at("status"), "converged_xtol");
  EXPECT_DOUBLE_EQ(p.at("objective").at("tuned").get<double>(), 1.5);
  const Json& before = p.at("transport").at("before_sync");
  EXPECT_EQ(before.at("thesis_state"), "±1");
  EXPECT_EQ(before.at("baseline"),
            Json({{"K_N_per_m", 1000.0}, {"Ki_per_s", 52.0}, {"Kd_s", 0.00481}, {"integral_delay_s", 0.05}}));
  EXPECT_DOUBLE_EQ(before.at("tuned").at("K_N_per_m").get<double>(), 1500.0);
  EXPECT_DOUBLE_EQ(before.at("margins").at("tuned").at("phase_margin_deg").get<double>(), 50.0);
  EXPECT_TRUE(p.at("transport").at("engaging").at("margins").at("baseline").at("gain_margin_dB").is_null());
  EXPECT_EQ(p.at("sync").size(), 7u);
  EXPECT_EQ(p.at("sync").at("f_max_N"),
            Json({{"symbol", "f_max"}, {"unit", "N"}, {"baseline", 150.0}, {"tuned", 200.0}}));
  EXPECT_EQ(p.at("sync").at("omega_end_rad_per_s").at("unit"), "rad/s");
  // The post-release motion the default design vector tunes, read from the configurations.
  EXPECT_EQ(p.at("state_machine").size(), 2u);
  EXPECT_EQ(p.at("state_machine").at("ramp_rate_m_per_s"),
            Json({{"symbol", "v_ramp"}, {"unit", "m/s"}, {"baseline", 0.1}, {"tuned", 0.1}}));
  EXPECT_EQ(p.at("state_machine").at("engage_transition_offset_m").at("unit"), "m");
}

}  // namespace
}  // namespace dctsync::reports

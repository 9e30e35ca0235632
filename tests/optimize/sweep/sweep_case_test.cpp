// A case is the --set of its axis values: its row equals an independent run of that
// configuration; a bad combination is a failed row, not an error; a torn results.csv is cut back
// to whole cases on resume and another run's folder is refused.

#include "optimize/sweep/sweep_case.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <sstream>

#include "optimize/sweep/results_file.hpp"
#include "sim/analysis/transport_margins.hpp"
#include "sim/closed_loop/closed_loop.hpp"
#include "sim/plant/plant.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::optimize::sweep {
namespace {

std::string Text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

SweepSetup MakeSetup(std::vector<std::string> sets) { return PrepareSweep({std::nullopt, std::nullopt, std::move(sets)}); }

TEST(SweepCase, ARowIsTheRunOfTheConfigurationWithTheAxisValuesSet) {
  const auto setup = MakeSetup({R"(sweep={"analysis": "both", "scenarios": ["normal", "cold_positive_slip"],
      "axes": [{"path": "plant.hydraulics.delay_s", "values": [0.005, 0.008]}]})"});
  const auto& cols = setup.columns;
  ASSERT_EQ(std::vector<std::string>(cols.begin(), cols.begin() + 4),
            (std::vector<std::string>{"case", "scenario", "plant.hydraulics.delay_s", "status"}));
  EXPECT_EQ(cols.back(), "message");
  // normal requests positive then negative; every engagement field appears, per gear.
  for (const char* c : {"positive.sync_time_s", "negative.engagement_time_s", "positive.engaged",
                        "before_sync.gain_margin_dB", "engaging.k_max", "disengaging.delay_margin_s"})
    EXPECT_NE(std::find(cols.begin(), cols.end(), c), cols.end()) << c;
  const CaseOutput out = RunSweepCase(setup, 1);
  std::stringstream lines(out.rows);
  std::string normal_row, cold_row;
  std::getline(lines, normal_row);
  std::getline(lines, cold_row);
  const auto cells = Split(normal_row), cold = Split(cold_row);
  ASSERT_EQ(cells.size(), cols.size());
  EXPECT_EQ(cells[0], "1");
  EXPECT_EQ(cells[1], "normal");
  EXPECT_EQ(cold[1], "cold_positive_slip");
  EXPECT_EQ(std::stod(cells[2]), 0.008);
  // The independent truth: the same configuration resolved through --set, run on its own.
  const auto expected = config::ResolveConfig({"normal", std::nullopt, {"plant.hydraulics.delay_s=0.008"}},
                                              sim::BuiltinScenarioPatch).config;
  const auto metrics = sim::closed_loop::MetricsJson(sim::closed_loop::RunClosedLoop(expected));
  auto column = [&](const std::string& name) { return std::find(cols.begin(), cols.end(), name) - cols.begin(); };
  EXPECT_EQ(std::stod(cells[column("positive.sync_time_s")]), metrics["engagements"][0]["sync_time_s"].get<double>());
  EXPECT_EQ(std::stod(cells[column("negative.peak_sync_force_N")]),
            metrics["engagements"][1]["peak_sync_force_N"].get<double>());
  const auto margins = sim::TransportLoopMargins(sim::plant::TruePlantParams(expected), expected.controller, {.gain_limits = true});
  EXPECT_EQ(std::stod(cells[column("after_sync.phase_margin_deg")]), *margins[1].phase_margin_deg);
  EXPECT_EQ(std::stod(cells[column("before_sync.k_max")]), *margins[0].k_max);
  // cold_positive_slip requests the positive gear only: the negative gear's cells are empty.
  EXPECT_EQ(cold[column("negative.sync_time_s")], "");
  EXPECT_NE(cold[column("positive.sync_time_s")], "");
}

TEST(SweepCase, AGearRequestedTwiceGetsItsOwnColumns) {
  const auto setup = MakeSetup({R"(scenario.gear_requests=[{"time_s": 0.1, "gear": "positive"}, {"time_s": 0.7, "gear": "negative"},
                               {"time_s": 1.2, "gear": "positive"}])",
                            "scenario.duration_s=1.8",
                            R"(sweep={"axes": [{"path": "plant.hydraulics.delay_s", "values": [0.006]}]})"});
  for (const char* c : {"positive.sync_time_s", "negative.sync_time_s", "positive_2.sync_time_s"})
    EXPECT_NE(std::find(setup.columns.begin(), setup.columns.end(), c), setup.columns.end()) << c;
}

TEST(SweepCase, AnInvalidCombinationIsAFailedRowWithItsReason) {
  const auto setup = MakeSetup({R"(sweep={"analysis": "margins", "axes": [{"path": "plant.fork.mass_kg", "values": [-0.3, 0.3]}]})"});
  const CaseOutput bad = RunSweepCase(setup, 0), good = RunSweepCase(setup, 1);
  EXPECT_EQ(bad.failed_rows, 1);
  EXPECT_NE(bad.rows.find(",invalid_config,"), std::string::npos);
  EXPECT_NE(bad.rows.find("plant.fork.mass_kg = -0.3 kg; must be > 0"), std::string::npos) << bad.rows;
  EXPECT_EQ(good.failed_rows, 0);
  EXPECT_NE(good.rows.find(",ok,"), std::string::npos);
}

TEST(SweepCase, AnUnstableLoopIsAFailedRow) {
  // Five times the actuator delay of the truth: the transport loops (gains for the nominal delay) lose stability.
  const auto setup = MakeSetup({R"(sweep={"analysis": "margins", "axes": [{"path": "scenario.truth.factors.actuator_delay", "values": [1, 5]}]})"});
  EXPECT_EQ(RunSweepCase(setup, 0).failed_rows, 0);
  const CaseOutput slow = RunSweepCase(setup, 1);
  EXPECT_EQ(slow.failed_rows, 1);
  EXPECT_NE(slow.rows.find(",unstable_loop,"), std::string::npos) << slow.rows;
}

TEST(ResultsFile, ResumeCutsATornEndBackToWholeCasesAndRefusesAnotherRun) {
  const auto setup = MakeSetup({R"(sweep={"analysis": "margins", "scenarios": ["normal", "sample_time_half"],
      "axes": [{"path": "plant.hydraulics.delay_s", "min": 0.004, "max": 0.009, "count": 6}]})"});
  const auto folder = std::filesystem::temp_directory_path() / ("sweep_resume_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  const AtomicWriter write = [](const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; };
  const RunIdentity id = RunIdentity::Of(setup, {});
  std::string whole;
  {
    ResultsAppender a(folder, id, setup.base, false, write);
    for (std::size_t c = 0; c < 6; ++c) a.Insert(c, RunSweepCase(setup, c));
    a.Close(6);
    whole = Text(folder / kResultsFile);
  }
  const std::size_t header = whole.find('\n') + 1;
  std::vector<std::size_t> line_ends;
  for (std::size_t at = header; (at = whole.find('\n', at)) != std::string::npos; ++at) line_ends.push_back(at + 1);
  ASSERT_EQ(line_ends.size(), 12u);
  // Cut inside case 3's second row, and after case 2's first row only: whole cases stay.
  for (const auto& [cut, kept] : {std::pair<std::size_t, std::size_t>{line_ends[6] + 7, 3}, {line_ends[4], 2}, {header - 3, 0}}) {
    std::ofstream(folder / kResultsFile, std::ios::binary) << whole.substr(0, cut);
    ResultsAppender a(folder, id, setup.base, true, write);
    EXPECT_EQ(a.kept_cases(), kept) << cut;
    for (std::size_t c = kept; c < 6; ++c) a.Insert(c, RunSweepCase(setup, c));
    a.Close(6);
    EXPECT_EQ(Text(folder / kResultsFile), whole) << cut;
  }
  // A changed configuration or another shard is refused.
  const auto other = MakeSetup({R"(sweep={"analysis": "margins", "scenarios": ["normal", "sample_time_half"],
      "axes": [{"path": "plant.hydraulics.delay_s", "min": 0.004, "max": 0.010, "count": 6}]})"});
  EXPECT_THROW(ResultsAppender(folder, RunIdentity::Of(other, {}), other.base, true, write), config::InputError);
  EXPECT_THROW(ResultsAppender(folder, RunIdentity::Of(setup, {1, 2}), setup.base, true, write), config::InputError);
  EXPECT_EQ(Text(folder / kResultsFile), whole);
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace dctsync::optimize::sweep

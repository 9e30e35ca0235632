#pragma once
// `dctsync reproduce`: every row of docs/reference.md — the thesis' figure, ours, the tolerance and
// pass/fail — from the design analysis and the chapter-5 scenarios.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/config/config.hpp"

namespace dctsync::sim {

/// One reproduction row; qualitative rows carry the measured numbers that decide them.
struct ReproductionRow {
  std::string id;
  std::string quantity;
  std::string unit;
  std::optional<double> thesis;  // the thesis' number, when it gives one
  std::string thesis_text;       // the thesis' statement, for qualitative rows
  std::optional<double> ours;    // our headline number, when the row has one
  std::string tolerance;
  bool pass = false;
  std::string measured;          // the numbers that decide the row, in words
};

/// Returns the configuration of a named scenario (with the user's --config/--set applied).
using ScenarioResolver = std::function<config::Config(const std::string& scenario)>;

/// Returns the names of the chapter-5 scenarios the reproduction runs, in its order.
const std::vector<std::string>& ChapterFiveScenarios();

/// Runs the design analysis on `base` and every chapter-5 scenario through `resolve`, and
/// returns the rows T1–T7, S1–S6, C1, C2, D1, D2, V1, P1, G1, E1, Q1 in that order; a row
/// that reads a scenario in which a gear did not engage fails with it.
std::vector<ReproductionRow> RunReproduction(const config::Config& base, const ScenarioResolver& resolve);

}  // namespace dctsync::sim

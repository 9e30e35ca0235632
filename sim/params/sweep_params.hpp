#pragma once
// The `sweep` section: which config leaves a study varies, how cases are drawn, what each case runs.

#include <optional>
#include <string>
#include <vector>

#include "sim/config/fields.hpp"

namespace dctsync::sim {

using config::Rule;

/// Most cases of one sweep (grid points or draws): about a core-day of closed-loop runs; split a
/// larger study into several sweeps.
inline constexpr int kMaxSweepCases = 1000000;

/// One swept config leaf: a list of values, a range (min, max; count points on a grid), or a
/// factor range on the leaf's nominal value (uniform draws for monte_carlo / latin_hypercube).
struct SweepAxisParams {
  std::string path;            // any numeric leaf of `dctsync config --dump`
  std::vector<double> values;  // grid: these values; random modes: one of them, uniformly
  std::optional<double> min;
  std::optional<double> max;
  std::optional<double> factor_min;
  std::optional<double> factor_max;
  int count = 0;  // grid points of a range (>= 2); random and one_at_a_time modes ignore ranges' counts

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Text("path", s.path);
    v.Numbers("values", s.values, Rule::Any().AtMostElements(kMaxSweepCases));
    v.Number("min", s.min);
    v.Number("max", s.max);
    v.Number("factor_min", s.factor_min);
    v.Number("factor_max", s.factor_max);
    v.Integer("count", s.count, Rule::Between(0, 100000));
  }
  void Check(const config::Checker& c) const;
};

/// How the cases of a sweep are chosen.
enum class SweepMode { kGrid, kMonteCarlo, kLatinHypercube, kOneAtATime };

/// What every case computes.
enum class SweepAnalysis { kClosedLoop, kMargins, kBoth };

/// The `sweep` section (docs/commands/sweep.md).
struct SweepParams {
  SweepMode mode = SweepMode::kGrid;
  int cases = 100;  // monte_carlo / latin_hypercube
  SweepAnalysis analysis = SweepAnalysis::kClosedLoop;
  std::vector<std::string> scenarios = {"normal"};  // built-in scenario names; each case runs each
  std::vector<SweepAxisParams> axes;                // empty: not a sweep (the command refuses it)

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Choice("mode", s.mode,
             config::Choices<SweepMode>{{"grid", SweepMode::kGrid},
                                        {"monte_carlo", SweepMode::kMonteCarlo},
                                        {"latin_hypercube", SweepMode::kLatinHypercube},
                                        {"one_at_a_time", SweepMode::kOneAtATime}});
    v.Integer("cases", s.cases, Rule::Between(1, kMaxSweepCases));
    v.Choice("analysis", s.analysis,
             config::Choices<SweepAnalysis>{{"closed_loop", SweepAnalysis::kClosedLoop},
                                            {"margins", SweepAnalysis::kMargins},
                                            {"both", SweepAnalysis::kBoth}});
    v.Strings("scenarios", s.scenarios);
    v.List("axes", s.axes);
  }
  void Check(const config::Checker& c) const;
};

}  // namespace dctsync::sim

#include "sim/params/sweep_params.hpp"

#include <algorithm>

namespace dctsync::sim {

void SweepAxisParams::Check(const config::Checker& c) const {
  c.RequireThat(!path.empty(), "path", "is empty; must name a numeric config leaf (see `dctsync config --dump`)");
  const bool has_values = !values.empty(), has_range = min || max, has_factor = factor_min || factor_max;
  const int kinds = int{has_values} + int{has_range} + int{has_factor};
  c.RequireThat(kinds > 0, "values",
                "is empty and no range is given; give values, min and max, or factor_min and factor_max");
  c.RequireThat(kinds == 1, "path",
                "'" + path + "' gives more than one of values, min/max and factor_min/factor_max; give exactly one");
  if (has_range) {
    c.RequireThat(min && max, min ? "max" : "min", "is missing; a range needs both min and max");
    c.Require(*min < *max, "min", *min, "", "must be < max (" + config::FormatNumber(*max) + "): the range is empty or inverted");
  }
  if (has_factor) {
    c.RequireThat(factor_min && factor_max, factor_min ? "factor_max" : "factor_min",
                  "is missing; a factor range needs both factor_min and factor_max");
    c.Require(*factor_min < *factor_max, "factor_min", *factor_min, "",
              "must be < factor_max (" + config::FormatNumber(*factor_max) + "): the range is empty or inverted");
  }
  c.Require(count == 0 || !has_values, "count", count, "", "applies to ranges only; remove it or give min/max");
}

void SweepParams::Check(const config::Checker& c) const {
  c.RequireThat(!scenarios.empty(), "scenarios", "is empty; name at least one scenario (see `dctsync scenarios`)");
  for (std::size_t i = 0; i < scenarios.size(); ++i)
    c.RequireThat(std::find(scenarios.begin(), scenarios.begin() + i, scenarios[i]) == scenarios.begin() + i,
                  ("scenarios[" + std::to_string(i) + "]").c_str(), "'" + scenarios[i] + "' is listed twice");
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const std::string at = "axes[" + std::to_string(i) + "]";
    for (std::size_t j = 0; j < i; ++j)
      c.RequireThat(axes[j].path != axes[i].path, (at + ".path").c_str(),
                    "'" + axes[i].path + "' is already swept by axes[" + std::to_string(j) + "]");
    if (mode == SweepMode::kGrid && axes[i].values.empty())
      c.Require(axes[i].count >= 2, (at + ".count").c_str(), axes[i].count, "",
                "a grid range needs count >= 2 points (or give values)");
  }
  if (mode != SweepMode::kGrid) return;
  double grid_cases = 1.0;
  for (const auto& axis : axes)
    grid_cases *= static_cast<double>(axis.values.empty() ? axis.count : static_cast<int>(axis.values.size()));
  c.Require(grid_cases <= kMaxSweepCases, "axes", grid_cases, "cases",
            "a grid must have at most " + std::to_string(kMaxSweepCases) +
                " cases (the limit on sweep cases); split the study or sweep fewer points per axis");
}

}  // namespace dctsync::sim

#pragma once
// design.json and design.md of `dctsync design` (docs/formats.md).

#include <optional>
#include <string>
#include <vector>

#include "sim/analysis/design_study.hpp"
#include "sim/config/config.hpp"

namespace dctsync::reports {

using sim::CompareSensitivities;
using sim::SensitivityBand;

/// The figures one loop's verdict is drawn from.
struct LoopVerdictInputs {
  bool stable = false;
  double K = 0.0;
  std::optional<double> k_max, gain_margin_dB, phase_margin_deg;
  double ms = 0.0;
};

/// Returns the verdict on one loop: stability, gain headroom to k_max, GM >= 6 dB, PM >= 45°, Ms <= 2.
std::string LoopVerdict(const LoopVerdictInputs& loop);

/// The explanation of k_max and of "—" under the loops table.
extern const char* const kKmaxNote;

/// The explanation of the loops with a predictor under their table.
extern const char* const kPredictorNote;

/// The explanation of disk margins and stabilizing regions under their table.
extern const char* const kDiskRegionNote;

/// The remark under the S/T band comparison.
extern const char* const kSensitivityBandNote;

/// Returns design.json: envelope, plant models, integrating model, tuning rules, loops (with their
/// frequency and step responses and root locus), the S/T band comparison of the first two loops.
config::Json DesignJson(const sim::DesignStudy& study, const config::Config& config);

/// Returns design.md: a readable stability-margin report of the same content with a verdict.
std::string DesignMarkdown(const sim::DesignStudy& study);

}  // namespace dctsync::reports

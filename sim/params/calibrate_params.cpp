#include "sim/params/calibrate_params.hpp"

#include <algorithm>

namespace dctsync::sim {

namespace {

// The signals a log only drives or describes (time, requests, temperature): never fitted.
bool IsInputSignal(const std::string& signal) {
  return signal == "t_s" || signal == "p1_req_Pa" || signal == "p2_req_Pa" || signal == "oil_temperature_C";
}

}  // namespace

int LogSignalIndex(const std::string& signal) {
  const auto it = std::find_if(kLogSignals.begin(), kLogSignals.end(), [&](const char* s) { return signal == s; });
  return it == kLogSignals.end() ? -1 : static_cast<int>(it - kLogSignals.begin());
}

void ExperimentParams::Check(const config::Checker& c) const {
  c.RequireThat(!file.empty(), "file", "is empty; must name a CSV log");
  if (!holdout) c.RequireThat(!fit.empty(), "fit", "is empty; name at least one signal to fit (or mark the experiment holdout)");
  for (std::size_t i = 0; i < fit.size(); ++i) {
    const std::string at = "fit[" + std::to_string(i) + "]";
    const int index = LogSignalIndex(fit[i]);
    c.RequireThat(index >= 0 && !IsInputSignal(fit[i]), at.c_str(),
                  "'" + fit[i] + "' is not a fittable signal; expected one of p1_Pa, p2_Pa, measured_position_m, "
                  "fork_position_m, sleeve_position_m, input_speed_rad_per_s");
    c.RequireThat(std::find(fit.begin(), fit.begin() + static_cast<long>(i), fit[i]) == fit.begin() + static_cast<long>(i),
                  at.c_str(), "'" + fit[i] + "' is listed twice");
    c.Require(noise.value[static_cast<std::size_t>(index)] > 0.0, ("noise." + fit[i]).c_str(),
              noise.value[static_cast<std::size_t>(index)], "",
              "must be > 0: every fitted signal needs the standard deviation of its sensor noise (SI)");
    if (kind == ExperimentKind::kCoastDown)
      c.RequireThat(fit[i] == "input_speed_rad_per_s", at.c_str(),
                    "'" + fit[i] + "': a coast_down run measures the input shaft only; fit input_speed_rad_per_s");
  }
}

void CalibrateParameterParams::Check(const config::Checker& c) const {
  c.RequireThat(!path.empty(), "path", "is empty; must name a numeric plant leaf (see `dctsync config --dump`)");
  c.Require(min < max, "min", min, "", "must be < max (" + config::FormatNumber(max) + "): the range is empty or inverted");
  if (log) c.Require(min > 0.0, "min", min, "", "must be > 0 when log is true (the fit works on log(value))");
  c.RequireThat(prior_mean.has_value() == prior_std.has_value(), prior_mean ? "prior_std" : "prior_mean",
                "is missing; a prior needs both prior_mean and prior_std");
}

}  // namespace dctsync::sim

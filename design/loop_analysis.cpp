#include "design/loop_analysis.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "design/stability.hpp"

namespace dctsync::design {

// The curves pass through the loop's own frequencies exactly.
std::vector<double> ResponseGrid(const FrequencyFunction& f, const Margins& m, int points) {
  return ResponseGrid(f.NaturalRange(), m, points);
}

std::vector<double> ResponseGrid(std::pair<double, double> natural_range, const Margins& m, int points) {
  std::vector<double> grid = LogGrid(natural_range.first, natural_range.second, points);
  const double lo = grid.front(), hi = grid.back();
  auto add = [&](double w) { if (w > lo && w < hi) grid.push_back(w); };
  for (const auto& c : m.gain_crossovers) add(c.frequency_rad_per_s);
  for (const auto& c : m.phase_crossovers) add(c.frequency_rad_per_s);
  for (double w : {m.ms_frequency_rad_per_s, m.mt_frequency_rad_per_s, m.disk.frequency_rad_per_s}) add(w);
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  return grid;
}

namespace {

// Fills the parts common to both domains from the loop at K and the shape at K = 1.
template <typename Model>
LoopAnalysis Analyze(const PidController& controller, const Model& c, const Model& loop, const Model& shape,
                     const LoopAnalysisOptions& o) {
  LoopAnalysis a;
  a.controller = controller;
  a.controller_tf = c;
  a.open_loop = loop;
  a.gain_limit = LargestStableGain(shape);
  a.closed_loop_stable = IsClosedLoopStable(loop);
  const FrequencyFunction f = ToFrequencyFunction(loop);
  const std::pair<double, double> range = f.NaturalRange();  // the margin grid's and the responses'
  a.margins = ComputeMargins(f, SampleOnMarginGrid(f, range, o.margins), o.margins);
  if (!a.closed_loop_stable) a.margins.disk = DiskMarginFromAlpha(0.0, 0.0);  // no robustness to lose
  a.step = ClosedLoopStep(loop, o.step);
  a.open_loop_response = ComputeFrequencyResponse(f, ResponseGrid(range, a.margins, o.frequency_points));
  a.sensitivities = ComputeSensitivities(a.open_loop_response);
  return a;
}

}  // namespace

LoopAnalysis AnalyzeLoop(const TransferFunction& plant, const PidController& controller,
                         const LoopAnalysisOptions& options) {
  ValidatePlant(plant);
  const TransferFunction c = ContinuousPid(controller);
  return Analyze(controller, c, Series(c, plant), Series(ContinuousPid(WithGain(controller, 1.0)), plant), options);
}

LoopAnalysis AnalyzeLoop(const DiscreteTransferFunction& plant, const PidController& controller,
                         int control_delay_samples, const LoopAnalysisOptions& options) {
  ValidatePlant(plant);
  if (control_delay_samples < 0) {
    throw std::invalid_argument("control_delay_samples = " + std::to_string(control_delay_samples) + "; must be >= 0");
  }
  const double T = plant.sample_time_s;
  const DiscreteTransferFunction c = DiscretePid(controller, T);
  const DiscreteTransferFunction path = Series(plant, PureDelay(control_delay_samples, T));
  return Analyze(controller, c, Series(c, path), Series(DiscretePid(WithGain(controller, 1.0), T), path), options);
}

}  // namespace dctsync::design

#include "design/smith_loop.hpp"

#include <stdexcept>

#include "design/stability.hpp"

namespace dctsync::design {

namespace {
// G_a + sign·G_b over the common denominator, delays folded in.
DiscreteTransferFunction Combine(const DiscreteTransferFunction& a, const DiscreteTransferFunction& b, double sign) {
  ValidateStructure(a);
  ValidateStructure(b);
  if (a.sample_time_s != b.sample_time_s) throw std::invalid_argument("Sum/Difference: sample times differ");
  const DiscreteTransferFunction fa = FoldDelay(a), fb = FoldDelay(b);
  return {fa.num * fb.den + sign * (fb.num * fa.den), fa.den * fb.den, a.sample_time_s, 0};
}
}  // namespace

DiscreteTransferFunction Sum(const DiscreteTransferFunction& a, const DiscreteTransferFunction& b) {
  return Combine(a, b, 1.0);
}

DiscreteTransferFunction Difference(const DiscreteTransferFunction& a, const DiscreteTransferFunction& b) {
  return Combine(a, b, -1.0);
}

SmithLoopAnalysis AnalyzeSmithLoop(const DiscreteTransferFunction& plant, const DiscreteTransferFunction& model,
                                   const DiscreteTransferFunction& model_delay_free, const PidController& pid,
                                   const MarginOptions& options) {
  Validate(pid);
  const double ts = plant.sample_time_s;
  const DiscreteTransferFunction correction = Difference(model_delay_free, model);
  SmithLoopAnalysis out;
  out.controller = Feedback(DiscretePid(pid, ts), correction);
  out.open_loop = Series(out.controller, plant);
  // 1 + C/(1 + CΔ)·P = (1 + C(Δ + P))/(1 + CΔ): the closed loop's poles are those of
  // 1 + K·C0·(P + Δ) (and of the model, which the predictor cannot move).
  const DiscreteTransferFunction c0 = DiscretePid(WithGain(pid, 1.0), ts);
  out.gain_limit = LargestStableGain(Series(c0, Sum(plant, correction)));
  out.closed_loop_stable = IsClosedLoopStable(out.open_loop);
  out.margins = ComputeMargins(out.open_loop, options);
  return out;
}

}  // namespace dctsync::design

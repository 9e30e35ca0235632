#include "design/smith_loop.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "design/stability.hpp"

namespace dctsync::design {

namespace {

// p without its roots at z = 0 (their number in `zeros`).
Polynomial WithoutZeroRoots(const Polynomial& p, int& zeros) {
  zeros = p.RootMultiplicityAtZero();
  std::vector<double> ascending = p.Ascending();
  ascending.erase(ascending.begin(), ascending.begin() + zeros);
  return Polynomial(std::vector<double>(ascending.rbegin(), ascending.rend()));
}

// G_a + sign·G_b, delays folded in. Denominators equal up to a factor c·z^k (one plant sampled
// with different delays, as a Smith predictor's models) are combined over the larger, so that
// no pole is doubled and none is left uncancelled by rounding; others over their product.
DiscreteTransferFunction Combine(const DiscreteTransferFunction& a, const DiscreteTransferFunction& b, double sign) {
  ValidateStructure(a);
  ValidateStructure(b);
  if (a.sample_time_s != b.sample_time_s) throw std::invalid_argument("Sum/Difference: sample times differ");
  const DiscreteTransferFunction fa = FoldDelay(a), fb = FoldDelay(b);
  int za = 0, zb = 0;
  const Polynomial ca = WithoutZeroRoots(fa.den, za), cb = WithoutZeroRoots(fb.den, zb);
  if (ca.Degree() == cb.Degree()) {
    const double ratio = cb.Leading() / ca.Leading();
    double largest = 0.0, difference = 0.0;
    for (int i = 0; i <= ca.Degree(); ++i) {
      largest = std::max(largest, std::abs(ca.Coefficient(i)));
      difference = std::max(difference, std::abs(ratio * ca.Coefficient(i) - cb.Coefficient(i)));
    }
    if (difference <= 1e-12 * std::abs(ratio) * largest) {
      const int z = std::max(za, zb);
      const Polynomial num = fa.num * Polynomial::Monomial(1.0, z - za) +
                             (sign / ratio) * (fb.num * Polynomial::Monomial(1.0, z - zb));
      // An exact cancellation leaves no coefficients: the zero function.
      return {num.Degree() < 0 ? Polynomial{0.0} : num, ca * Polynomial::Monomial(1.0, z), a.sample_time_s, 0};
    }
  }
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
                                   const LoopAnalysisOptions& options) {
  Validate(pid);
  const double ts = plant.sample_time_s;
  const DiscreteTransferFunction correction = Difference(model_delay_free, model);
  SmithLoopAnalysis out;
  out.controller = Feedback(DiscretePid(pid, ts), correction);
  out.open_loop = Series(out.controller, plant);
  // 1 + C/(1 + CΔ)·P = (1 + C(Δ + P))/(1 + CΔ): the closed loop's poles are those of
  // 1 + K·C0·(P + Δ) (and of the model, which the predictor cannot move).
  const DiscreteTransferFunction c0 = DiscretePid(WithGain(pid, 1.0), ts);
  const DiscreteTransferFunction characteristic = Sum(plant, correction);
  out.gain_limit = LargestStableGain(Series(c0, characteristic));
  // Stability from that characteristic equation: the model's own poles (an integrator at z = 1
  // for the transport model) stay in open_loop's closed loop uncancelled only by rounding.
  out.closed_loop_poles = ClosedLoopPoles(Series(DiscretePid(pid, ts), characteristic));
  const GainLimit& g = out.gain_limit;
  out.closed_loop_stable = g.status == GainLimitStatus::kUnlimited ||
                           (g.status == GainLimitStatus::kLimited && g.k_max && pid.K < *g.k_max);
  AddMarginsAndSensitivities(out, options);
  return out;
}

}  // namespace dctsync::design

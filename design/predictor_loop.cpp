#include "design/predictor_loop.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "design/stability.hpp"
#include "design/state_space.hpp"

namespace dctsync::design {

namespace {

void ValidatePredictor(const LinearPredictor& p) {
  const Eigen::Index n = p.A.rows();
  if (p.A.cols() != n || p.B_output.size() != n || p.B_input.size() != n || p.C.size() != n)
    throw std::invalid_argument("LinearPredictor: A must be n×n and B_output, B_input, C of length n = " +
                                std::to_string(n));
  if (!p.A.allFinite() || !p.B_output.allFinite() || !p.B_input.allFinite() || !p.C.allFinite() ||
      !std::isfinite(p.D_output) || !std::isfinite(p.D_input))
    throw std::invalid_argument("LinearPredictor: every entry must be finite");
  if (!(p.sample_time_s > 0.0))
    throw std::invalid_argument("LinearPredictor: sample_time_s = " + std::to_string(p.sample_time_s) + "; must be > 0");
}

}  // namespace

PredictorTransferFunctions ToTransferFunctions(const LinearPredictor& p) {
  ValidatePredictor(p);
  auto realize = [&](const Eigen::VectorXd& b, double d) {
    RationalFunction r = ToRational(StateSpace{p.A, b, p.C, d});
    if (r.num.Degree() < 0) r.num = {0.0};
    return DiscreteTransferFunction{r.num, r.den, p.sample_time_s, 0};
  };
  PredictorTransferFunctions out{realize(p.B_output, p.D_output), realize(p.B_input, p.D_input)};
  out.from_input.den = out.from_output.den;  // det(zI − A) of the same A: the same coefficients
  return out;
}

void AddMarginsAndSensitivities(PredictorLoopAnalysis& loop, const LoopAnalysisOptions& options) {
  loop.margins = ComputeMargins(loop.open_loop, options.margins);
  const FrequencyFunction f = ToFrequencyFunction(loop.open_loop);
  loop.sensitivities = ComputeSensitivities(f, ResponseGrid(f, loop.margins, options.frequency_points));
}

PredictorLoopAnalysis AnalyzePredictorLoop(const DiscreteTransferFunction& plant, const LinearPredictor& predictor,
                                           const PidController& pid, const LoopAnalysisOptions& options) {
  Validate(pid);
  ValidatePlant(plant);
  const double ts = plant.sample_time_s;
  if (predictor.sample_time_s != ts) throw std::invalid_argument("AnalyzePredictorLoop: sample times differ");
  const PredictorTransferFunctions h = ToTransferFunctions(predictor);
  const DiscreteTransferFunction p = FoldDelay(plant);
  const Polynomial& e = h.from_output.den;
  // H_u + H_y·P over the one denominator E·D_P (no factor counted twice, so the closed-loop
  // polynomial den_C·E·D_P + num_C·(N_u·D_P + N_y·N_P) has exactly the loop's poles).
  const DiscreteTransferFunction feedback_path{h.from_input.num * p.den + h.from_output.num * p.num, e * p.den, ts, 0};
  const DiscreteTransferFunction c = FoldDelay(DiscretePid(pid, ts));
  PredictorLoopAnalysis out;
  out.controller = {c.num * h.from_output.num, c.den * e + c.num * h.from_input.num, ts, 0};
  out.open_loop = Series(out.controller, plant);
  out.gain_limit = LargestStableGain(Series(DiscretePid(WithGain(pid, 1.0), ts), feedback_path));
  out.closed_loop_poles = ClosedLoopPoles(Series(c, feedback_path));
  out.closed_loop_stable = true;
  for (const auto& z : out.closed_loop_poles) out.closed_loop_stable = out.closed_loop_stable && std::abs(z) < 1.0;
  AddMarginsAndSensitivities(out, options);
  return out;
}

}  // namespace dctsync::design

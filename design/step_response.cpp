#include "design/step_response.hpp"

#include <algorithm>
#include <cmath>

#include "design/frequency_function.hpp"
#include "design/sampled_state_space.hpp"
#include "design/stability.hpp"
#include "design/zoh.hpp"

namespace dctsync::design {

namespace {

// Largest pole radius of a discrete polynomial's roots (0 for a constant).
double MaxRadius(const Polynomial& p) {
  double r = 0.0;
  if (p.Trimmed().Degree() >= 1)
    for (auto z : p.Roots()) r = std::max(r, std::abs(z));
  return r;
}

// Automatic duration from the slowest pole radius r (< 1) at sample time T.
double AutoDuration(double radius, double T, int delay_samples) {
  const double tc = radius > 0.0 ? -T / std::log(radius) : T;
  return std::max(20.0 * T, 8.0 * tc + delay_samples * T);
}

StepResponse Run(const SampledStateSpace& s, double duration_s, int max_samples, bool feedback) {
  // Clamped as a double first: a slow pole's duration over T may exceed int's range (or be NaN).
  const double samples = std::ceil(duration_s / s.sample_time_s) + 1.0;
  const int n = !(samples > 2.0) ? 2 : samples < max_samples ? static_cast<int>(samples) : std::max(2, max_samples);
  const std::vector<double> r(static_cast<std::size_t>(n), 1.0);
  StepResponse out;
  out.output = feedback ? SimulateUnityFeedback(s, r) : Simulate(s, r);
  out.time_s.resize(out.output.size());
  for (std::size_t k = 0; k < out.time_s.size(); ++k) out.time_s[k] = static_cast<double>(k) * s.sample_time_s;
  return out;
}

StepResult Unstable(StepResponse response, StepStatus status) {
  StepResult r{std::move(response), {}};
  r.info.status = status;
  return r;
}

// Fine step for simulating a continuous model: 1/20 of its fastest time scale.
double FineStep(const TransferFunction& g, const StepOptions& o) {
  if (o.continuous_step_s > 0.0) return o.continuous_step_s;
  const auto range = ToFrequencyFunction(g).NaturalRange();
  return 0.05 / (range.second / 100.0);
}

}  // namespace

StepInfo ComputeStepInfo(const StepResponse& response, double final_value, double settling_band) {
  StepInfo info;
  info.final_value = final_value;
  const auto& y = response.output;
  const auto& t = response.time_s;
  const auto peak = std::max_element(y.begin(), y.end(), [&](double a, double b) {
    return (final_value >= 0 ? a < b : a > b);
  });
  info.peak_value = *peak;
  info.peak_time_s = t[static_cast<std::size_t>(peak - y.begin())];
  const double scale = std::abs(final_value);
  if (scale == 0.0) {
    info.status = StepStatus::kNotSettled;
    return info;
  }
  info.overshoot_pct = std::max(0.0, (*peak - final_value) / final_value * 100.0);
  // Interpolated first time y/final reaches a level.
  auto first_reach = [&](double level) -> std::optional<double> {
    for (std::size_t k = 1; k < y.size(); ++k) {
      const double a = y[k - 1] / final_value, b = y[k] / final_value;
      if (a < level && b >= level) return t[k - 1] + (level - a) / (b - a) * (t[k] - t[k - 1]);
    }
    return std::nullopt;
  };
  const auto t10 = first_reach(0.1), t90 = first_reach(0.9);
  if (t10 && t90) info.rise_time_s = *t90 - *t10;
  const double band = settling_band * scale;
  std::size_t last_out = y.size();
  for (std::size_t k = y.size(); k-- > 0;) {
    if (std::abs(y[k] - final_value) > band) { last_out = k; break; }
  }
  if (last_out == y.size()) {
    info.settling_time_s = 0.0;
    info.status = StepStatus::kSettled;
  } else if (last_out + 1 < y.size()) {
    // Interpolate where |y − final| re-enters the band between last_out and last_out + 1.
    const double ea = std::abs(y[last_out] - final_value), eb = std::abs(y[last_out + 1] - final_value);
    info.settling_time_s = t[last_out] + (ea - band) / (ea - eb) * (t[last_out + 1] - t[last_out]);
    info.status = StepStatus::kSettled;
  } else {
    info.status = StepStatus::kNotSettled;
  }
  return info;
}

StepResult ClosedLoopStep(const DiscreteTransferFunction& loop, const StepOptions& o) {
  ValidateStructure(loop);
  const DiscreteTransferFunction f = FoldDelay(loop);
  const double radius = MaxRadius(f.den + f.num);
  const SampledStateSpace s = ToSampledStateSpace(loop);
  if (!(radius < 1.0)) return Unstable(Run(s, o.duration_s > 0 ? o.duration_s : 50 * loop.sample_time_s, o.max_samples, true), StepStatus::kUnstable);
  const double duration = o.duration_s > 0 ? o.duration_s : AutoDuration(radius, loop.sample_time_s, loop.delay_samples);
  StepResponse r = Run(s, duration, o.max_samples, true);
  const double final_value = f.num(1.0) / (f.den(1.0) + f.num(1.0));
  StepInfo info = ComputeStepInfo(r, final_value, o.settling_band);
  return {std::move(r), info};
}

StepResult ClosedLoopStep(const TransferFunction& loop, const StepOptions& o) {
  ValidateStructure(loop);
  // Without delay the closed loop is rational: its step is exact at the samples.
  if (loop.input_delay_s == 0.0) {
    if (!IsClosedLoopStable(loop)) return Unstable(OpenLoopStep(Feedback(loop, {{1.0}, {1.0}, 0.0}), o).response, StepStatus::kUnstable);
    return OpenLoopStep(Feedback(loop, {{1.0}, {1.0}, 0.0}), o);
  }
  double h = FineStep(loop, o);
  SampledStateSpace s = Sample(loop, h);
  if (!IsClosedLoopStable(loop)) return Unstable(Run(s, o.duration_s > 0 ? o.duration_s : 200 * h, o.max_samples, true), StepStatus::kUnstable);
  double duration = o.duration_s;
  if (duration <= 0.0) {
    // The slowest closed-loop time constant from a sampling whose folded delay stays within
    // kMaxFoldedDelaySamples (the roots of a polynomial of degree τ/h would be unaffordable).
    constexpr double kMaxFoldedDelaySamples = 200.0;
    const double h_roots = std::max(h, loop.input_delay_s / kMaxFoldedDelaySamples);
    const SampledStateSpace coarse = h_roots == h ? s : Sample(loop, h_roots);
    const DiscreteTransferFunction d = FoldDelay(ToDiscreteTransferFunction(coarse));
    duration = AutoDuration(std::min(MaxRadius(d.den + d.num), 1.0 - 1e-12), h_roots, coarse.delay_samples);
  }
  if (duration / h > o.max_samples - 1) {
    h = duration / (o.max_samples - 1);
    s = Sample(loop, h);
  }
  StepResponse r = Run(s, duration, o.max_samples, true);
  const double final_value = loop.num(0.0) / (loop.den(0.0) + loop.num(0.0));
  StepInfo info = ComputeStepInfo(r, final_value, o.settling_band);
  return {std::move(r), info};
}

StepResult OpenLoopStep(const DiscreteTransferFunction& plant, const StepOptions& o) {
  ValidateStructure(plant);
  const double radius = MaxRadius(plant.den);
  const SampledStateSpace s = ToSampledStateSpace(plant);
  if (!(radius < 1.0)) return Unstable(Run(s, o.duration_s > 0 ? o.duration_s : 50 * plant.sample_time_s, o.max_samples, false), StepStatus::kUnbounded);
  const double duration = o.duration_s > 0 ? o.duration_s : AutoDuration(radius, plant.sample_time_s, plant.delay_samples);
  StepResponse r = Run(s, duration, o.max_samples, false);
  StepInfo info = ComputeStepInfo(r, DcGain(plant), o.settling_band);
  return {std::move(r), info};
}

StepResult OpenLoopStep(const TransferFunction& plant, const StepOptions& o) {
  ValidateStructure(plant);
  double h = FineStep(plant, o);
  const auto poles = plant.den.Roots();
  const bool bounded = std::all_of(poles.begin(), poles.end(), [](auto p) { return p.real() < 0.0; });
  double slowest = 0.0;
  for (auto p : poles) slowest = std::max(slowest, std::exp(p.real() * h));
  double duration = o.duration_s > 0 ? o.duration_s
                    : bounded ? AutoDuration(slowest, h, static_cast<int>(plant.input_delay_s / h))
                              : 200 * h;
  if (duration / h > o.max_samples - 1) h = duration / (o.max_samples - 1);
  StepResponse r = Run(Sample(plant, h), duration, o.max_samples, false);
  if (!bounded) return Unstable(std::move(r), StepStatus::kUnbounded);
  StepInfo info = ComputeStepInfo(r, DcGain(plant), o.settling_band);
  return {std::move(r), info};
}

}  // namespace dctsync::design

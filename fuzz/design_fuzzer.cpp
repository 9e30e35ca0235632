// The design analysis of a user plant given by num/den/delay (RunDesignStudy, as `dctsync design`
// with design.plant), on any finite coefficients, with the properties the mathematics gives:
// - a continuous strictly proper loop has disk margin α <= 2 (|S − 1/2| → 1/2 as ω → ∞);
// - below a finite k_max the loop is stable (k_max and the closed-loop poles agree), and a loop
//   with an unlimited gain has a stabilizing K interval without end;
// - a stable loop with a finite k_max has a phase crossover whose gain margin is k_max/K.
//
// Input: byte 0 chooses the domain, the variable and the controller type; bytes 1 and 2 the
// degrees of num and den (0..7); then two bytes per number: a signed mantissa m and an exponent e,
// the value m/16·10^(e mod 13 − 6).

#include <cmath>
#include <cstring>
#include <vector>

#include "fuzz/fuzz_target.hpp"
#include "sim/analysis/design_study.hpp"

namespace {

using namespace dctsync;

// Reads the input front to back; past its end every read gives zero.
class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t Byte() { return at_ < size_ ? data_[at_++] : 0; }
  double Number() {
    const auto mantissa = static_cast<std::int8_t>(Byte());
    const int exponent = Byte() % 13 - 6;
    return mantissa / 16.0 * std::pow(10.0, exponent);
  }
  double Magnitude() { return std::abs(Number()); }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

bool StrictlyProper(const design::TransferFunction& g) { return g.num.Trimmed().Degree() < g.den.Trimmed().Degree(); }

void CheckLoop(const sim::LoopStudy& loop, bool continuous) {
  const design::LoopAnalysis& a = loop.analysis;
  const double K = a.controller.K;
  const auto& limit = a.gain_limit;
  if (continuous && a.closed_loop_stable && StrictlyProper(std::get<design::TransferFunction>(a.open_loop)))
    fuzz::Require(a.margins.disk.alpha <= 2.0, loop.name + ": disk margin α = " + std::to_string(a.margins.disk.alpha) +
                                                   " > 2 on a strictly proper continuous loop");
  if (limit.status == design::GainLimitStatus::kLimited && limit.k_max && K < *limit.k_max * (1 - 1e-6))
    fuzz::Require(a.closed_loop_stable, loop.name + ": K = " + std::to_string(K) + " < k_max = " +
                                            std::to_string(*limit.k_max) + " but the closed loop is unstable");
  if (limit.status == design::GainLimitStatus::kUnlimited) {
    fuzz::Require(a.closed_loop_stable, loop.name + ": k_max unlimited but the closed loop is unstable");
    if (!loop.region.K_intervals.empty())
      fuzz::Require(std::isinf(loop.region.K_intervals.back().second),
                    loop.name + ": k_max unlimited but the last K interval ends at " +
                        std::to_string(loop.region.K_intervals.back().second));
  }
  if (a.closed_loop_stable && limit.status == design::GainLimitStatus::kLimited && limit.k_max) {
    const double ratio = *limit.k_max / K;
    bool found = false;
    for (const auto& c : a.margins.phase_crossovers) found = found || std::abs(c.value - ratio) <= 1e-3 * ratio;
    fuzz::Require(found, loop.name + ": k_max/K = " + std::to_string(ratio) + " is no phase crossover's gain margin");
  }
}

}  // namespace

DCTSYNC_FUZZ_TARGET(design) {
  Reader in(data, size);
  const std::uint8_t choice = in.Byte();
  const int num_degree = in.Byte() % 8, den_degree = in.Byte() % 8;
  sim::UserPlantParams plant;
  plant.num.resize(num_degree + 1);
  plant.den.resize(den_degree + 1);
  for (double& c : plant.num) c = in.Number();
  for (double& c : plant.den) c = in.Number();
  plant.variable = choice & 1 ? sim::PlantVariable::kZ : sim::PlantVariable::kS;
  if (plant.variable == sim::PlantVariable::kS) plant.input_delay_s = in.Magnitude();
  else plant.delay_samples = in.Byte() % 8;
  config::Config config;
  config.design.plant = plant;
  config.design.domain = choice & 2 ? sim::DesignDomain::kDiscrete : sim::DesignDomain::kContinuous;
  config.design.sample_time_s = in.Magnitude();
  config.design.control_delay_samples = in.Byte() % 4;
  sim::DesignControllerParams controller;
  controller.name = "fuzzed";
  controller.type = static_cast<sim::ControllerType>((choice >> 2) % 4);
  controller.K = in.Magnitude();
  controller.Ki_per_s = in.Magnitude();
  controller.Kd_s = in.Magnitude();
  config.design.controllers = {controller};
  config.design.frequency_points = 200;
  config.design.region_points = 30;
  try {
    config::Validate(config, "", config::SourceMap{});
    const sim::DesignStudy study = sim::RunDesignStudy(config);
    for (const auto& loop : study.loops) CheckLoop(loop, study.domain == sim::DesignDomain::kContinuous);
  } catch (const config::InputError&) {
  }
  return 0;
}

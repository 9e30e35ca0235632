#pragma once
// The uncertainty set a tuned controller must hold over, in one place (docs/model.md, what
// is uncertain): table 5.1's parameters, the detent profile, the actuator delay, the
// input-shaft drag (scale and temperature law), the masses and J_i, sensor backlash and noise.
// Every parameter is drawn uniform in its range from a seeded stream; the controller's beliefs
// (the nominal `plant` section) stay unchanged, so e.g. the drag compensation no longer knows
// the true drag law.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/config/config.hpp"

namespace dctsync::optimize {

/// One uncertain parameter: a truth factor on the nominal value, or an absolute plant value.
struct UncertainParameter {
  std::string name;       // the truth factor's or sensor field's config name
  std::string path;       // the config leaf the draw sets, e.g. "scenario.truth.factors.cone_friction"
  bool absolute = false;  // true: the value replaces the leaf; false: a factor multiplying it
  double low = 0.0;
  double high = 0.0;
  std::string reason;     // where the range comes from
  double sim::TruthFactors::*factor = nullptr;     // set when !absolute
  void (*set_value)(sim::PlantParams&, double) = nullptr;  // set when absolute
};

/// Returns the uncertainty set around `nominal`: each truth factor in [spread_low, spread_high]
/// (the thesis' ±50 %: tune.monte_carlo_factor_low/high) cut to the physical range docs/reference.md
/// gives for it, and in absolute ranges the sensor's backlash and noise and the dog teeth's count,
/// backlash, chamfer friction and restitution.
std::vector<UncertainParameter> UncertaintySet(const sim::PlantParams& nominal, double spread_low, double spread_high);

/// One draw of the set: a value per parameter, in the order of UncertaintySet.
struct UncertaintyDraw {
  std::vector<double> values;
};

/// Independent streams of draws: the tuning set's, the held-out validation's and the ensemble's selection.
enum class DrawStream : std::uint64_t {
  kTuning = 0x7475'6e65'0000'0000ULL,
  kValidation = 0x7661'6c69'0000'0000ULL,
  kSelection = 0x7365'6c65'0000'0000ULL,
};

/// Returns draw `index` of `stream` from DeriveSeed(seed, stream + index): each value uniform in its range.
UncertaintyDraw Draw(const std::vector<UncertainParameter>& set, std::uint64_t seed, DrawStream stream, int index);

/// Applies `draw` to `config`: truth factors multiply the scenario's own, absolute values replace the
/// plant's fields (the sensor and the dog teeth's contact are truth only: the control software never
/// reads them).
void ApplyDraw(const std::vector<UncertainParameter>& set, const UncertaintyDraw& draw, config::Config& config);

/// Returns the drawn values by parameter name (for tune.json).
config::Json DrawJson(const std::vector<UncertainParameter>& set, const UncertaintyDraw& draw);

/// Returns the set as tune.json lists it: name, path, absolute, low, high, reason.
config::Json UncertaintySetJson(const std::vector<UncertainParameter>& set);

}  // namespace dctsync::optimize

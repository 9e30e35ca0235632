#include "optimize/tuning/uncertainty_set.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "optimize/solver/random.hpp"

namespace dctsync::optimize {

namespace {

using F = sim::TruthFactors;

// A factor in the spread, cut to [range_low, range_high] / nominal (the physical range of docs/reference.md).
std::pair<double, double> Cut(double spread_low, double spread_high, double nominal, double range_low,
                              double range_high) {
  const double low = std::max(spread_low, range_low / nominal);
  const double high = std::min(spread_high, range_high / nominal);
  return low <= high ? std::pair{low, high} : std::pair{1.0, 1.0};
}

}  // namespace

std::vector<UncertainParameter> UncertaintySet(const sim::PlantParams& nominal, double lo, double hi) {
  std::vector<UncertainParameter> set;
  auto factor = [&](const char* name, double F::*member, std::pair<double, double> range, const char* reason) {
    set.push_back({name, std::string("scenario.truth.factors.") + name, false, range.first, range.second, reason,
                   member, nullptr});
  };
  const std::pair<double, double> spread{lo, hi};
  const char* const table51 = "table 5.1 (the thesis' ±50 % spread)";
  factor("actuator_delay", &F::actuator_delay, spread, "table 5.1; ch. 6: the system delay may vary between vehicles");
  factor("valve_time_constant", &F::valve_time_constant, spread, table51);
  factor("fork_viscous_friction", &F::fork_viscous_friction, spread, table51);
  factor("fork_coulomb_friction", &F::fork_coulomb_friction, spread, table51);
  factor("fork_static_friction", &F::fork_static_friction, spread, table51);
  factor("coupling_stiffness", &F::coupling_stiffness, spread, table51);
  factor("coupling_damping", &F::coupling_damping, spread, table51);
  factor("sleeve_dynamic_friction", &F::sleeve_dynamic_friction, spread, table51);
  // μ_cone/sin θ_cone stays below 0.95: at 1 the cone self-locks (2.2.2).
  const auto& cone = nominal.synchronizer;
  const double self_locking = 0.95 * std::sin(cone.cone_half_angle_deg * M_PI / 180.0);
  factor("cone_friction", &F::cone_friction, Cut(lo, hi, cone.cone_friction, 0.0, self_locking),
         "table 5.1, cut where mu_cone/sin(theta_cone) reaches 0.95 (self-locking at 1, 2.2.2)");
  factor("fork_mass", &F::fork_mass, Cut(lo, hi, nominal.fork.mass_kg, 0.3, 1.0),
         "±50 % cut to the fork + piston range 0.3–1.0 kg (docs/reference.md)");
  factor("sleeve_mass", &F::sleeve_mass, Cut(lo, hi, nominal.sleeve.mass_kg, 0.2, 0.5),
         "±50 % cut to the sleeve range 0.2–0.5 kg (docs/reference.md)");
  factor("input_inertia", &F::input_inertia, Cut(lo, hi, nominal.shafts.input_inertia_kg_m2, 0.001, 0.004),
         "±50 % cut to the DCT sub-shaft range 0.001–0.004 kg m2 (docs/reference.md)");
  double peak_N = 0.0;
  for (double f : nominal.sleeve.detent.forces_N) peak_N = std::max(peak_N, std::fabs(f));
  factor("detent_force", &F::detent_force, peak_N > 0.0 ? Cut(lo, hi, peak_N, 30.0, 150.0) : spread,
         "ch. 6: the detent magnitude must be calibrated; ±50 % cut to the peak-force range 30–150 N (docs/reference.md)");
  // The turning points are machined positions: ±10 % moves the 4.5 mm zero crossing by ±0.45 mm;
  // ±50 % would move the neutral notch's edge past the synchronization position.
  factor("detent_position", &F::detent_position, {0.9, 1.1},
         "ch. 6: the positions where the detent turns must be calibrated; ±10 % (±0.45 mm at 4.5 mm)");
  factor("drag", &F::drag, spread, "ch. 6: the input-shaft drag is uncertain; ±50 % on its scale");
  factor("drag_viscosity_100C", &F::drag_viscosity_100C, spread,
         "the oil's temperature law: nu(100 C) ±50 % with nu(40 C) kept (Walther slope)");
  auto value = [&](const char* path, double low, double high, void (*set_value)(sim::PlantParams&, double),
                   const char* reason) {
    const std::string p(path);
    set.push_back({p.substr(p.rfind('.') + 1), p, true, low, high, reason, nullptr, set_value});
  };
  value("plant.sensor.backlash_m", 0.0, 2.0e-4, [](sim::PlantParams& p, double v) { p.sensor.backlash_m = v; },
        "0 to the 0.2 mm of the parameter-variation cases (5.5)");
  value("plant.sensor.position_noise_m", 0.0, 1.0e-5, [](sim::PlantParams& p, double v) { p.sensor.position_noise_m = v; },
        "0 to one resolution step (0.01 mm, estimate)");
  value("plant.sensor.speed_noise_rad_per_s", 0.0, 0.5,
        [](sim::PlantParams& p, double v) { p.sensor.speed_noise_rad_per_s = v; },
        "0 to 0.5 rad/s (estimate: a tenth of the thesis' Omega_end = 5 rad/s)");
  // The dog teeth (docs/reference.md estimates; the control software never reads them): the count with the
  // chamfer angle and radius kept, so that the roof (1.3–1.8 mm) still spans the thesis' zone, the
  // backlash, and the contact's friction and restitution.
  value("plant.sleeve.dog_teeth.tooth_count", 30.0, 42.0,
        [](sim::PlantParams& p, double v) { p.sleeve.dog_teeth.tooth_count = static_cast<int>(std::lround(v)); },
        "30 to 42 teeth (25–45 estimated for passenger cars), rounded to an integer");
  value("plant.sleeve.dog_teeth.backlash_m", 0.05e-3, 0.5e-3,
        [](sim::PlantParams& p, double v) { p.sleeve.dog_teeth.backlash_m = v; }, "0.05–0.5 mm (estimate)");
  value("plant.sleeve.dog_teeth.chamfer_friction", 0.0, 0.15,
        [](sim::PlantParams& p, double v) { p.sleeve.dog_teeth.chamfer_friction = v; }, "0–0.15, steel on steel in oil");
  value("plant.sleeve.dog_teeth.restitution", 0.1, 0.6,
        [](sim::PlantParams& p, double v) { p.sleeve.dog_teeth.restitution = v; },
        "0.1–0.6 (estimate: an oil-damped steel impact, up to the end stop's 0.5)");
  return set;
}

UncertaintyDraw Draw(const std::vector<UncertainParameter>& set, std::uint64_t seed, DrawStream stream, int index) {
  std::mt19937_64 rng(DeriveSeed(seed, static_cast<std::uint64_t>(stream) + static_cast<std::uint64_t>(index)));
  UncertaintyDraw d;
  for (const auto& p : set) d.values.push_back(p.low + (p.high - p.low) * Uniform01(rng));
  return d;
}

void ApplyDraw(const std::vector<UncertainParameter>& set, const UncertaintyDraw& draw, config::Config& config) {
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (set[i].absolute) set[i].set_value(config.plant, draw.values[i]);
    else config.scenario.truth.factors.*set[i].factor *= draw.values[i];
  }
}

config::Json DrawJson(const std::vector<UncertainParameter>& set, const UncertaintyDraw& draw) {
  config::Json out = config::Json::object();
  for (std::size_t i = 0; i < set.size(); ++i) out[set[i].path] = draw.values[i];
  return out;
}

config::Json UncertaintySetJson(const std::vector<UncertainParameter>& set) {
  config::Json out = config::Json::array();
  for (const auto& p : set)
    out.push_back({{"name", p.name}, {"path", p.path}, {"absolute", p.absolute}, {"low", p.low}, {"high", p.high},
                   {"reason", p.reason}});
  return out;
}

}  // namespace dctsync::optimize

#include "sim/params/design_params.hpp"

#include <cmath>
#include <set>

namespace dctsync::sim {

void UserPlantParams::Check(const config::Checker& c) const {
  c.RequireThat(!den.empty(), "den", "is empty; must have at least 2 coefficients (degree >= 1)");
  c.RequireThat(!num.empty(), "num", "is empty; must have at least 1 coefficient");
  for (std::size_t i = 0; i < num.size(); ++i)
    c.Require(std::isfinite(num[i]), ("num[" + std::to_string(i) + "]").c_str(), num[i], "", "must be finite");
  for (std::size_t i = 0; i < den.size(); ++i)
    c.Require(std::isfinite(den[i]), ("den[" + std::to_string(i) + "]").c_str(), den[i], "", "must be finite");
  c.Require(den.front() != 0.0, "den[0]", den.front(), "", "leading coefficient must be nonzero");
  c.RequireThat(den.size() >= 2, "den",
                "has degree 0; a plant needs a denominator of degree >= 1");
  std::size_t first_nonzero = 0;
  while (first_nonzero < num.size() && num[first_nonzero] == 0.0) ++first_nonzero;
  c.RequireThat(first_nonzero < num.size(), "num", "is all zeros; the plant would be identically 0");
  const std::size_t num_degree = num.size() - 1 - first_nonzero;
  c.RequireThat(num_degree <= den.size() - 1, "num",
                "has degree " + std::to_string(num_degree) + " > denominator degree " +
                    std::to_string(den.size() - 1) + "; the plant must be proper");
  c.Require(variable == PlantVariable::kS || input_delay_s == 0.0, "input_delay_s", input_delay_s, "s",
            "must be 0 for a plant in z; give its delay as delay_samples");
  c.Require(variable == PlantVariable::kZ || delay_samples == 0, "delay_samples", delay_samples, "samples",
            "must be 0 for a plant in s; give its delay as input_delay_s");
}

void DesignControllerParams::Check(const config::Checker& c) const {
  c.RequireThat(!name.empty(), "name", "must not be empty");
  const bool integral = type == ControllerType::kPi || type == ControllerType::kPid;
  const bool derivative = type == ControllerType::kPd || type == ControllerType::kPid;
  c.Require(integral || Ki_per_s == 0.0, "Ki_per_s", Ki_per_s, "1/s",
            "must be 0 for a controller without integral action (type 'gain' or 'pd')");
  c.Require(derivative || Kd_s == 0.0, "Kd_s", Kd_s, "s",
            "must be 0 for a controller without derivative action (type 'gain' or 'pi')");
}

void DesignParams::Check(const config::Checker& c) const {
  if (control_delay_samples)
    c.Require(std::floor(*control_delay_samples) == *control_delay_samples, "control_delay_samples",
              *control_delay_samples, "samples", "must be a whole number of samples");
  c.RequireThat(!plant || !controllers.empty(), "controllers",
                "is empty; with a user plant in design.plant, list the controllers to analyse");
  c.RequireThat(!plant || domain == DesignDomain::kContinuous || sample_time_s.has_value(), "sample_time_s",
                "is null; a discrete analysis of a user plant needs design.sample_time_s");
  const bool z_plant = plant && plant->variable == PlantVariable::kZ;
  c.RequireThat(!z_plant || domain == DesignDomain::kDiscrete, "domain",
                "is 'continuous', but design.plant.variable is 'z'; a plant in z is analysed in the discrete domain");
  c.RequireThat(!z_plant || sample_time_s.has_value(), "sample_time_s",
                "is null; a plant in z needs its sample time in design.sample_time_s");
  std::set<std::string> names;
  for (std::size_t i = 0; i < controllers.size(); ++i)
    c.RequireThat(names.insert(controllers[i].name).second, ("controllers[" + std::to_string(i) + "].name").c_str(),
                  "'" + controllers[i].name + "' is used twice; names key the loops in design.json");
}

}  // namespace dctsync::sim

#include "sim/plant/plant.hpp"

namespace dctsync::sim::plant {

PlantParams TruePlantParams(const config::Config& config) { return config.scenario.truth.ApplyTo(config.plant); }

}  // namespace dctsync::sim::plant

#include "sim/plant/hydraulics.hpp"

#include <algorithm>
#include <cmath>

namespace dctsync::sim::plant {

Hydraulics::Hydraulics(const HydraulicsParams& params)
    : delay_s_(params.delay_s),
      time_constant_s_(params.valve_time_constant_s),
      max_pressure_Pa_(params.max_pressure_Pa),
      area_1_m2_(params.area_1_m2),
      area_2_m2_(params.area_2_m2) {}

double Hydraulics::Saturate(double request_Pa) const { return std::clamp(request_Pa, 0.0, max_pressure_Pa_); }

double Hydraulics::Decay(double dt_s) const { return std::exp(-dt_s / time_constant_s_); }

}  // namespace dctsync::sim::plant

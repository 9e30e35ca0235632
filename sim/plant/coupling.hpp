#pragma once
// Fork–sleeve spring and damper (thesis 2.1.2, eq. 2.5, fig. 2.4).

#include "sim/params/plant_params.hpp"

namespace dctsync::sim::plant {

/// The elastic fork arm between the piston side and the sleeve attachment.
class Coupling {
 public:
  /// Builds the coupling from validated parameters (k_fs, c_fs).
  explicit Coupling(const CouplingParams& params)
      : stiffness_N_per_m_(params.stiffness_N_per_m), damping_N_s_per_m_(params.damping_N_s_per_m) {}

  /// Returns F_fs = k_fs·(l_f − l_s) + c_fs·(l̇_f − l̇_s) in N, pushing the sleeve towards +l.
  double Force(double fork_m, double fork_m_per_s, double sleeve_m, double sleeve_m_per_s) const {
    return stiffness_N_per_m_ * (fork_m - sleeve_m) + damping_N_s_per_m_ * (fork_m_per_s - sleeve_m_per_s);
  }

 private:
  double stiffness_N_per_m_;
  double damping_N_s_per_m_;
};

}  // namespace dctsync::sim::plant

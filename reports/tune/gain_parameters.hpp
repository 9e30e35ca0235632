#pragma once
// The parameters a gain table lists, with their config fields, symbols and units: the transport
// PID of each state and the seven parameters of the manual synchronization controller.

#include "sim/params/controller_params.hpp"

namespace dctsync::reports {

/// One transport state: its group under controller.transport and the thesis' state numbers.
struct TransportState {
  const char* name;
  const char* thesis_state;
  sim::StatePid sim::TransportParams::*pid;
};

/// One gain of a state's PID (eq. 4.8: u = K (e + K_i ∫e + K_d de/dt)).
struct PidGain {
  const char* name;
  const char* symbol;
  const char* unit;
  double sim::StatePid::*value;
};

/// One parameter of the manual synchronization controller (table 4.7).
struct SyncParameter {
  const char* name;
  const char* symbol;
  const char* unit;
  double sim::SyncControllerParams::*value;
};

inline constexpr TransportState kTransportStates[] = {
    {"before_sync", "±1", &sim::TransportParams::before_sync},
    {"after_sync", "±3", &sim::TransportParams::after_sync},
    {"engaging", "±4", &sim::TransportParams::engaging},
    {"disengaging", "10", &sim::TransportParams::disengaging},
};

inline constexpr PidGain kPidGains[] = {
    {"K_N_per_m", "K", "N/m", &sim::StatePid::K_N_per_m},
    {"Ki_per_s", "K_i", "1/s", &sim::StatePid::Ki_per_s},
    {"Kd_s", "K_d", "s", &sim::StatePid::Kd_s},
};

inline constexpr SyncParameter kSyncParameters[] = {
    {"f_0_N", "f_0", "N", &sim::SyncControllerParams::f_0_N},
    {"f_ss_N", "f_ss", "N", &sim::SyncControllerParams::f_ss_N},
    {"f_max_N", "f_max", "N", &sim::SyncControllerParams::f_max_N},
    {"f_end_N", "f_end", "N", &sim::SyncControllerParams::f_end_N},
    {"k_s_lo_N_per_s", "k_s,lo", "N/s", &sim::SyncControllerParams::k_s_lo_N_per_s},
    {"k_s_hi_N_per_s", "k_s,hi", "N/s", &sim::SyncControllerParams::k_s_hi_N_per_s},
    {"omega_end_rad_per_s", "Ω_end", "rad/s", &sim::SyncControllerParams::omega_end_rad_per_s},
};

}  // namespace dctsync::reports

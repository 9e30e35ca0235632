#pragma once
// The parameters a gain table lists, with their config fields, symbols and units: the transport
// PID of each state, the seven parameters of the manual synchronization controller and the state
// machine's post-release motion (the default design vector tunes all of them).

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

/// One controller parameter outside the PIDs: its group under controller (the JSON group, the CSV
/// column and C member prefix), its field, and how to read it from a controller configuration.
struct ControllerParameter {
  const char* group;
  const char* name;
  const char* symbol;
  const char* unit;
  double (*of)(const sim::ControllerParams&);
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
    {"integral_delay_s", "t_I", "s", &sim::StatePid::integral_delay_s},  // the integral enters t_I after the state begins
};

/// The manual synchronization controller (table 4.7), then the state machine's post-release motion.
inline constexpr ControllerParameter kControllerParameters[] = {
    {"sync", "f_0_N", "f_0", "N", [](const sim::ControllerParams& c) { return c.sync.f_0_N; }},
    {"sync", "f_ss_N", "f_ss", "N", [](const sim::ControllerParams& c) { return c.sync.f_ss_N; }},
    {"sync", "f_max_N", "f_max", "N", [](const sim::ControllerParams& c) { return c.sync.f_max_N; }},
    {"sync", "f_end_N", "f_end", "N", [](const sim::ControllerParams& c) { return c.sync.f_end_N; }},
    {"sync", "k_s_lo_N_per_s", "k_s,lo", "N/s", [](const sim::ControllerParams& c) { return c.sync.k_s_lo_N_per_s; }},
    {"sync", "k_s_hi_N_per_s", "k_s,hi", "N/s", [](const sim::ControllerParams& c) { return c.sync.k_s_hi_N_per_s; }},
    {"sync", "omega_end_rad_per_s", "Ω_end", "rad/s", [](const sim::ControllerParams& c) { return c.sync.omega_end_rad_per_s; }},
    {"state_machine", "ramp_rate_m_per_s", "v_ramp", "m/s",
     [](const sim::ControllerParams& c) { return c.state_machine.ramp_rate_m_per_s; }},
    {"state_machine", "engage_transition_offset_m", "Δl_±3→±4", "m",
     [](const sim::ControllerParams& c) { return c.state_machine.engage_transition_offset_m; }},
};

}  // namespace dctsync::reports

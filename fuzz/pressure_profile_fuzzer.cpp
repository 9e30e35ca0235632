// The open-loop pressure profile (scenario.pressure_profile: t_s, p1_req_Pa, p2_req_Pa), read
// as --set does, validated, then 50 ms of the open-loop plant it drives (RunOpenLoop, as
// `dctsync simulate --open-loop`). The input is the profile's JSON object.

#include "fuzz/config_round_trip.hpp"
#include "sim/plant/open_loop.hpp"

DCTSYNC_FUZZ_TARGET(pressure_profile) {
  using namespace dctsync;
  config::ConfigRequest request;
  request.sets = {"scenario.duration_s=0.05", "scenario.pressure_profile=" + fuzz::AsText(data, size)};
  const auto resolved = fuzz::TryResolve(request);
  if (!resolved) return 0;
  fuzz::RequireRoundTrip(*resolved);
  try {
    sim::plant::RunOpenLoop(resolved->config, false);
  } catch (const config::InputError&) {  // what the open loop itself refuses (exit 2 for the user)
  }
  return 0;
}

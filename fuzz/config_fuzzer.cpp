// The JSON configuration reader: merge onto the baseline, validate, derive (ResolveConfig, as
// --config FILE), then the round trip of the resolved dump.

#include "fuzz/config_round_trip.hpp"

DCTSYNC_FUZZ_TARGET(config) {
  using namespace dctsync;
  config::ConfigRequest request;
  request.config_file = "fuzz.json";
  request.config_text = fuzz::AsText(data, size);
  if (const auto resolved = fuzz::TryResolve(request)) fuzz::RequireRoundTrip(*resolved);
  return 0;
}

// The --set PATH=VALUE parser: each input line is one assignment, applied in order onto the
// baseline (optionally after a built-in scenario named on the first line as "@NAME"), then the
// round trip of the resolved dump.

#include <sstream>

#include "fuzz/config_round_trip.hpp"

DCTSYNC_FUZZ_TARGET(set) {
  using namespace dctsync;
  constexpr std::size_t kMaxAssignments = 16;
  config::ConfigRequest request;
  std::istringstream lines(fuzz::AsText(data, size));
  std::string line;
  while (std::getline(lines, line) && request.sets.size() < kMaxAssignments) {
    if (request.sets.empty() && !request.scenario_name && line.rfind('@', 0) == 0) request.scenario_name = line.substr(1);
    else request.sets.push_back(line);
  }
  if (const auto resolved = fuzz::TryResolve(request)) fuzz::RequireRoundTrip(*resolved);
  return 0;
}

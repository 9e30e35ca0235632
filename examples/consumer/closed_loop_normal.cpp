// Runs the thesis' normal scenario in closed loop through the installed dctsync::sim library and
// prints each engagement; exits 0 when every requested gear engaged.

#include <cstdio>

#include "sim/closed_loop/closed_loop.hpp"
#include "sim/config/config_loader.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

int main() {
  using namespace dctsync;
  config::ConfigRequest request;
  request.scenario_name = "normal";
  const config::ResolvedConfig resolved = config::ResolveConfig(request, sim::BuiltinScenarioPatch);
  const sim::closed_loop::ClosedLoopResult result = sim::closed_loop::RunClosedLoop(resolved.config, {});
  std::printf("normal: %s, %zu engagements\n", sim::closed_loop::RunStatusName(result.status),
              result.engagements.size());
  for (const auto& e : result.engagements)
    std::printf("  %s gear: engaged %s, sync time %.4f s, sleeve speed at the end stop %.4f m/s\n",
                e.gear == sim::Gear::kPositive ? "positive" : "negative", e.engaged ? "yes" : "no",
                e.sync_end_s - e.sync_start_s, e.sleeve_speed_at_end_stop_m_per_s);
  return result.AllEngaged() ? 0 : 1;
}

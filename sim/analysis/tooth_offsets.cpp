#include "sim/analysis/tooth_offsets.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

#include "sim/config/json_number.hpp"

namespace dctsync::sim {

namespace {

using closed_loop::EngagementMetrics;

const char* GearName(Gear gear) { return gear == Gear::kPositive ? "positive" : "negative"; }

// Returns the q-quantile of `values` (linear between order statistics; NaN if empty).
double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const double at = q * static_cast<double>(values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (at - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

void ProportionJson(config::Json& out, const char* what, const metrics::Proportion& p) {
  out[std::string(what) + "_probability"] = config::NumberOrNull(p.share);
  out[std::string(what) + "_wilson95"] = {config::NumberOrNull(p.lower), config::NumberOrNull(p.upper)};
}

}  // namespace

ToothOffsetStudy RunToothOffsets(const config::Config& config, int offsets) {
  ToothOffsetStudy study;
  study.offsets = offsets;
  for (int i = 0; i < offsets; ++i) {
    config::Config c = config;
    c.scenario.tooth_offset_fraction = (i + 0.5) / offsets;
    const closed_loop::ClosedLoopResult r = closed_loop::RunClosedLoop(c);
    if (r.status != closed_loop::RunStatus::kOk && study.all_runs_ok) {
      study.all_runs_ok = false;
      study.failed = "offset " + std::to_string(i) + " of " + std::to_string(offsets) + ": " + r.message;
    }
    if (study.per_gear.empty())
      for (const EngagementMetrics& e : r.engagements) study.per_gear.push_back({e.gear, {}, {}, {}, {}});
    for (std::size_t g = 0; g < study.per_gear.size() && g < r.engagements.size(); ++g)
      study.per_gear[g].runs.push_back(r.engagements[g]);
  }
  for (ToothOffsetGear& g : study.per_gear) {
    int clean = 0, clash = 0, undisturbed = 0;
    for (const EngagementMetrics& e : g.runs) {
      clean += e.engaged_cleanly ? 1 : 0;
      clash += e.teeth_ratcheted > 0 ? 1 : 0;
      undisturbed += e.engaged && e.teeth_ratcheted == 0 && e.bounces == 0 ? 1 : 0;
    }
    const int n = static_cast<int>(g.runs.size());
    g.clean = metrics::WilsonProportion(clean, n);
    g.clash = metrics::WilsonProportion(clash, n);
    g.undisturbed = metrics::WilsonProportion(undisturbed, n);
  }
  return study;
}

config::Json ToothOffsetsJson(const ToothOffsetStudy& study) {
  using Field = std::pair<const char*, std::function<double(const EngagementMetrics&)>>;
  const std::vector<Field> fields = {
      {"engagement_time_s", [](const EngagementMetrics& e) { return e.engagement_time_s(); }},
      {"chamfer_contacts", [](const EngagementMetrics& e) { return e.chamfer_contacts; }},
      {"teeth_ratcheted", [](const EngagementMetrics& e) { return e.teeth_ratcheted; }},
      {"bounces", [](const EngagementMetrics& e) { return e.bounces; }},
      {"second_force_peak_ratio", [](const EngagementMetrics& e) { return e.second_force_peak_ratio; }},
      {"peak_indexing_force_N", [](const EngagementMetrics& e) { return e.peak_chamfer_force_N; }},
      {"slip_at_lock_rad_per_s", [](const EngagementMetrics& e) { return e.slip_at_lock_rad_per_s; }},
      {"max_throw_back_speed_m_per_s", [](const EngagementMetrics& e) { return e.max_throw_back_speed_m_per_s; }},
      {"sleeve_speed_at_end_stop_m_per_s", [](const EngagementMetrics& e) { return e.sleeve_speed_at_end_stop_m_per_s; }},
      {"energy_dissipated_J", [](const EngagementMetrics& e) { return e.tooth_energy_dissipated_J; }},
  };
  config::Json per_gear = config::Json::object();
  for (const ToothOffsetGear& g : study.per_gear) {
    config::Json out = {{"offsets", g.runs.size()}};
    ProportionJson(out, "clean", g.clean);
    ProportionJson(out, "clash", g.clash);
    ProportionJson(out, "undisturbed", g.undisturbed);
    config::Json stats = config::Json::object();
    for (const auto& [name, get] : fields) {
      std::vector<double> values;
      for (const EngagementMetrics& e : g.runs)
        if (const double v = get(e); std::isfinite(v)) values.push_back(v);
      stats[name] = {{"min", config::NumberOrNull(Quantile(values, 0.0))},
                     {"p50", config::NumberOrNull(Quantile(values, 0.5))},
                     {"p95", config::NumberOrNull(Quantile(values, 0.95))},
                     {"max", config::NumberOrNull(Quantile(values, 1.0))}};
    }
    out["metrics"] = std::move(stats);
    per_gear[GearName(g.gear)] = std::move(out);
  }
  return {{"n", study.offsets}, {"all_runs_ok", study.all_runs_ok}, {"per_gear", std::move(per_gear)}};
}

}  // namespace dctsync::sim

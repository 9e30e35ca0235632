#include "reports/tune/tune_json.hpp"

#include <stdexcept>

#include "reports/io/envelope.hpp"
#include "sim/config/json_number.hpp"

namespace dctsync::reports {
namespace {

using config::Json;
using config::NumberOrNull;
using optimize::TunePointResult;
using optimize::TuningEvaluation;

Json Numbers(const std::vector<double>& values) {
  Json out = Json::array();
  for (const double v : values) out.push_back(NumberOrNull(v));
  return out;
}

// The value of entry i, or null when the list is shorter (e.g. an invalid evaluation's constraints).
Json At(const std::vector<double>& values, std::size_t i) {
  return i < values.size() ? NumberOrNull(values[i]) : Json(nullptr);
}

std::string StatusName(optimize::Status status) { return std::string(optimize::ToString(status)); }

const char* GearName(sim::Gear gear) {
  for (const auto& [name, value] : sim::GearChoices())
    if (value == gear) return name;
  return "unknown";
}

Json Parameters(const std::vector<optimize::DesignVariable>& variables, const std::vector<double>& x) {
  Json out = Json::object();
  for (std::size_t i = 0; i < variables.size(); ++i) out[variables[i].path] = At(x, i);
  return out;
}

Json AggregateJson(const optimize::AggregateMetrics& a) {
  return {{"all_engaged", a.all_engaged},
          {"runs_not_ok", a.runs_not_ok},
          {"worst_sync_time_s", NumberOrNull(a.worst_sync_time_s)},
          {"worst_engagement_time_s", NumberOrNull(a.worst_engagement_time_s)},
          {"worst_sleeve_speed_at_sync_m_per_s", NumberOrNull(a.worst_sleeve_speed_at_sync_m_per_s)},
          {"worst_sleeve_speed_at_end_stop_m_per_s", NumberOrNull(a.worst_sleeve_speed_at_end_stop_m_per_s)},
          {"mean_engagement_time_s", NumberOrNull(a.mean_engagement_time_s)},
          {"min_gain_margin_dB", NumberOrNull(a.min_gain_margin_dB)},
          {"min_phase_margin_deg", NumberOrNull(a.min_phase_margin_deg)},
          {"all_loops_stable", a.all_loops_stable}};
}

Json MarginsJson(const std::vector<sim::StateLoopMargins>& margins) {
  Json out = Json::array();
  for (const auto& m : margins)
    out.push_back({{"state", m.state},
                   {"K_N_per_m", NumberOrNull(m.K_N_per_m)},
                   {"Ki_per_s", NumberOrNull(m.Ki_per_s)},
                   {"Kd_s", NumberOrNull(m.Kd_s)},
                   {"stable", m.stable},
                   {"gain_margin_dB", OrNull(m.gain_margin_dB)},
                   {"phase_margin_deg", OrNull(m.phase_margin_deg)}});
  return out;
}

// One evaluation, with the truth factors of each Monte Carlo case.
Json EvaluationJson(const TuningEvaluation& e, const TunePointResult& point) {
  Json cases = Json::array();
  for (std::size_t i = 0; i < e.cases.size(); ++i) {
    const auto& c = e.cases[i];
    Json item = {{"name", c.name},
                 {"status", sim::closed_loop::RunStatusName(c.result.status)},
                 {"message", c.result.message},
                 {"objective", NumberOrNull(c.score.objective)},
                 {"run_ok", c.score.run_ok},
                 {"all_engaged", c.score.all_engaged}};
    if (i < point.monte_carlo_factors.size() && point.monte_carlo_factors[i])
      item["monte_carlo_factors"] = config::WriteJson(*point.monte_carlo_factors[i]);
    cases.push_back(std::move(item));
  }
  return {{"valid", e.valid},
          {"error", e.error},
          {"objective", NumberOrNull(e.objective)},
          {"aggregate", AggregateJson(e.aggregate)},
          {"cases", std::move(cases)},
          {"margins", MarginsJson(e.margins)}};
}

Json SummaryJson(const optimize::Summary& s) {
  Json starts = Json::array();
  for (const auto& start : s.starts)
    starts.push_back({{"start", start.start},
                      {"status", StatusName(start.status)},
                      {"message", start.message},
                      {"start_point", Numbers(start.start_point)},
                      {"x", Numbers(start.x)},
                      {"objective", NumberOrNull(start.objective)},
                      {"max_violation", NumberOrNull(start.max_violation)},
                      {"feasible", start.feasible},
                      {"evaluations", start.evaluations},
                      {"budget", start.budget}});
  return {{"algorithm", s.algorithm},
          {"status", StatusName(s.status)},
          {"message", s.message},
          {"objective", NumberOrNull(s.objective)},
          {"max_violation", NumberOrNull(s.max_violation)},
          {"feasible", s.feasible},
          {"evaluations", s.evaluations},
          {"failed_evaluations", s.failed_evaluations},
          {"wall_s", s.wall_s},
          {"best_start", s.best_start},
          {"starts", std::move(starts)}};
}

Json VariablesJson(const TunePointResult& p) {
  Json out = Json::array();
  for (std::size_t i = 0; i < p.variables.size(); ++i) {
    const auto& v = p.variables[i];
    out.push_back({{"path", v.path},
                   {"lower", v.lower},
                   {"upper", v.upper},
                   {"scale", v.scale},
                   {"baseline", At(p.baseline_x, i)},
                   {"tuned", At(p.tuned_x, i)}});
  }
  return out;
}

Json ConstraintsJson(const TunePointResult& p) {
  Json out = Json::array();
  for (std::size_t i = 0; i < p.constraint_names.size(); ++i)
    out.push_back({{"name", p.constraint_names[i]},
                   {"baseline", At(p.baseline.constraints, i)},
                   {"tuned", At(p.tuned.constraints, i)}});
  return out;
}

Json SyncTimeBoundsJson(const std::vector<optimize::SyncTimeBound>& bounds) {
  Json out = Json::array();
  for (const auto& b : bounds)
    out.push_back({{"case", b.case_name},
                   {"gear", GearName(b.gear)},
                   {"slip_at_sync_start_rad_per_s", NumberOrNull(b.slip_at_sync_start_rad_per_s)},
                   {"sync_time_s", NumberOrNull(b.sync_time_s)},
                   {"min_sync_time_s", NumberOrNull(b.min_sync_time_s)},
                   {"ratio", NumberOrNull(b.ratio)}});
  return out;
}

Json HistoryJson(const std::vector<optimize::HistoryEntry>& history) {
  Json out = Json::array();
  for (const auto& h : history)
    out.push_back({{"evaluation", h.evaluation},
                   {"start", h.start},
                   {"objective", NumberOrNull(h.objective)},
                   {"max_violation", NumberOrNull(h.max_violation)},
                   {"best_objective", NumberOrNull(h.best_objective)},
                   {"failed", h.failed}});
  return out;
}

Json LineScanJson(const std::vector<optimize::LineScanPoint>& scan) {
  Json out = Json::array();
  for (const auto& s : scan)
    out.push_back(
        {{"t", s.t}, {"objective", NumberOrNull(s.objective)}, {"max_violation", NumberOrNull(s.max_violation)}});
  return out;
}

Json ParetoJson(const TunePointResult& p) {
  Json out = Json::array();
  for (const auto& q : p.pareto) {
    const auto& a = q.evaluation.aggregate;
    out.push_back({{"end_stop_speed_cap_m_per_s", NumberOrNull(q.end_stop_speed_cap_m_per_s)},
                   {"status", q.status},
                   {"feasible", q.feasible},
                   {"evaluations", q.evaluations},
                   {"objective", NumberOrNull(q.evaluation.objective)},
                   {"worst_sleeve_speed_at_end_stop_m_per_s", NumberOrNull(a.worst_sleeve_speed_at_end_stop_m_per_s)},
                   {"mean_engagement_time_s", NumberOrNull(a.mean_engagement_time_s)},
                   {"worst_engagement_time_s", NumberOrNull(a.worst_engagement_time_s)},
                   {"parameters", Parameters(p.variables, q.x)}});
  }
  return out;
}

// The top-level groups the design vector changed (e.g. {"controller": {...}}), whole: a file that
// `--config` merges onto any scenario without overriding the scenario's own sections.
Json TunedGroups(const TunePointResult& p) {
  const Json full = config::WriteJson(p.tuned_config);
  Json out = Json::object();
  for (const auto& v : p.variables) {
    const std::string group = v.path.substr(0, v.path.find_first_of(".["));
    out[group] = full.at(group);
  }
  return out;
}

Json PointJson(const TunePointResult& p) {
  return {{"operating_point", p.operating_point},
          {"sample_time_s", p.baseline_config.controller.sample_time_s},
          {"oil_temperature_C", p.baseline_config.scenario.oil_temperature_C},
          {"status", StatusName(p.summary.status)},
          {"message", p.summary.message},
          {"tuned_usable", p.tuned_usable},
          {"summary", SummaryJson(p.summary)},
          {"variables", VariablesJson(p)},
          {"constraints", ConstraintsJson(p)},
          {"baseline", EvaluationJson(p.baseline, p)},
          {"tuned", EvaluationJson(p.tuned, p)},
          {"sync_time_bounds", SyncTimeBoundsJson(p.sync_time_bounds)},
          {"history", HistoryJson(p.summary.history)},
          {"line_scan", LineScanJson(p.line_scan)},
          {"pareto", ParetoJson(p)},
          {"tuned_config", TunedGroups(p)}};
}

}  // namespace

config::Json TuneJson(const optimize::TuneResult& result, const config::Config& base) {
  if (result.points.empty()) throw std::invalid_argument("TuneJson: the result has no operating point");
  const TunePointResult& first = result.points.front();
  Json out = Envelope(base);
  // The algorithm that ran (as MakeOptimizer names it); the configured name if none ran.
  out["solver"] = first.summary.algorithm.empty() ? base.tune.solver : first.summary.algorithm;
  out["status"] = StatusName(first.summary.status);
  out["evaluations"] = result.evaluations;
  out["seed"] = base.seed;
  out["wall_s"] = result.wall_s;
  out["baseline"] = {{"objective", NumberOrNull(first.baseline.objective)},
                     {"aggregate", AggregateJson(first.baseline.aggregate)}};
  out["tuned"] = {{"objective", NumberOrNull(first.tuned.objective)},
                  {"aggregate", AggregateJson(first.tuned.aggregate)},
                  {"parameters", Parameters(first.variables, first.tuned_x)}};
  Json points = Json::array();
  for (const auto& p : result.points) points.push_back(PointJson(p));
  out["operating_points"] = std::move(points);
  return out;
}

}  // namespace dctsync::reports

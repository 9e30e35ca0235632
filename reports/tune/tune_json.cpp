#include "reports/tune/tune_json.hpp"

#include <algorithm>
#include <stdexcept>

#include "reports/io/envelope.hpp"
#include "sim/config/json_number.hpp"
#include "sim/config/json_path.hpp"
#include "sim/metrics/proportion.hpp"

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
  const auto clean = sim::metrics::WilsonProportion(a.cases_engaged_cleanly, a.cases);
  const auto engaged = sim::metrics::WilsonProportion(a.cases_engaged, a.cases);
  return {{"all_engaged", a.all_engaged},
          {"clean_probability", NumberOrNull(clean.share)},
          {"clean_wilson95", {NumberOrNull(clean.lower), NumberOrNull(clean.upper)}},
          {"engaged_probability", NumberOrNull(engaged.share)},
          {"engaged_wilson95", {NumberOrNull(engaged.lower), NumberOrNull(engaged.upper)}},
          {"runs_not_ok", a.runs_not_ok},
          {"worst_sync_time_s", NumberOrNull(a.worst_sync_time_s)},
          {"worst_engagement_time_s", NumberOrNull(a.worst_engagement_time_s)},
          {"worst_sleeve_speed_at_sync_m_per_s", NumberOrNull(a.worst_sleeve_speed_at_sync_m_per_s)},
          {"worst_sleeve_speed_at_end_stop_m_per_s", NumberOrNull(a.worst_sleeve_speed_at_end_stop_m_per_s)},
          {"mean_engagement_time_s", NumberOrNull(a.mean_engagement_time_s)},
          {"min_gain_margin_dB", NumberOrNull(a.min_gain_margin_dB)},
          {"min_phase_margin_deg", NumberOrNull(a.min_phase_margin_deg)},
          {"all_loops_stable", a.all_loops_stable},
          {"all_engaged_cleanly", a.all_engaged_cleanly},
          {"cases", a.cases},
          {"cases_engaged", a.cases_engaged},
          {"cases_engaged_cleanly", a.cases_engaged_cleanly},
          {"worst_slip_at_lock_rad_per_s", NumberOrNull(a.worst_slip_at_lock_rad_per_s)},
          {"worst_throw_back_speed_m_per_s", NumberOrNull(a.worst_throw_back_speed_m_per_s)},
          {"worst_tooth_faults", NumberOrNull(a.worst_tooth_faults)},
          {"worst_second_force_peak_ratio", NumberOrNull(a.worst_second_force_peak_ratio)},
          {"censored_worst_sync_time_s", NumberOrNull(a.censored_worst_sync_time_s)},
          {"censored_worst_engagement_time_s", NumberOrNull(a.censored_worst_engagement_time_s)},
          {"censored_mean_engagement_time_s", NumberOrNull(a.censored_mean_engagement_time_s)}};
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

// One simulated case: status, objective, engagement and the worst of its engagements' metrics.
Json CaseJson(const optimize::CaseOutcome& c) {
  double engagement = 0.0, sync = 0.0, v_sync = 0.0, v_end = 0.0, slip = 0.0, throw_back = 0.0, peak = 0.0;
  for (const auto& m : c.score.engagements) {
    engagement = std::max(engagement, m.engagement_time_s);
    sync = std::max(sync, m.sync_time_s);
    v_sync = std::max(v_sync, m.sleeve_speed_at_sync_m_per_s);
    v_end = std::max(v_end, m.sleeve_speed_at_end_stop_m_per_s);
    slip = std::max(slip, m.slip_at_lock_rad_per_s);
    throw_back = std::max(throw_back, m.throw_back_speed_m_per_s);
    peak = std::max(peak, m.second_force_peak_ratio);
  }
  Json positive_engagement_time = nullptr;
  for (const auto& m : c.score.engagements)
    if (m.gear == sim::Gear::kPositive && m.engaged) positive_engagement_time = m.engagement_time_s;
  return {{"name", c.name},
          {"status", sim::closed_loop::RunStatusName(c.result.status)},
          {"message", c.result.message},
          {"objective", NumberOrNull(c.score.objective)},
          {"run_ok", c.score.run_ok},
          {"all_engaged", c.score.all_engaged},
          {"all_engaged_cleanly", c.score.all_engaged_cleanly},
          {"unclean_reason", c.score.unclean_reason},
          {"positive_engagement_time_s", positive_engagement_time},
          {"worst_engagement_time_s", engagement},  // censored: an unfinished one counts its interval
          {"worst_sync_time_s", sync},
          {"worst_sleeve_speed_at_sync_m_per_s", v_sync},
          {"worst_sleeve_speed_at_end_stop_m_per_s", v_end},
          {"worst_slip_at_lock_rad_per_s", slip},
          {"worst_throw_back_speed_m_per_s", throw_back},
          {"worst_second_force_peak_ratio", peak}};
}

// One evaluation, with the drawn values of each Monte Carlo case.
Json EvaluationJson(const TuningEvaluation& e, const TunePointResult& point) {
  Json cases = Json::array();
  for (std::size_t i = 0; i < e.cases.size(); ++i) {
    Json item = CaseJson(e.cases[i]);
    if (i < point.case_draws.size() && point.case_draws[i])
      item["draw"] = optimize::DrawJson(point.uncertainty_set, *point.case_draws[i]);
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

Json EnsembleJson(const std::vector<optimize::EnsembleMember>& members) {
  Json out = Json::array();
  for (const auto& m : members)
    out.push_back({{"seed", m.seed},
                   {"usable", m.usable},
                   {"tuning_objective", NumberOrNull(m.tuning_objective)},
                   {"evaluations", m.evaluations},
                   {"selection_lost", m.selection_lost},
                   {"selection_mean_objective", NumberOrNull(m.selection_mean_objective)},
                   {"selection_baseline_mean_objective", NumberOrNull(m.selection_baseline_mean_objective)},
                   {"chosen", m.chosen}});
  return out;
}

Json GenerationJson(const std::vector<optimize::GenerationRound>& rounds) {
  Json out = Json::array();
  for (const auto& g : rounds)
    out.push_back({{"tuning_cases", g.tuning_cases},
                   {"evaluations", g.evaluations},
                   {"algorithm", g.algorithm},
                   {"status", g.status},
                   {"objective", NumberOrNull(g.objective)},
                   {"accepted", g.accepted},
                   {"screened", g.screened},
                   {"regressions", g.regressions},
                   {"added", g.added}});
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

Json TraceJson(const optimize::TraceExcerpt& t) {
  Json out = Json::object();
  for (std::size_t i = 0; i < t.columns.size(); ++i) out[t.columns[i]] = Numbers(t.values[i]);
  return out;
}

Json ValidationSideJson(const optimize::ValidationResult& v, bool tuned) {
  Json cases = Json::array();
  for (const auto& c : v.cases) cases.push_back(CaseJson(tuned ? c.tuned : c.baseline));
  return {{"mean_objective", NumberOrNull(tuned ? v.tuned_mean_objective : v.baseline_mean_objective)},
          {"aggregate", AggregateJson(tuned ? v.tuned_aggregate : v.baseline_aggregate)},
          {"cases", std::move(cases)}};
}

Json ValidationJson(const TunePointResult& p, const config::Config& base) {
  const auto& v = p.validation;
  Json draws = Json::object();
  int count = 0;
  for (const auto& c : v.cases)
    if (c.monte_carlo) {
      draws[c.name] = optimize::DrawJson(p.uncertainty_set, c.draw);
      ++count;
    }
  Json criteria = Json::array();
  for (const auto& c : optimize::ValidationCriteria(v, base.tune.min_gain_margin_dB, base.tune.min_phase_margin_deg))
    criteria.push_back({{"name", c.name}, {"pass", c.pass}, {"detail", c.detail}});
  Json figures = Json::array();
  for (const auto& f : v.figures)
    figures.push_back({{"case", f.case_name}, {"why", f.why}, {"baseline", TraceJson(f.baseline)},
                       {"tuned", TraceJson(f.tuned)}});
  Json lost_reruns = Json::array();
  for (const auto& l : v.lost_reruns)
    lost_reruns.push_back({{"case", l.name},
                           {"duration_s", l.duration_s},
                           {"all_engaged", l.all_engaged},
                           {"after_end_s", l.after_end_s ? Json(*l.after_end_s) : Json(nullptr)}});
  return {{"validation_draws", count},
          {"draws", std::move(draws)},
          {"baseline", ValidationSideJson(v, false)},
          {"tuned", ValidationSideJson(v, true)},
          {"regressions", v.regressions},
          {"lost_reruns", std::move(lost_reruns)},
          {"criteria", std::move(criteria)},
          {"figures", std::move(figures)}};
}

Json PointJson(const TunePointResult& p, const config::Config& base) {
  return {{"operating_point", p.operating_point},
          {"sample_time_s", p.baseline_config.controller.sample_time_s},
          {"oil_temperature_C", p.baseline_config.scenario.oil_temperature_C},
          {"status", StatusName(p.summary.status)},
          {"message", p.summary.message},
          {"tuned_usable", p.tuned_usable},
          {"summary", SummaryJson(p.summary)},
          {"ensemble", EnsembleJson(p.ensemble)},
          {"generation", GenerationJson(p.generation)},
          {"variables", VariablesJson(p)},
          {"constraints", ConstraintsJson(p)},
          {"baseline", EvaluationJson(p.baseline, p)},
          {"tuned", EvaluationJson(p.tuned, p)},
          {"sync_time_bounds", SyncTimeBoundsJson(p.sync_time_bounds)},
          {"history", HistoryJson(p.summary.history)},
          {"line_scan", LineScanJson(p.line_scan)},
          {"pareto", ParetoJson(p)},
          {"uncertainty_set", optimize::UncertaintySetJson(p.uncertainty_set)},
          {"validation", ValidationJson(p, base)},
          {"tuned_config", TunedConfigJson(p)}};
}

}  // namespace

config::Json TunedConfigJson(const TunePointResult& p) {
  const Json full = config::WriteJson(p.tuned_config);
  Json out = Json::object();
  for (const auto& v : p.variables) {
    const auto pointer = config::PointerOfPath(v.path);
    out[pointer] = full.at(pointer);
    // Tuned transport gains are given, not derived from the model (else --config would contradict).
    if (v.path.rfind("controller.transport.", 0) == 0) out["controller"]["transport"]["derive_from_model"] = false;
  }
  return out;
}

config::Json TuneJson(const optimize::TuneResult& result, const config::Config& base) {
  if (result.points.empty()) throw std::invalid_argument("TuneJson: the result has no operating point");
  const TunePointResult& first = result.points.front();
  Json out = Envelope(base);
  // The algorithm of the first solve (as MakeOptimizer names it; the later solves of the case
  // generation refine with tune.refine_solver); the configured name if none ran.
  const std::string& ran = first.generation.empty() ? first.summary.algorithm : first.generation.front().algorithm;
  out["solver"] = ran.empty() ? base.tune.solver : ran;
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
  for (const auto& p : result.points) points.push_back(PointJson(p, base));
  out["validation"] = points.front().at("validation");
  out["operating_points"] = std::move(points);
  return out;
}

}  // namespace dctsync::reports

#include "tests/reports/tune/tune_result_fixture.hpp"

#include <limits>

namespace dctsync::reports::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

optimize::CaseOutcome Case(const std::string& name, double objective) {
  optimize::CaseOutcome c;
  c.name = name;
  c.result.status = sim::closed_loop::RunStatus::kOk;
  c.result.message = "ok";
  c.score.run_ok = true;
  c.score.all_engaged = true;
  c.score.objective = objective;
  return c;
}

std::vector<sim::StateLoopMargins> Margins(double scale) {
  std::vector<sim::StateLoopMargins> margins;
  const char* states[] = {"before_sync", "after_sync", "engaging", "disengaging"};
  for (int i = 0; i < 4; ++i) {
    sim::StateLoopMargins m;
    m.state = states[i];
    m.K_N_per_m = 1000.0 * scale;
    m.stable = true;
    if (m.state != "engaging") m.gain_margin_dB = 8.0 + i;  // engaging: no phase crossover
    m.phase_margin_deg = 50.0 + i;
    margins.push_back(m);
  }
  return margins;
}

optimize::AggregateMetrics Aggregate(double engagement_time_s, double end_stop_speed_m_per_s) {
  optimize::AggregateMetrics a;
  a.worst_sync_time_s = 0.25;
  a.worst_engagement_time_s = engagement_time_s;
  a.worst_sleeve_speed_at_sync_m_per_s = 0.08;
  a.worst_sleeve_speed_at_end_stop_m_per_s = end_stop_speed_m_per_s;
  a.mean_engagement_time_s = 0.9 * engagement_time_s;
  a.min_gain_margin_dB = 8.0;
  a.min_phase_margin_deg = 50.0;
  return a;
}

optimize::HistoryEntry Entry(int evaluation, double objective, double best) {
  optimize::HistoryEntry h;
  h.evaluation = evaluation;
  h.objective = objective;
  h.best_objective = best;
  h.failed = !std::isfinite(objective);
  return h;
}

}  // namespace

config::Config FixtureBase() {
  config::Config base;
  base.scenario.oil_temperature_C = 60.0;
  return base;
}

optimize::TunePointResult FixturePoint(double T_s, double oil_C) {
  optimize::TunePointResult p;
  p.operating_point = {"controller.sample_time_s=" + std::to_string(T_s),
                       "scenario.oil_temperature_C=" + std::to_string(oil_C)};
  p.baseline_config = FixtureBase();
  p.baseline_config.controller.sample_time_s = T_s;
  p.baseline_config.scenario.oil_temperature_C = oil_C;
  auto& transport = p.baseline_config.controller.transport;
  transport.derive_from_model = false;
  transport.before_sync.K_N_per_m = 1000.0;
  transport.before_sync.Ki_per_s = 52.0;
  transport.before_sync.Kd_s = 0.00481;
  for (auto* pid : {&transport.after_sync, &transport.engaging, &transport.disengaging}) *pid = transport.before_sync;
  transport.engaging.K_N_per_m = 166.7;
  p.tuned_config = p.baseline_config;
  p.tuned_config.controller.transport.before_sync.K_N_per_m = 1500.0;
  p.tuned_config.controller.sync.f_max_N = 200.0;
  p.tuned_config.controller.sync.k_s_hi_N_per_s = 2.5e4;

  p.variables = {{"controller.sync.f_max_N", 100.0, 300.0, 0.0},
                 {"controller.transport.before_sync.K_N_per_m", 100.0, 5000.0, 500.0}};
  p.baseline_x = {150.0, 1000.0};
  p.tuned_x = {200.0, 1500.0};
  p.uncertainty_set = optimize::UncertaintySet(sim::PlantParams{}, 0.5, 1.5);
  p.case_draws = {std::nullopt, optimize::Draw(p.uncertainty_set, 7, optimize::DrawStream::kTuning, 0)};
  p.constraint_names = {"gain_margin_before_sync", "phase_margin_before_sync"};

  p.baseline.valid = true;
  p.baseline.objective = 2.0;
  p.baseline.constraints = {-2.0, -5.0};
  p.baseline.cases = {Case("normal", 1.5), Case("monte_carlo_0", 2.5)};
  p.baseline.margins = Margins(1.0);
  p.baseline.aggregate = Aggregate(0.40, 0.45);
  p.baseline.aggregate.min_gain_margin_dB = kInf;
  p.tuned = p.baseline;
  p.tuned.objective = 1.5;
  p.tuned.constraints = {-0.5, 0.25};
  p.tuned.cases = {Case("normal", 1.25), Case("monte_carlo_0", 1.75)};
  p.tuned.margins = Margins(1.5);
  p.tuned.aggregate = Aggregate(0.35, 0.30);

  p.summary.algorithm = "nlopt:LN_BOBYQA";
  p.summary.status = optimize::Status::converged_xtol;
  p.summary.message = "x tolerance reached";
  p.summary.x = p.tuned_x;
  p.summary.objective = 1.5;
  p.summary.max_violation = 0.0;
  p.summary.feasible = true;
  p.summary.evaluations = 5;
  p.summary.failed_evaluations = 1;
  p.summary.wall_s = 1.25;
  p.summary.best_start = 0;
  p.summary.history = {Entry(0, 2.0, 2.0), Entry(1, kNaN, 2.0), Entry(2, 1.8, 1.8), Entry(3, 1.6, 1.6),
                       Entry(4, 1.5, 1.5)};
  p.summary.history[1].max_violation = kInf;
  optimize::StartResult start;
  start.start_point = p.baseline_x;
  start.status = optimize::Status::converged_xtol;
  start.x = p.tuned_x;
  start.objective = 1.5;
  start.max_violation = 0.0;
  start.feasible = true;
  start.evaluations = 5;
  start.budget = 300;
  p.summary.starts = {start};
  p.tuned_usable = true;

  p.sync_time_bounds = {{"normal", sim::Gear::kNegative, -265.0, 0.25, 0.1, 2.5},
                        {"monte_carlo_0", sim::Gear::kPositive, 30.0, kNaN, 0.02, kNaN}};
  p.line_scan = {{0.0, 2.0, 0.0}, {0.5, 1.7, 0.0}, {1.0, 1.5, 0.0}, {1.5, 1.9, 0.3}};
  for (const double cap : {0.3, 0.2}) {
    optimize::ParetoPoint q;
    q.end_stop_speed_cap_m_per_s = cap;
    q.status = "converged_ftol";
    q.feasible = cap > 0.25;
    q.evaluations = 7;
    q.x = {180.0, 1200.0 + 1000.0 * cap};
    q.evaluation = p.tuned;
    q.evaluation.aggregate = Aggregate(0.3 + cap, cap);
    p.pareto.push_back(q);
  }

  // Validation: `normal`, where the tuned controller engages uncleanly, and a draw it loses.
  optimize::ValidationCase normal{"normal", false, {}, Case("normal", 1.5), Case("normal", 1.2)};
  normal.baseline.score.all_engaged_cleanly = true;
  normal.tuned.score.unclean_reason = "positive: slip at lock 7 rad/s > 2 rad/s";
  optimize::ValidationCase draw{"validation_1", true,
                                optimize::Draw(p.uncertainty_set, 7, optimize::DrawStream::kValidation, 0),
                                Case("validation_1", 2.5), Case("validation_1", 12.0)};
  draw.tuned.score.all_engaged = false;
  p.validation.cases = {normal, draw};
  p.validation.baseline_mean_objective = 2.0;
  p.validation.tuned_mean_objective = 6.6;
  p.validation.baseline_aggregate = Aggregate(0.40, 0.45);
  p.validation.tuned_aggregate = Aggregate(0.35, 0.30);
  p.validation.regressions = {"normal", "validation_1"};
  optimize::TraceExcerpt trace{{"t_s", "sleeve_position_m", "position_reference_m", "sleeve_velocity_m_per_s",
                                "sync_force_N", "slip_rad_per_s", "state"},
                               {{0.0, 0.1, 0.2}, {0.0, 0.003, 0.008}, {0.0, 0.0035, 0.008}, {0.0, 0.05, 0.0},
                                {0.0, 300.0, 0.0}, {250.0, 100.0, 0.0}, {0.0, 2.0, 4.0}}};
  p.validation.figures = {{"normal", "normal conditions (5.1)", trace, trace}};
  return p;
}

optimize::TuneResult FixtureResult(const std::vector<std::pair<double, double>>& points) {
  optimize::TuneResult result;
  for (const auto& [T_s, oil_C] : points) result.points.push_back(FixturePoint(T_s, oil_C));
  result.wall_s = 3.5;
  result.evaluations = 42;
  return result;
}

}  // namespace dctsync::reports::testing

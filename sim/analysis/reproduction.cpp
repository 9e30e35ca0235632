#include "sim/analysis/reproduction.hpp"

#include "sim/analysis/tooth_offsets.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "sim/analysis/design_study.hpp"
#include "sim/closed_loop/closed_loop.hpp"
#include "sim/config/format.hpp"

namespace dctsync::sim {
namespace {

using closed_loop::ClosedLoopResult;
using closed_loop::EngagementMetrics;

std::string F(double v, int digits = 3) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

// Within ±fraction of the thesis value.
bool Within(double ours, double thesis, double fraction) {
  return std::isfinite(ours) && std::abs(ours - thesis) <= fraction * std::abs(thesis);
}

ReproductionRow Relative(std::string id, std::string quantity, std::string unit, double thesis, double ours,
                         double fraction) {
  ReproductionRow r{std::move(id), std::move(quantity), std::move(unit), thesis, "", ours, "", false, ""};
  r.tolerance = "±" + F(fraction * 100.0, 2) + "%";
  r.pass = Within(ours, thesis, fraction);
  r.measured = "ours " + F(ours, 4) + " vs thesis " + F(thesis, 4) + " (" +
               F(100.0 * (ours - thesis) / thesis, 2) + "%)";
  return r;
}

ReproductionRow Qualitative(std::string id, std::string quantity, std::string statement, std::string tolerance,
                            bool pass, std::string measured, std::optional<double> ours = std::nullopt,
                            std::string unit = "") {
  return {std::move(id),        std::move(quantity), std::move(unit), std::nullopt, std::move(statement), ours,
          std::move(tolerance), pass,                std::move(measured)};
}

const LoopStudy* FindLoop(const DesignStudy& s, const std::string& name) {
  for (const auto& l : s.loops)
    if (l.name == name) return &l;
  return nullptr;
}

void DesignRows(const config::Config& base, std::vector<ReproductionRow>& rows) {
  config::Config c = base;
  c.design = DesignParams{};  // the thesis' own loops on the transport model
  const DesignStudy s = RunDesignStudy(c);
  design::PidSetting zn{};
  for (const auto& t : s.tuning)
    if (t.id == "ziegler_nichols_step") zn = t.setting;
  rows.push_back(Relative("T1", "Ziegler–Nichols gain K̃ = 1.2/(bL)", "N/m", 3.74e4, zn.K, 0.02));
  rows.push_back(Relative("T2", "T_i = 2L (erratum 1)", "s", 1.93e-2, zn.Ti_s, 0.02));
  rows.push_back(Relative("T3", "T_d = L/2", "s", 4.81e-3, zn.Td_s, 0.02));
  const LoopStudy* pid = FindLoop(s, "PID");
  const LoopStudy* pd = FindLoop(s, "PD");
  const double kpid = pid->analysis.gain_limit.k_max.value_or(NAN);
  const double kpd = pd->analysis.gain_limit.k_max.value_or(NAN);
  rows.push_back(Relative("T4", "largest stable K, PID, discrete loop", "N/m", 3.1e4, kpid, 0.05));
  rows.push_back(Relative("T5", "largest stable K, PD (K_i = 0, same K_d)", "N/m", 3.5e4, kpd, 0.05));
  const double os_pid = pid->analysis.step.info.overshoot_pct.value_or(NAN);
  const double os_pd = pd->analysis.step.info.overshoot_pct.value_or(NAN);
  rows.push_back(Qualitative("T6", "step overshoot at K = 0.3·K̃",
                             "PID step response overshoots far more than PD (fig. 4.7)",
                             "PID overshoot >= 2× PD's and >= PD's + 20 points",
                             os_pid >= 2.0 * os_pd && os_pid >= os_pd + 20.0,
                             "overshoot PID " + F(os_pid) + " %, PD " + F(os_pd) + " %", os_pid, "%"));
  // T7: fig. 4.8, on the bands of design.md relative to PD's gain crossover ω_c.
  const double wc = pd->analysis.margins.gain_crossover_rad_per_s.value_or(NAN);
  const auto bands = CompareSensitivities(*pd, *pid);
  const double s_pd = bands[0].first_max_s, s_pid = bands[0].second_max_s;
  const double t_pd = bands[2].first_max_t, t_pid = bands[2].second_max_t;
  const double ms_pd = pd->analysis.margins.ms, ms_pid = pid->analysis.margins.ms;
  // docs/reference.md erratum: the thesis' low-frequency half cannot hold (|S_PID| ~ ω² against ~ω for PD
  // below crossover), so the row checks the half that holds and shows the low band as information.
  rows.push_back(Qualitative(
      "T7", "T at high frequency and peak |S|, PD vs PID",
      "PD has lower T at high frequency (above 2ω_c) and a lower peak |S| than PID (fig. 4.8; low-band S erratum)",
      "max|T| over [2ω_c, π/T_s] and Ms both lower for PD", t_pd < t_pid && ms_pd < ms_pid,
      "max|T| high band PD " + F(t_pd) + " vs PID " + F(t_pid) + "; peak Ms PD " + F(ms_pd) + " vs PID " + F(ms_pid) +
          " (ω_c = " + F(wc) + " rad/s); information: max|S| over [ω_c/20, ω_c/2] PD " + F(s_pd) + " vs PID " +
          F(s_pid) + " (integral action gives the PID the lower |S| there)"));
}

const EngagementMetrics* Engagement(const ClosedLoopResult& r, Gear gear) {
  for (const auto& e : r.engagements)
    if (e.gear == gear) return &e;
  return nullptr;
}

double Metric(const ClosedLoopResult& r, Gear gear, double (*get)(const EngagementMetrics&)) {
  const EngagementMetrics* e = Engagement(r, gear);
  return e ? get(*e) : NAN;
}

double SyncTime(const EngagementMetrics& e) { return e.sync_time_s(); }
double EngagementTime(const EngagementMetrics& e) { return e.engagement_time_s(); }
double SyncSpeed(const EngagementMetrics& e) { return std::abs(e.sleeve_speed_at_sync_m_per_s); }
double EndStopSpeed(const EngagementMetrics& e) { return std::abs(e.sleeve_speed_at_end_stop_m_per_s); }
double PeakForce(const EngagementMetrics& e) { return std::abs(e.peak_sync_force_N); }
double SyncEnd(const EngagementMetrics& e) { return e.sync_end_s; }

double MaxOverGears(const ClosedLoopResult& r, double (*get)(const EngagementMetrics&)) {
  double best = NAN;
  for (const auto& e : r.engagements) {
    const double v = get(e);
    if (std::isfinite(v)) best = std::isfinite(best) ? std::max(best, v) : v;
  }
  return best;
}

// Ramp–hold–ramp of the synchronization force request (fig. 4.9) in the positive gear's state 2.
ReproductionRow ForceShapeRow(const ClosedLoopResult& normal, const config::Config& c) {
  const auto& t = *normal.trace;
  const double f_max = c.controller.sync.f_max_N;
  double start = NAN, end = NAN, held_s = 0.0, duration_s = 0.0;
  for (std::size_t i = 0; i + 1 < t.rows(); ++i) {
    if (t.Value(i, "state") != 2.0) continue;
    const double dt = t.Value(i + 1, "t_s") - t.Value(i, "t_s");  // the row holds until the next
    const double u = std::abs(t.Value(i, "controller_force_N"));
    if (!std::isfinite(start)) start = u;
    end = u;
    duration_s += dt;
    if (u >= 0.98 * f_max) held_s += dt;
  }
  const double held_fraction = duration_s > 0 ? held_s / duration_s : 0.0;
  const bool pass = std::isfinite(start) && start < 0.5 * f_max && end < 0.5 * f_max && held_fraction >= 0.2;
  return Qualitative("S6", "synchronization force shape, positive gear",
                     "force follows the ramp–hold–ramp shape of fig. 4.9", 
                     "starts and ends below f_max/2, held at f_max >= 20% of the synchronization state", pass,
                     "request at entry " + F(start) + " N, at exit " + F(end) + " N, at f_max = " + F(f_max) +
                         " N for " + F(100 * held_fraction) + "% of " + F(duration_s * 1e3) + " ms");
}

double PeakAbsAfter(const plant::TraceRecorder& t, double time_s, double until_s, const char* column) {
  double best = 0.0;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    const double ti = t.Value(i, "t_s");
    if (ti >= time_s && ti <= until_s) best = std::max(best, std::abs(t.Value(i, column)));
  }
  return best;
}

// Table 5.1's case 2 may leave its positive gear unengaged: it only has to finish synchronizing
// before the request changes (V1, E1).
bool MustEngage(const std::string& scenario, const EngagementMetrics& e) {
  return !(scenario == "param_variation_2" && e.gear == Gear::kPositive);
}

std::string GearName(Gear gear) { return gear == Gear::kPositive ? "positive" : "negative"; }

// The gears of `scenario` that had to engage and did not (or the run's failure), in words; empty if none.
std::string Unengaged(const std::string& scenario, const ClosedLoopResult& r) {
  if (r.status != closed_loop::RunStatus::kOk)
    return scenario + " ended " + closed_loop::RunStatusName(r.status) + " at " + F(r.end_time_s) + " s";
  std::string out;
  for (const auto& e : r.engagements)
    if (!e.engaged && MustEngage(scenario, e))
      out += (out.empty() ? "" : ", ") + scenario + ": the " + GearName(e.gear) + " gear requested at " +
             F(e.requested_at_s) + " s did not engage";
  return out;
}

// A row passes only on the thesis' whole statement: one that reads a scenario in which a gear
// did not engage fails with it (docs/reference.md).
void FailWithUnengaged(ReproductionRow& row, const std::vector<std::string>& scenarios,
                       const std::map<std::string, ClosedLoopResult>& runs) {
  std::string missing;
  for (const auto& name : scenarios) {
    const std::string m = Unengaged(name, runs.at(name));
    if (!m.empty()) missing += (missing.empty() ? "" : "; ") + m;
  }
  if (missing.empty()) return;
  row.pass = false;
  row.measured += "; fails with " + missing;
}

}  // namespace

const std::vector<std::string>& ChapterFiveScenarios() {
  static const std::vector<std::string> names = {
      "normal",          "cold_positive_slip", "cold_negative_slip", "sample_time_half",
      "sample_time_double", "detent_none",     "detent_wrong",       "param_variation_1",
      "param_variation_2", "param_variation_3", "prediction"};
  return names;
}

std::vector<ReproductionRow> RunReproduction(const config::Config& base, const ScenarioResolver& resolve) {
  std::vector<ReproductionRow> rows;
  DesignRows(base, rows);

  std::map<std::string, ClosedLoopResult> runs;
  std::map<std::string, config::Config> configs;
  for (const std::string& name : ChapterFiveScenarios()) {
    configs[name] = resolve(name);
    closed_loop::ClosedLoopOptions options;
    options.record_trace = true;
    runs[name] = closed_loop::RunClosedLoop(configs[name], options);
  }
  const auto& normal = runs["normal"];
  rows.push_back(Relative("S1", "sync time, positive gear, normal", "s", 0.240,
                          Metric(normal, Gear::kPositive, SyncTime), 0.15));
  rows.back().measured += "; slip at sync start " +
                          F(Metric(normal, Gear::kPositive, [](const EngagementMetrics& e) {
                              return e.slip_at_sync_start_rad_per_s;
                            })) + " rad/s (thesis 250–290)";
  rows.push_back(Relative("S2", "sync time, negative gear, normal", "s", 0.150,
                          Metric(normal, Gear::kNegative, SyncTime), 0.15));
  rows.back().measured += "; slip at sync start " +
                          F(Metric(normal, Gear::kNegative, [](const EngagementMetrics& e) {
                              return e.slip_at_sync_start_rad_per_s;
                            })) + " rad/s (thesis 125)";
  {
    const double pos = Metric(normal, Gear::kPositive, EngagementTime);
    const double neg = Metric(normal, Gear::kNegative, EngagementTime);
    ReproductionRow r{"S3", "engagement time, positive / negative gear", "s", 0.400, "≈ 400 ms / ≈ 300 ms", pos,
                      "±20% each", false, ""};
    r.pass = Within(pos, 0.400, 0.20) && Within(neg, 0.300, 0.20);
    r.measured = "positive " + F(pos * 1e3) + " ms (thesis 400), negative " + F(neg * 1e3) + " ms (thesis 300)";
    rows.push_back(r);
  }
  {
    const double v = MaxOverGears(normal, SyncSpeed);
    rows.push_back(Qualitative("S4", "sleeve speed at the synchronization position (both gears)", "< 0.1 m/s",
                               "< 0.1 m/s", std::isfinite(v) && v < 0.1,
                               "positive " + F(Metric(normal, Gear::kPositive, SyncSpeed)) + " m/s, negative " +
                                   F(Metric(normal, Gear::kNegative, SyncSpeed)) + " m/s",
                               v, "m/s"));
  }
  {
    const double pos = Metric(normal, Gear::kPositive, EndStopSpeed), neg = Metric(normal, Gear::kNegative, EndStopSpeed);
    ReproductionRow r{"S5", "sleeve speed at the end stop (both gears)", "m/s", 0.4, "≈ 0.4 m/s", pos,
                      "0.25–0.55 m/s each", false, ""};
    r.pass = pos >= 0.25 && pos <= 0.55 && neg >= 0.25 && neg <= 0.55;
    r.measured = "positive " + F(pos) + " m/s, negative " + F(neg) + " m/s";
    rows.push_back(r);
  }
  rows.push_back(ForceShapeRow(normal, configs["normal"]));

  {  // C1: cold, slip −30 rad/s (5.2).
    const auto& r = runs["cold_negative_slip"];
    const auto& t = *r.trace;
    // The slip grows after the sleeve arrives, until the requested force reaches the rings (5.2).
    const double sync_start = Metric(r, Gear::kPositive, [](const EngagementMetrics& e) { return e.sync_start_s; });
    const double slip0 = std::abs(Metric(r, Gear::kPositive, [](const EngagementMetrics& e) {
      return e.slip_at_sync_start_rad_per_s;
    }));
    const double peak = PeakAbsAfter(t, sync_start, sync_start + 0.05, "slip_positive_rad_per_s");
    const double v_end = Metric(r, Gear::kPositive, EndStopSpeed);
    const double v_end_normal = Metric(normal, Gear::kPositive, EndStopSpeed);
    const double f_peak = Metric(r, Gear::kPositive, PeakForce);
    rows.push_back(Qualitative(
        "C1", "cold (10 °C), slip −30 rad/s",
        "slip magnitude first grows, sleeve released under large force, hits the end stop hard",
        "peak |slip| within 50 ms of the sync start > |slip| at the sync start, and end-stop speed > normal's",
        peak > slip0 && v_end > v_end_normal,
        "|slip| at sync start " + F(slip0) + ", peak after " + F(peak) + " rad/s; peak sync force " + F(f_peak) +
            " N; end-stop speed " + F(v_end) + " m/s (normal " + F(v_end_normal) + ")"));
  }
  {  // C2: cold, slip +30 rad/s: drag helps, lower force request.
    const double f_pos = Metric(runs["cold_positive_slip"], Gear::kPositive, PeakForce);
    const double f_neg = Metric(runs["cold_negative_slip"], Gear::kPositive, PeakForce);
    rows.push_back(Qualitative("C2", "cold (10 °C), slip +30 rad/s",
                               "drag helps, force request lower, no ramp in p1",
                               "peak sync force lower than with slip −30 rad/s", f_pos < f_neg,
                               "peak sync force " + F(f_pos) + " N vs " + F(f_neg) + " N with slip −30 rad/s"));
  }
  {  // D1: sample times (5.3).
    const double half = MaxOverGears(runs["sample_time_half"], EndStopSpeed);
    const double nominal = MaxOverGears(normal, EndStopSpeed);
    const double dbl = MaxOverGears(runs["sample_time_double"], EndStopSpeed);
    rows.push_back(Qualitative("D1", "sample time T_s/2, T_s, 2T_s",
                               "T_s/2 gives smoother motion and lower end-stop speed than T_s and 2T_s",
                               "max end-stop speed at T_s/2 below both others", half < nominal && half < dbl,
                               "max end-stop speed " + F(half) + " (T_s/2), " + F(nominal) + " (T_s), " + F(dbl) +
                                   " (2T_s) m/s"));
  }
  {  // D2: detent compensation (5.4).
    const double none = Metric(runs["detent_none"], Gear::kPositive, SyncTime);
    const double wrong = Metric(runs["detent_wrong"], Gear::kPositive, SyncTime);
    const double diff_ms = std::abs(none - wrong) * 1e3;
    const double v_none = MaxOverGears(runs["detent_none"], SyncSpeed);
    const double v_wrong = MaxOverGears(runs["detent_wrong"], SyncSpeed);
    const double v_normal = MaxOverGears(normal, SyncSpeed);
    rows.push_back(Qualitative(
        "D2", "no / wrong detent compensation",
        "both gears still engage in both cases; sleeve stuck near neutral until the integral part enters; sync "
        "times differ by ≈ 80 ms; higher impact speeds",
        "every gear engages in both cases, sync times differ by 40–120 ms and both sync-position speeds above normal's",
        diff_ms >= 40 && diff_ms <= 120 && v_none > v_normal && v_wrong > v_normal,
        "positive sync time " + F(none * 1e3) + " ms (none) vs " + F(wrong * 1e3) + " ms (wrong), difference " +
            F(diff_ms) + " ms; sync-position speed " + F(v_none) + " / " + F(v_wrong) + " m/s (normal " + F(v_normal) +
            ")",
        diff_ms * 1e-3, "s"));
  }
  {  // V1: parameter variations (5.5).
    const bool ok1 = runs["param_variation_1"].AllEngaged();
    const bool ok3 = runs["param_variation_3"].AllEngaged();
    const double end2 = Metric(runs["param_variation_2"], Gear::kPositive, SyncEnd);
    const double next = configs["param_variation_2"].scenario.gear_requests.size() > 1
                            ? configs["param_variation_2"].scenario.gear_requests[1].time_s
                            : NAN;
    rows.push_back(Qualitative("V1", "table 5.1 factors, 0.2 mm backlash",
                               "cases 1 and 3 engage; case 2 (μ_cone × 0.52) finishes synchronization just before "
                               "the next request",
                               "cases 1, 3 engage every gear; case 2's positive sync ends before the next request",
                               ok1 && ok3 && std::isfinite(end2) && end2 < next,
                               std::string("case 1 ") + (ok1 ? "engages" : "does not engage") + ", case 3 " +
                                   (ok3 ? "engages" : "does not engage") + "; case 2 positive sync ends at " +
                                   F(end2) + " s, next request at " + F(next) + " s"));
  }
  {  // P1: prediction as detent-estimation input (5.6).
    const auto& pred = runs["prediction"];
    const double p = Metric(pred, Gear::kPositive, EndStopSpeed), n = Metric(normal, Gear::kPositive, EndStopSpeed);
    const double p_neg = Metric(pred, Gear::kNegative, EndStopSpeed), p_sync = MaxOverGears(pred, SyncSpeed);
    rows.push_back(Qualitative("P1", "prediction used for detent estimation",
                               "both gears engage; positive end-stop speed ≈ 0.25 m/s (vs ≈ 0.4 without); close to "
                               "zero at the negative end stop and at the synchronization position",
                               "both engage; positive end-stop speed below normal's; negative end-stop and both "
                               "sync-position speeds < 0.1 m/s",
                               p < n && p_neg < 0.1 && p_sync < 0.1,
                               "positive end-stop speed " + F(p) + " m/s vs normal " + F(n) + " m/s; negative " +
                                   F(p_neg) + " m/s; sync-position (max) " + F(p_sync) + " m/s",
                               p, "m/s"));
  }
  {  // G1: the whole process 200–500 ms in every case that engages.
    double lo = INFINITY, hi = -INFINITY;
    std::string outside;
    for (const auto& [name, r] : runs)
      for (const auto& e : r.engagements) {
        const double t = e.engagement_time_s();
        if (!std::isfinite(t)) continue;
        lo = std::min(lo, t), hi = std::max(hi, t);
        if (t < 0.2 || t > 0.5) outside += " " + name + " (" + F(t * 1e3) + " ms)";
      }
    rows.push_back(Qualitative("G1", "whole synchronization process across the studied conditions",
                               "200–500 ms (chapter 6)", "every engagement 200–500 ms", outside.empty() && lo <= hi,
                               "engagement times " + F(lo * 1e3) + "–" + F(hi * 1e3) + " ms" +
                                   (outside.empty() ? "" : "; outside:" + outside)));
  }
  {  // E1: every chapter-5 gear engages before the next request (case 2's positive gear may only synchronize).
    const double end2 = Metric(runs["param_variation_2"], Gear::kPositive, SyncEnd);
    const double next2 = configs["param_variation_2"].scenario.gear_requests.at(1).time_s;
    int gears = 0, engaged = 0;
    for (const auto& [name, r] : runs)
      for (const auto& e : r.engagements) gears += 1, engaged += e.engaged ? 1 : 0;
    rows.push_back(Qualitative("E1", "every chapter-5 case engages every gear it requests",
                               "all cases; table 5.1 case 2's positive gear only finishes synchronizing before the "
                               "request changes",
                               "every requested gear engaged before the next request; case 2's positive sync ends "
                               "before it",
                               std::isfinite(end2) && end2 < next2,
                               F(engaged) + " of " + F(gears) + " requested gears engaged; case 2 positive sync ends at " +
                                   F(end2) + " s (next request " + F(next2) + " s)"));
  }
  {  // Q1: normal conditions, over the tooth offsets, the dog teeth do not disturb the sleeve.
    constexpr int kOffsets = 64;
    const ToothOffsetStudy study = RunToothOffsets(configs["normal"], kOffsets);
    bool pass = study.all_runs_ok && !study.per_gear.empty();
    std::string measured = study.all_runs_ok ? "" : study.failed + "; ";
    for (const ToothOffsetGear& g : study.per_gear) {
      int ratcheted = 0, bounced = 0;
      for (const auto& e : g.runs) ratcheted += e.teeth_ratcheted > 0, bounced += e.bounces > 0;
      pass = pass && g.undisturbed.share >= 0.9;
      measured += (measured.empty() || measured.back() == ' ' ? "" : "; ") + GearName(g.gear) +
                  ": P(no tooth ratcheted, no bounce) = " + F(g.undisturbed.share) + " [" + F(g.undisturbed.lower) +
                  ", " + F(g.undisturbed.upper) + "] (" + F(ratcheted) + " of " + F(kOffsets) + " offsets ratchet, " +
                  F(bounced) + " bounce), P(clean) = " + F(g.clean.share);
    }
    rows.push_back(Qualitative("Q1", "engagement quality, normal conditions",
                               "the dogging does not disturb the sleeve (fig. 5.1: \"does not seem to affect the "
                               "sleeve movement at all\")",
                               "per gear, over " + F(kOffsets) +
                                   " tooth offsets spread over one pitch: no tooth ratcheted and no bounce in at "
                                   "least 90 % of them",
                               pass, measured));
  }
  std::vector<std::string> all;
  for (const auto& [name, r] : runs) all.push_back(name);
  const std::map<std::string, std::vector<std::string>> reads = {
      {"S1", {"normal"}}, {"S2", {"normal"}}, {"S3", {"normal"}}, {"S4", {"normal"}}, {"S5", {"normal"}},
      {"S6", {"normal"}}, {"C1", {"cold_negative_slip", "normal"}}, {"C2", {"cold_positive_slip", "cold_negative_slip"}},
      {"D1", {"sample_time_half", "normal", "sample_time_double"}}, {"D2", {"detent_none", "detent_wrong", "normal"}},
      {"P1", {"prediction", "normal"}}, {"G1", all}, {"E1", all}, {"Q1", {"normal"}}};
  for (ReproductionRow& row : rows)
    if (const auto it = reads.find(row.id); it != reads.end()) FailWithUnengaged(row, it->second, runs);
  return rows;
}

}  // namespace dctsync::sim

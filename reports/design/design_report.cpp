#include "reports/design/design_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <type_traits>
#include <utility>
#include <variant>

#include "design/frequency_response.hpp"
#include "reports/io/envelope.hpp"
#include "sim/control/manual_sync_controller.hpp"
#include "sim/model/force_lag.hpp"
#include "reports/io/markdown.hpp"

namespace dctsync::reports {
namespace {

using config::Json;

Json Coefficients(const design::Polynomial& p) { return Json(p.Descending()); }

const char* LimitStatus(design::GainLimitStatus s) {
  switch (s) {
    case design::GainLimitStatus::kLimited: return "limited";
    case design::GainLimitStatus::kUnlimited: return "unlimited";
    case design::GainLimitStatus::kUnstableForSmallGain: return "unstable_for_small_gain";
  }
  return "unknown";
}

const char* StepStatusName(design::StepStatus s) {
  switch (s) {
    case design::StepStatus::kSettled: return "settled";
    case design::StepStatus::kNotSettled: return "not_settled";
    case design::StepStatus::kUnstable: return "unstable";
    case design::StepStatus::kUnbounded: return "unbounded";
  }
  return "unknown";
}

Json MarginsJson(const design::Margins& m) {
  return {{"gain_margin", OrNull(m.gain_margin)},
          {"gain_margin_dB", OrNull(m.gain_margin_dB)},
          {"phase_margin_deg", OrNull(m.phase_margin_deg)},
          {"delay_margin_s", OrNull(m.delay_margin_s)},
          {"delay_margin_samples", OrNull(m.delay_margin_samples)},
          {"Ms", m.ms},
          {"Mt", m.mt},
          {"Ms_frequency_rad_per_s", m.ms_frequency_rad_per_s},
          {"Mt_frequency_rad_per_s", m.mt_frequency_rad_per_s},
          {"gain_crossover_rad_per_s", OrNull(m.gain_crossover_rad_per_s)},
          {"phase_crossover_rad_per_s", OrNull(m.phase_crossover_rad_per_s)}};
}

Json PointsJson(const std::vector<std::complex<double>>& points) {
  Json re = Json::array(), im = Json::array();
  for (const auto& p : points) {
    re.push_back(p.real());
    im.push_back(p.imag());
  }
  return {{"re", std::move(re)}, {"im", std::move(im)}};
}

// The loop's polynomials num, den with any whole-sample delay folded into den.
std::pair<design::Polynomial, design::Polynomial> Rational(const design::DiscreteTransferFunction& g) {
  const auto f = design::FoldDelay(g);
  return {f.num, f.den};
}
std::pair<design::Polynomial, design::Polynomial> Rational(const design::TransferFunction& g) { return {g.num, g.den}; }

// Root locus of K·L0 with L0 = L/K (the controller's zeros fixed), up to twice k_max; null for a
// continuous loop with delay (infinitely many poles).
template <typename Model>
Json RootLocusJson(const Model& loop, const design::LoopAnalysis& a, const char* plane) {
  if constexpr (std::is_same_v<Model, design::TransferFunction>)
    if (loop.input_delay_s != 0.0) return nullptr;
  if (!(a.controller.K > 0.0)) return nullptr;
  Model shape = loop;
  shape.num = (1.0 / a.controller.K) * shape.num;
  design::RootLocusOptions options;
  options.max_points = 400;
  if (a.gain_limit.k_max) options.max_gain = 2.0 * *a.gain_limit.k_max;
  const design::RootLocus locus = design::ComputeRootLocus(shape, options);
  const auto [num, den] = Rational(shape);
  Json branches = Json::array();
  const std::size_t count = locus.poles.empty() ? 0 : locus.poles.front().size();
  for (std::size_t b = 0; b < count; ++b) {
    std::vector<std::complex<double>> branch;
    for (const auto& poles : locus.poles)
      if (b < poles.size()) branch.push_back(poles[b]);
    branches.push_back(PointsJson(branch));
  }
  // Captured by name: clang 14 cannot capture a structured binding implicitly.
  auto poles_at = [&num = num, &den = den](double k) { return PointsJson((den + k * num).Roots()); };
  return {{"plane", plane},
          {"gain", locus.gains},
          {"branches", std::move(branches)},
          {"open_loop_poles", PointsJson(den.Roots())},
          {"zeros", num.Trimmed().Degree() >= 1 ? PointsJson(num.Trimmed().Roots()) : PointsJson({})},
          {"poles_at_K", poles_at(a.controller.K)},
          {"poles_at_k_max", a.gain_limit.k_max ? poles_at(*a.gain_limit.k_max) : Json(nullptr)}};
}

Json DiskJson(const design::DiskMargin& d) {
  return {{"alpha", d.alpha},
          {"gain_lower", d.gain_lower},
          {"gain_upper", OrNull(d.gain_upper)},
          {"phase_deg", d.phase_deg},
          {"frequency_rad_per_s", d.frequency_rad_per_s},
          {"gain_lower_dB", d.gain_lower > 0.0 ? Json(20.0 * std::log10(d.gain_lower)) : Json(nullptr)},
          {"gain_upper_dB", d.gain_upper ? Json(20.0 * std::log10(*d.gain_upper)) : Json(nullptr)}};
}

Json PiecesJson(const std::vector<design::RegionPiece>& pieces) {
  Json out = Json::array();
  for (const auto& p : pieces) out.push_back({{"kind", p.kind}, {"K", p.K}, {"Ki_per_s", p.Ki_per_s}});
  return out;
}

Json RangeJson(const std::optional<std::pair<double, double>>& r) {
  return r ? Json{r->first, r->second} : Json(nullptr);
}

Json RegionJson(const design::StabilityRegion& r, const config::Config& config) {
  Json intervals = Json::array();
  for (const auto& [lo, hi] : r.K_intervals) intervals.push_back({lo, hi});
  return {{"plane", "K, Ki_per_s at fixed Kd_s (K > 0, K_i >= 0)"},
          {"Kd_s", r.Kd_s},
          {"boundary", PiecesJson(r.boundary)},
          {"K_range", RangeJson(r.K_range)},
          {"Ki_max_per_s", OrNull(r.Ki_max_per_s)},
          {"meeting_margins",
           {{"min_gain_margin_dB", config.design.min_gain_margin_dB},
            {"min_phase_margin_deg", config.design.min_phase_margin_deg},
            {"boundary", PiecesJson(r.margin_boundary)},
            {"K_range", RangeJson(r.margin_K_range)},
            {"Ki_max_per_s", OrNull(r.margin_Ki_max_per_s)}}},
          {"K_intervals_at_loop_Ki", intervals},
          {"loop_inside", r.loop_inside},
          {"loop_meets_margins", r.loop_meets_margins}};
}

Json FrequencyJson(const design::FrequencyResponse& open_loop, const design::SensitivityResponses& st) {
  return {{"frequency_rad_per_s", open_loop.frequency_rad_per_s},
          {"L_magnitude_dB", open_loop.magnitude_dB},
          {"L_phase_deg", open_loop.phase_deg},
          {"S_magnitude_dB", st.sensitivity.magnitude_dB},
          {"T_magnitude_dB", st.complementary.magnitude_dB}};
}

// A loop with a predictor in it, broken at the plant input: k_max, stability, margins, L, S, T.
Json PredictorJson(const design::PredictorLoopAnalysis& p, double model_delay_factor) {
  const auto open_loop = design::ComputeFrequencyResponse(p.open_loop, p.sensitivities.sensitivity.frequency_rad_per_s);
  return {{"model_delay_factor", model_delay_factor},
          {"k_max", OrNull(p.gain_limit.k_max)},
          {"k_max_status", LimitStatus(p.gain_limit.status)},
          {"closed_loop_stable", p.closed_loop_stable},
          {"closed_loop_poles", PointsJson(p.closed_loop_poles)},
          {"margins", MarginsJson(p.margins)},
          {"frequency_response", FrequencyJson(open_loop, p.sensitivities)}};
}

Json LoopJson(const sim::LoopStudy& loop, const config::Config& config) {
  const auto& a = loop.analysis;
  const auto& info = a.step.info;
  Json out = {{"type", design::Kind(a.controller)},
              {"K", a.controller.K},
              {"Ki_per_s", a.controller.Ki_per_s},
              {"Kd_s", a.controller.Kd_s},
              {"k_max", OrNull(a.gain_limit.k_max)},
              {"k_max_status", LimitStatus(a.gain_limit.status)},
              {"closed_loop_stable", a.closed_loop_stable},
              {"margins", MarginsJson(a.margins)},
              {"disk_margin", DiskJson(a.margins.disk)},
              {"stability_region", RegionJson(loop.region, config)},
              {"step",
               {{"status", StepStatusName(info.status)},
                {"overshoot_pct", OrNull(info.overshoot_pct)},
                {"rise_time_s", OrNull(info.rise_time_s)},
                {"settling_time_s", OrNull(info.settling_time_s)},
                {"final_value", OrNull(info.final_value)},
                {"peak_value", OrNull(info.peak_value)}}}};
  out["frequency_response"] = FrequencyJson(a.open_loop_response, a.sensitivities);
  out["step_response"] = {{"t_s", a.step.response.time_s}, {"y", a.step.response.output}};
  if (loop.smith) out["smith"] = PredictorJson(*loop.smith, config.design.smith_model_delay_factor);
  if (loop.kalman) out["kalman"] = PredictorJson(*loop.kalman, config.design.kalman_model_delay_factor);
  out["root_locus"] = std::visit(
      [&](const auto& l) {
        return RootLocusJson(l, a, std::is_same_v<std::decay_t<decltype(l)>, design::TransferFunction> ? "s" : "z");
      },
      a.open_loop);
  return out;
}

std::string Num(const std::optional<double>& v, int digits = 4) { return v ? FormatSignificant(*v, digits) : "—"; }

}  // namespace

const char* const kKmaxNote =
    "k_max is the largest K (controller zeros fixed) for which the closed loop is stable, found from the exact "
    "stability-boundary crossings (unit circle / imaginary axis), not by scanning. — marks a margin that does not "
    "exist.";

const char* const kPredictorNote =
    "The same PID acting on a predicted position (controller.transport.feedback): the Smith predictor y + (M0 − M)·u "
    "with the plant's own model (design.smith_model_delay_factor × its input delay), and the Kalman predictor of "
    "controller.transport.kalman on the controller's fork model without spring, detent and friction "
    "(design.kalman_model_delay_factor × T_ad). Each loop is broken at the plant input, where the delay is: L = "
    "C·H_y/(1 + C·H_u)·P for the prediction p = H_y·y + H_u·u; k_max is that of 1 + K·C0·(H_u + H_y·P) = 0.";

const char* const kDiskRegionNote =
    "Disk margin (symmetric disk, skew 0): the loop stays stable for every simultaneous gain and phase "
    "perturbation f = (1 + δ/2)/(1 − δ/2), |δ| < α, with α = 1/max_ω |S − 1/2| = 2/max_ω |S − T|; it implies the gain interval and the "
    "phase ±2·atan(α/2). The stabilizing region is the exact set of (K, K_i) at the loop's K_d, from the "
    "D-decomposition boundaries (real roots at z = 1 / s = 0 and z = −1, complex roots solved along the unit circle / "
    "imaginary axis); the margin part keeps |GM| and PM at the design.min_* limits. Regions are traced for K above "
    "1e-3 of their extent (closer to K = 0 the closed-loop poles cluster at z = 1 / s = 0, where no root test is "
    "reliable), so the lower end of each K extent is that limit, not a boundary.";

const char* const kSensitivityBandNote =
    "A loop with integral action has |S| ~ ω² instead of ~ω well below crossover, so it must win the low band on "
    "|S|; the thesis' statement that PD has the lower S at low frequency can only hold from the crossover region up.";

std::string LoopVerdict(const LoopVerdictInputs& v) {
  if (!v.stable) return "closed loop UNSTABLE at K = " + FormatSignificant(v.K, 4) + ".";
  const bool gm_ok = !v.gain_margin_dB || *v.gain_margin_dB >= 6.0;
  const bool pm_ok = !v.phase_margin_deg || *v.phase_margin_deg >= 45.0;
  const bool ms_ok = v.ms <= 2.0;
  std::string out = "stable";
  if (v.k_max) out += ", " + FormatSignificant(*v.k_max / v.K, 3) + "× gain headroom to k_max";
  return out + "; GM " + (gm_ok ? "meets" : "is below") + " 6 dB, PM " + (pm_ok ? "meets" : "is below") + " 45°, Ms " +
         (ms_ok ? "is within" : "exceeds") + " 2 (common robustness guidelines, Åström & Hägglund 2006).";
}

Json DesignJson(const sim::DesignStudy& s, const config::Config& config) {
  Json out = Envelope(config);
  out["sample_time_s"] = s.sample_time_s > 0.0 ? Json(s.sample_time_s) : Json(nullptr);
  out["domain"] = s.domain == sim::DesignDomain::kDiscrete ? "discrete" : "continuous";
  out["model"] = s.transport_model ? "transport_model_eq_3_5" : "user_plant";
  Json plant = Json::object();
  if (s.continuous)
    plant["continuous"] = {{"num", Coefficients(s.continuous->num)},
                           {"den", Coefficients(s.continuous->den)},
                           {"input_delay_s", s.continuous->input_delay_s}};
  if (s.discrete)
    plant["discrete"] = {{"num", Coefficients(s.discrete->num)},
                         {"den", Coefficients(s.discrete->den)},
                         {"sample_time_s", s.discrete->sample_time_s},
                         {"delay_samples", s.discrete->delay_samples}};
  out["plant"] = plant;
  out["control_delay_samples"] = s.control_delay_samples;
  out["integrating_model"] =
      s.integrating ? Json{{"b_m_per_N_s", s.integrating->model.b},
                           {"L_s", s.integrating->model.L_s},
                           {"residence_time_s", s.integrating->residence_time_s},
                           {"apparent_lag_s", s.integrating->apparent_lag_s}}
                    : Json(nullptr);
  out["ultimate_cycle"] = s.ultimate ? Json{{"Ku", s.ultimate->Ku}, {"Tu_s", s.ultimate->Tu_s}} : Json(nullptr);
  if (s.transport_model)  // appendix B's T_d: what the manual controller assumes against the model's lag
    out["force_delay"] = {{"assumed_s", sim::MakeManualSyncSettings(config.controller, config.plant).delay_s},
                          {"identified_s", sim::IdentifiedForceDelay(config.plant, config.controller)},
                          {"pressure_to_force_lag_s", sim::PressureToSyncForceLag(config.plant)}};
  Json tuning = Json::object();
  for (const auto& row : s.tuning)
    tuning[row.id] = row.applicable ? Json{{"K", row.setting.K}, {"Ti_s", row.setting.Ti_s}, {"Td_s", row.setting.Td_s},
                                           {"name", row.name}, {"reference", row.reference}, {"applicable", true}}
                                     : Json{{"K", nullptr}, {"Ti_s", nullptr}, {"Td_s", nullptr}, {"name", row.name},
                                           {"reference", row.reference}, {"applicable", false}, {"reason", row.reason}};
  out["tuning"] = tuning;
  Json loops = Json::object();
  for (const auto& loop : s.loops) loops[loop.name] = LoopJson(loop, config);
  out["loops"] = loops;
  if (s.loops.size() >= 2) {  // the second loop against the first, as in design.md
    const auto& first = s.loops[1];
    const auto& second = s.loops[0];
    Json bands = Json::array();
    for (const auto& b : CompareSensitivities(first, second))
      bands.push_back({{"band", b.name}, {"low_rad_per_s", b.low_rad_per_s}, {"high_rad_per_s", b.high_rad_per_s},
                       {"peak_S_first", b.first_max_s}, {"peak_S_second", b.second_max_s},
                       {"peak_T_first", b.first_max_t}, {"peak_T_second", b.second_max_t}});
    out["sensitivity_comparison"] = {{"first", first.name},
                                     {"second", second.name},
                                     {"crossover_rad_per_s", OrNull(first.analysis.margins.gain_crossover_rad_per_s)},
                                     {"bands", std::move(bands)}};
  }
  return out;
}

std::string DesignMarkdown(const sim::DesignStudy& s) {
  std::ostringstream md;
  md << "# dctsync design — stability-margin report\n\n";
  md << (s.transport_model ? "Plant: the transport model G_t(s) of thesis eq. 3.5 (requested force in N to fork position in m), "
                             "built from the `plant` section.\n\n"
                           : "Plant: the user's transfer function from `design.plant`.\n\n");
  md << "## Plant\n\n";
  if (s.continuous)
    md << "- continuous: num = " << FormatVector(s.continuous->num.Descending()) << ", den = "
       << FormatVector(s.continuous->den.Descending()) << " (descending powers of s), input delay "
       << FormatSignificant(s.continuous->input_delay_s * 1e3, 4) << " ms\n";
  if (s.discrete)
    md << (s.continuous ? "- ZOH at T_s = " : "- given in z at T_s = ") << FormatSignificant(s.sample_time_s * 1e3, 4)
       << (s.continuous ? " ms (fractional delay exact): num = " : " ms: num = ")
       << FormatVector(s.discrete->num.Descending()) << ", den = " << FormatVector(s.discrete->den.Descending())
       << ", extra delay z^-" << s.discrete->delay_samples << "\n";
  md << "- analysis domain: " << (s.domain == sim::DesignDomain::kDiscrete ? "discrete" : "continuous")
     << ", control delay " << s.control_delay_samples << " sample(s)\n";
  if (s.integrating)
    md << "- integrating approximation (eq. 4.9) b/s·e^{-sL}: b = " << FormatSignificant(s.integrating->model.b, 4)
       << ", L = " << FormatSignificant(s.integrating->model.L_s * 1e3, 4) << " ms (delays only; with the lags the "
       << "asymptote's apparent lag is " << FormatSignificant(s.integrating->apparent_lag_s * 1e3, 4) << " ms)\n";
  if (s.ultimate)
    md << "- ultimate cycle of P control: Ku = " << FormatSignificant(s.ultimate->Ku, 4)
       << ", Tu = " << FormatSignificant(s.ultimate->Tu_s * 1e3, 4) << " ms\n";
  md << "\n## Tuning rules (standard form K(1 + 1/(T_i s) + T_d s); the controller uses K_i = 1/T_i, K_d = T_d)\n\n";
  MarkdownTable rules({"rule", "K", "T_i [s]", "T_d [s]", "reference"});
  for (const auto& row : s.tuning) {
    if (row.applicable)
      rules.Row({row.name, FormatSignificant(row.setting.K, 4), FormatSignificant(row.setting.Ti_s, 4),
                 FormatSignificant(row.setting.Td_s, 4), row.reference});
    else
      rules.Row({row.name, "—", "—", "—", "not applicable: " + row.reason});
  }
  md << rules.Render() << "\n## Loops\n\n";
  MarkdownTable loops({"loop", "K", "K_i [1/s]", "K_d [s]", "k_max", "GM [dB]", "PM [deg]", "delay margin [ms]", "Ms",
                       "Mt", "overshoot [%]", "rise [ms]", "settling [ms]"});
  auto ms = [](const std::optional<double>& v) { return v ? std::optional<double>(*v * 1e3) : std::nullopt; };
  for (const auto& loop : s.loops) {
    const auto& a = loop.analysis;
    loops.Row({loop.name, FormatSignificant(a.controller.K, 4), FormatSignificant(a.controller.Ki_per_s, 4),
               FormatSignificant(a.controller.Kd_s, 4), Num(a.gain_limit.k_max), Num(a.margins.gain_margin_dB, 3),
               Num(a.margins.phase_margin_deg, 3), Num(ms(a.margins.delay_margin_s), 3), FormatSignificant(a.margins.ms, 3),
               FormatSignificant(a.margins.mt, 3), Num(a.step.info.overshoot_pct, 3), Num(ms(a.step.info.rise_time_s), 3),
               Num(ms(a.step.info.settling_time_s), 3)});
  }
  md << loops.Render() << "\n";
  md << kKmaxNote << "\n\n";
  if (!s.loops.empty() && (s.loops[0].smith || s.loops[0].kalman)) {
    md << "## Delay-compensating feedback\n\n";
    MarkdownTable predictors({"loop", "feedback", "stable", "k_max", "GM [dB]", "PM [deg]", "delay margin [ms]", "Ms", "Mt"});
    auto row = [&](const std::string& loop, const char* kind, bool stable, const design::GainLimit& g,
                   const design::Margins& m) {
      predictors.Row({loop, kind, stable ? "yes" : "no", Num(g.k_max), Num(m.gain_margin_dB, 3), Num(m.phase_margin_deg, 3),
                      Num(ms(m.delay_margin_s), 3), FormatSignificant(m.ms, 3), FormatSignificant(m.mt, 3)});
    };
    for (const auto& loop : s.loops) {
      const auto& a = loop.analysis;
      row(loop.name, "measured", a.closed_loop_stable, a.gain_limit, a.margins);
      if (loop.smith) row(loop.name, "smith", loop.smith->closed_loop_stable, loop.smith->gain_limit, loop.smith->margins);
      if (loop.kalman)
        row(loop.name, "kalman", loop.kalman->closed_loop_stable, loop.kalman->gain_limit, loop.kalman->margins);
    }
    md << predictors.Render() << "\n" << kPredictorNote << "\n\n";
  }
  md << "## Disk margins and stabilizing regions\n\n";
  MarkdownTable robust({"loop", "disk α", "disk gain interval", "disk phase [deg]", "K extent of the region",
                        "max K_i [1/s]", "K meeting margins", "max K_i meeting margins [1/s]", "loop inside / meets"});
  auto range = [](const std::optional<std::pair<double, double>>& r) {
    return r ? FormatSignificant(r->first, 4) + "–" + FormatSignificant(r->second, 4) : std::string("empty");
  };
  for (const auto& loop : s.loops) {
    const auto& d = loop.analysis.margins.disk;
    const auto& r = loop.region;
    robust.Row({loop.name, FormatSignificant(d.alpha, 4),
                "[" + FormatSignificant(d.gain_lower, 4) + ", " + (d.gain_upper ? FormatSignificant(*d.gain_upper, 4) : "∞") + "]",
                "±" + FormatSignificant(d.phase_deg, 4), range(r.K_range), Num(r.Ki_max_per_s), range(r.margin_K_range),
                Num(r.margin_Ki_max_per_s), std::string(r.loop_inside ? "yes" : "no") + " / " + (r.loop_meets_margins ? "yes" : "no")});
  }
  md << robust.Render() << "\n" << kDiskRegionNote << "\n\n";
  md << "## Verdict\n\n";
  for (const auto& loop : s.loops) {
    const auto& a = loop.analysis;
    md << "- **" << loop.name << "**: "
       << LoopVerdict({a.closed_loop_stable, a.controller.K, a.gain_limit.k_max, a.margins.gain_margin_dB,
                       a.margins.phase_margin_deg, a.margins.ms})
       << "\n";
  }
  if (s.loops.size() >= 2) {
    const auto& a = s.loops[1];
    const auto& b = s.loops[0];
    md << "\n## S and T of " << a.name << " against " << b.name << " (thesis fig. 4.8)\n\n"
       << "Peak |S| and |T| of each loop over bands relative to " << a.name << "'s gain crossover ω_c = "
       << Num(a.analysis.margins.gain_crossover_rad_per_s, 3) << " rad/s, each on its own frequency grid:\n\n";
    MarkdownTable bands({"band", "rad/s", "peak S " + a.name, "peak S " + b.name, "peak T " + a.name,
                         "peak T " + b.name});
    for (const auto& band : CompareSensitivities(a, b))
      bands.Row({band.name, FormatSignificant(band.low_rad_per_s, 3) + "–" + FormatSignificant(band.high_rad_per_s, 3),
                 FormatSignificant(band.first_max_s, 3), FormatSignificant(band.second_max_s, 3),
                 FormatSignificant(band.first_max_t, 3), FormatSignificant(band.second_max_t, 3)});
    md << bands.Render() << "\n" << kSensitivityBandNote << "\n";
  }
  return md.str();
}

}  // namespace dctsync::reports

#include "reports/design/design_html.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "reports/design/design_report.hpp"
#include "reports/html/json_values.hpp"
#include "reports/html/number_format.hpp"
#include "reports/html/svg_plot.hpp"
#include "reports/io/markdown.hpp"

namespace dctsync::reports {
namespace {

using config::Json;
using html::FormatValue;
using html::NumberArray;
using html::OptionalNumber;

std::optional<double> Scaled(const Json& value, double factor) {
  const auto v = OptionalNumber(value);
  return v ? std::optional<double>(*v * factor) : std::nullopt;
}

std::vector<double> Coefficients(const Json& value) { return value.get<std::vector<double>>(); }

std::vector<std::string> PlantItems(const Json& d) {
  std::vector<std::string> items = {
      std::string(d.value("model", "") == "user_plant"
                      ? "Plant: the user's transfer function from design.plant."
                      : "Plant: the transport model G_t(s) of thesis eq. 3.5 (requested force in N to fork position "
                        "in m), built from the plant section.")};
  const bool continuous = d.at("plant").contains("continuous");
  if (continuous) {
    const Json& c = d.at("plant").at("continuous");
    items.push_back("continuous: num = " + FormatVector(Coefficients(c.at("num"))) + ", den = " +
                    FormatVector(Coefficients(c.at("den"))) + " (descending powers of s), input delay " +
                    FormatValue(c.at("input_delay_s").get<double>() * 1e3) + " ms");
  }
  if (d.at("plant").contains("discrete")) {
    const Json& z = d.at("plant").at("discrete");
    items.push_back(std::string(continuous ? "ZOH at T_s = " : "given in z at T_s = ") +
                    FormatValue(z.at("sample_time_s").get<double>() * 1e3) +
                    (continuous ? " ms (fractional delay exact): num = " : " ms: num = ") +
                    FormatVector(Coefficients(z.at("num"))) + ", den = " +
                    FormatVector(Coefficients(z.at("den"))) + ", extra delay z^-" +
                    std::to_string(z.at("delay_samples").get<int>()));
  }
  items.push_back("analysis domain: " + d.at("domain").get<std::string>() + ", control delay " +
                  std::to_string(d.at("control_delay_samples").get<int>()) + " sample(s)");
  if (const Json& m = d.at("integrating_model"); !m.is_null())
    items.push_back("integrating approximation (eq. 4.9) b/s·e^{-sL}: b = " + FormatValue(m.at("b_m_per_N_s").get<double>()) +
                    ", L = " + FormatValue(Scaled(m.at("L_s"), 1e3)) + " ms (delays only; with the lags the asymptote's "
                    "apparent lag is " + FormatValue(Scaled(m.at("apparent_lag_s"), 1e3)) + " ms)");
  if (const Json& u = d.at("ultimate_cycle"); !u.is_null())
    items.push_back("ultimate cycle of P control: Ku = " + FormatValue(OptionalNumber(u.at("Ku"))) +
                    ", Tu = " + FormatValue(Scaled(u.at("Tu_s"), 1e3)) + " ms");
  return items;
}

std::string Range(const Json& range) {
  return range.is_null() ? std::string("empty")
                         : FormatValue(range.at(0).get<double>()) + "–" + FormatValue(range.at(1).get<double>());
}

void AddRobustnessTable(html::HtmlPage& page, const Json& d, int level) {
  page.Heading("Disk margins and stabilizing regions", level);
  std::vector<std::vector<html::Cell>> rows;
  for (const auto& [name, l] : d.at("loops").items()) {
    const Json& disk = l.at("disk_margin");
    const Json& r = l.at("stability_region");
    const Json& m = r.at("meeting_margins");
    const auto upper = OptionalNumber(disk.at("gain_upper"));
    rows.push_back({name, {FormatValue(OptionalNumber(disk.at("alpha"))), "num"},
                    "[" + FormatValue(OptionalNumber(disk.at("gain_lower"))) + ", " + (upper ? FormatValue(*upper) : "∞") + "]",
                    {"±" + FormatValue(OptionalNumber(disk.at("phase_deg"))), "num"}, Range(r.at("K_range")),
                    {FormatValue(OptionalNumber(r.at("Ki_max_per_s"))), "num"}, Range(m.at("K_range")),
                    {FormatValue(OptionalNumber(m.at("Ki_max_per_s"))), "num"},
                    std::string(r.at("loop_inside").get<bool>() ? "yes" : "no") + " / " +
                        (r.at("loop_meets_margins").get<bool>() ? "yes" : "no")});
  }
  page.Table({"loop", "disk α", "disk gain interval", "disk phase [deg]", "K extent of the region", "max K_i [1/s]",
              "K meeting margins", "max K_i meeting margins [1/s]", "loop inside / meets"},
             rows);
  page.Paragraph(kDiskRegionNote);
}

void AddTables(html::HtmlPage& page, const Json& d, int level) {
  page.Heading("Plant", level);
  page.List(PlantItems(d));

  page.Heading("Tuning rules", level);
  page.Paragraph("Standard form K(1 + 1/(T_i s) + T_d s); the controller uses K_i = 1/T_i, K_d = T_d.");
  std::vector<std::vector<html::Cell>> rules;
  for (const auto& [id, r] : d.at("tuning").items())
    rules.push_back({r.value("name", id), {FormatValue(OptionalNumber(r.at("K"))), "num"},
                     {FormatValue(OptionalNumber(r.at("Ti_s"))), "num"}, {FormatValue(OptionalNumber(r.at("Td_s"))), "num"},
                     r.value("applicable", true) ? r.value("reference", "") : "not applicable: " + r.value("reason", "")});
  page.Table({"rule", "K", "T_i [s]", "T_d [s]", "reference"}, rules);

  page.Heading("Loops", level);
  std::vector<std::vector<html::Cell>> loops;
  std::vector<std::string> verdicts;
  for (const auto& [name, l] : d.at("loops").items()) {
    const Json& m = l.at("margins");
    const Json& s = l.at("step");
    auto num = [](std::optional<double> v, int digits = 4) { return html::Cell(FormatValue(v, digits), "num"); };
    loops.push_back({name, num(OptionalNumber(l.at("K"))), num(OptionalNumber(l.at("Ki_per_s"))),
                     num(OptionalNumber(l.at("Kd_s"))), num(OptionalNumber(l.at("k_max"))),
                     num(OptionalNumber(m.at("gain_margin_dB")), 3), num(OptionalNumber(m.at("phase_margin_deg")), 3),
                     num(Scaled(m.at("delay_margin_s"), 1e3), 3), num(OptionalNumber(m.at("Ms")), 3),
                     num(OptionalNumber(m.at("Mt")), 3), num(OptionalNumber(s.at("overshoot_pct")), 3),
                     num(Scaled(s.at("rise_time_s"), 1e3), 3), num(Scaled(s.at("settling_time_s"), 1e3), 3)});
    verdicts.push_back(name + ": " +
                       LoopVerdict({l.at("closed_loop_stable").get<bool>(), l.at("K").get<double>(),
                                    OptionalNumber(l.at("k_max")), OptionalNumber(m.at("gain_margin_dB")),
                                    OptionalNumber(m.at("phase_margin_deg")), OptionalNumber(m.at("Ms")).value_or(0.0)}));
  }
  page.Table({"loop", "K", "K_i [1/s]", "K_d [s]", "k_max", "GM [dB]", "PM [deg]", "delay margin [ms]", "Ms", "Mt",
              "overshoot [%]", "rise [ms]", "settling [ms]"},
             loops);
  page.Paragraph(kKmaxNote);
  AddRobustnessTable(page, d, level);
  page.Heading("Verdict", level);
  page.List(verdicts);

  if (!d.contains("sensitivity_comparison")) return;
  const Json& c = d.at("sensitivity_comparison");
  const std::string a = c.at("first").get<std::string>(), b = c.at("second").get<std::string>();
  page.Heading("S and T of " + a + " against " + b + " (thesis fig. 4.8)", level);
  page.Paragraph("Peak |S| and |T| of each loop over bands relative to " + a + "'s gain crossover ω_c = " +
                 FormatValue(OptionalNumber(c.at("crossover_rad_per_s")), 3) + " rad/s, each on its own frequency grid.");
  std::vector<std::vector<html::Cell>> bands;
  for (const auto& band : c.at("bands")) {
    auto num = [&](const char* key) { return html::Cell(FormatValue(band.at(key).get<double>(), 3), "num"); };
    bands.push_back({band.at("band").get<std::string>(),
                     FormatValue(band.at("low_rad_per_s").get<double>(), 3) + "–" +
                         FormatValue(band.at("high_rad_per_s").get<double>(), 3),
                     num("peak_S_first"), num("peak_S_second"), num("peak_T_first"), num("peak_T_second")});
  }
  page.Table({"band", "rad/s", "peak S " + a, "peak S " + b, "peak T " + a, "peak T " + b}, bands);
  page.Paragraph(kSensitivityBandNote);
}

// One plot with a series per loop of `key` in the loop's `group` over `x_key`, in the loop's colour.
html::Plot LoopPlot(const Json& loops, const char* group, const char* x_key, const char* key, double x_factor) {
  html::Plot plot;
  int index = 0;
  for (const auto& [name, l] : loops.items()) {
    html::Series s = html::Line(name, NumberArray(l.at(group).at(x_key)), NumberArray(l.at(group).at(key)),
                                html::PaletteColor(index++));
    for (double& x : s.x) x *= x_factor;
    plot.series.push_back(std::move(s));
  }
  return plot;
}

// From the decade two below the lowest gain crossover to the top of the grids (the grids of a
// loop with a free integrator reach far down, where nothing happens).
std::optional<html::AxisRange> FrequencyView(const Json& loops) {
  double lowest_crossover = INFINITY, top = 0.0;
  for (const auto& [name, l] : loops.items()) {
    lowest_crossover = std::min(lowest_crossover,
                                OptionalNumber(l.at("margins").at("gain_crossover_rad_per_s")).value_or(INFINITY));
    for (const double w : NumberArray(l.at("frequency_response").at("frequency_rad_per_s")))
      if (std::isfinite(w)) top = std::max(top, w);
  }
  const double low = std::pow(10.0, std::floor(std::log10(lowest_crossover / 100.0)));
  if (!std::isfinite(low) || !(low < top)) return std::nullopt;
  return html::AxisRange{low, top};
}

html::Plot FrequencyPlot(const Json& loops, const char* key, std::string title, std::string y_label) {
  html::Plot plot = LoopPlot(loops, "frequency_response", "frequency_rad_per_s", key, 1.0);
  plot.title = std::move(title);
  plot.x_label = "ω [rad/s]";
  plot.y_label = std::move(y_label);
  plot.x_scale = html::AxisScale::kLog10;
  plot.x_range = FrequencyView(loops);
  return plot;
}

html::Series Points(std::string name, const Json& points, html::MarkerShape marker, const std::string& color) {
  return html::Markers(std::move(name), NumberArray(points.at("re")), NumberArray(points.at("im")), marker, color);
}

html::Plot RootLocusPlot(const std::string& name, const Json& loop, const std::string& color) {
  const Json& r = loop.at("root_locus");
  const bool z_plane = r.at("plane").get<std::string>() == "z";
  html::Plot plot;
  plot.title = "Root locus of " + name + (z_plane ? " (z-plane)" : " (s-plane)");
  plot.x_label = z_plane ? "Re z" : "Re s [1/s]";
  plot.y_label = z_plane ? "Im z" : "Im s [1/s]";
  plot.equal_aspect = true;
  plot.width_px = 560;
  plot.height_px = 500;
  double extent = 0.0;
  bool first = true;
  for (const auto& branch : r.at("branches")) {
    html::Series s = html::Line(first ? "locus, K increasing" : "", NumberArray(branch.at("re")),
                                NumberArray(branch.at("im")), color);
    for (std::size_t i = 0; i < s.x.size(); ++i) extent = std::max(extent, std::hypot(s.x[i], s.y[i]));
    plot.series.push_back(std::move(s));
    first = false;
  }
  plot.series.push_back(Points("open-loop poles", r.at("open_loop_poles"), html::MarkerShape::kCross, "#222"));
  plot.series.push_back(Points("zeros", r.at("zeros"), html::MarkerShape::kCircle, "#222"));
  plot.series.push_back(Points("poles at K = " + FormatValue(OptionalNumber(loop.at("K"))), r.at("poles_at_K"),
                               html::MarkerShape::kSquare, html::PaletteColor(3)));
  if (!r.at("poles_at_k_max").is_null())
    plot.series.push_back(Points("poles at k_max = " + FormatValue(OptionalNumber(loop.at("k_max"))),
                                 r.at("poles_at_k_max"), html::MarkerShape::kDiamond, html::PaletteColor(1)));
  if (z_plane) {  // the unit circle, and a view that keeps it readable when branches run far out
    html::Series circle = html::Line("unit circle", {}, {}, "#888");
    for (int i = 0; i <= 180; ++i) {
      circle.x.push_back(std::cos(i * std::numbers::pi / 90.0));
      circle.y.push_back(std::sin(i * std::numbers::pi / 90.0));
    }
    circle.dashed = true;
    plot.series.push_back(std::move(circle));
    const double e = std::clamp(extent * 1.05, 1.2, 2.5);
    plot.x_range = plot.y_range = html::AxisRange{-e, e};
  }
  plot.horizontal_lines.push_back({0.0, ""});
  plot.vertical_lines.push_back({0.0, ""});
  return plot;
}

// Shifts an unwrapped phase curve by whole turns so that it lies in (−360°, 0°] at the gain crossover.
void ShiftToCrossover(html::Series& phase, const Json& loop) {
  const auto wc = OptionalNumber(loop.at("margins").at("gain_crossover_rad_per_s"));
  if (!wc || phase.x.empty()) return;
  const auto nearest = std::min_element(phase.x.begin(), phase.x.end(), [&](double a, double b) {
    return std::abs(std::log(a / *wc)) < std::abs(std::log(b / *wc));
  });
  const double at_crossover = phase.y[nearest - phase.x.begin()];
  if (!std::isfinite(at_crossover)) return;
  const double shift = -360.0 * std::ceil(at_crossover / 360.0);
  for (double& y : phase.y) y += shift;
}

void AddPlots(html::HtmlPage& page, const Json& d, int level) {
  const Json& loops = d.at("loops");
  page.Heading("Open loop L (Bode)", level);
  html::Plot magnitude = FrequencyPlot(loops, "L_magnitude_dB", "Open loop |L(jω)|", "|L| [dB]");
  magnitude.horizontal_lines.push_back({0.0, "0 dB"});
  int index = 0;
  for (const auto& [name, l] : loops.items()) {  // mark each gain crossover on the 0 dB line
    const auto wc = OptionalNumber(l.at("margins").at("gain_crossover_rad_per_s"));
    magnitude.series.push_back(html::Markers("", {wc.value_or(NAN)}, {0.0}, html::MarkerShape::kCircle,
                                             html::PaletteColor(index++)));
  }
  page.Figure(html::RenderSvg(magnitude), "Magnitude of the open loop L = C·P of each loop; ○ gain crossover ω_c.");
  html::Plot phase = FrequencyPlot(loops, "L_phase_deg", "Open loop arg L(jω)", "arg L [deg]");
  phase.horizontal_lines.push_back({-180.0, "−180°"});
  for (auto& curve : phase.series) ShiftToCrossover(curve, loops.at(curve.name));
  page.Figure(html::RenderSvg(phase), "Phase of L (unwrapped, delays included, shifted by whole turns so that it lies "
                                      "in (−360°, 0°] at ω_c); the phase margin is the distance to −180° at ω_c.");

  page.Heading("Sensitivity functions (thesis fig. 4.8)", level);
  html::Plot s = FrequencyPlot(loops, "S_magnitude_dB", "Sensitivity |S(jω)|", "|S| [dB]");
  s.horizontal_lines = {{0.0, "0 dB"}, {20.0 * std::log10(2.0), "Ms = 2"}};
  page.Figure(html::RenderSvg(s), "S = 1/(1 + L): disturbance and error attenuation; its peak is Ms.");
  html::Plot t = FrequencyPlot(loops, "T_magnitude_dB", "Complementary sensitivity |T(jω)|", "|T| [dB]");
  t.horizontal_lines = {{0.0, "0 dB"}};
  page.Figure(html::RenderSvg(t), "T = L/(1 + L): reference tracking and noise sensitivity; its peak is Mt.");

  page.Heading("Closed-loop step responses (thesis fig. 4.7)", level);
  html::Plot step = LoopPlot(loops, "step_response", "t_s", "y", 1e3);
  step.title = "Closed-loop unit-step response";
  step.x_label = "t [ms]";
  step.y_label = "y [-]";
  step.horizontal_lines = {{1.0, "reference"}};
  page.Figure(html::RenderSvg(step), "Response of the closed loop T to a unit reference step.");

  page.Heading("Root locus", level);
  index = 0;
  for (const auto& [name, l] : loops.items()) {
    const std::string color = html::PaletteColor(index++);
    if (!l.contains("root_locus") || l.at("root_locus").is_null()) {
      page.Paragraph(name + ": no root locus (a continuous loop with delay has infinitely many poles).");
      continue;
    }
    page.Figure(html::RenderSvg(RootLocusPlot(name, l, color)),
                "Closed-loop poles of " + name + " as K varies with the controller zeros fixed; k_max = " +
                    FormatValue(OptionalNumber(l.at("k_max"))) +
                    " is where the first branch leaves the stability region.");
  }
}

void AddPieces(html::Plot& plot, const Json& pieces, const std::string& legend, const std::string& color, bool dashed) {
  bool first = true;
  for (const auto& piece : pieces) {
    html::Series s = html::Line(first ? legend : "", NumberArray(piece.at("K")), NumberArray(piece.at("Ki_per_s")), color);
    s.dashed = dashed;
    plot.series.push_back(std::move(s));
    first = false;
  }
}

// The (K, K_i) plane at the loop's K_d: the stabilizing set's boundary, the part meeting the
// margins, the loop, k_max along its K_i, the Ziegler–Nichols rule and the tuned point.
html::Plot RegionPlot(const std::string& name, const Json& loop, const Json& tuning, const std::optional<TunedPoint>& tuned) {
  const Json& r = loop.at("stability_region");
  const Json& m = r.at("meeting_margins");
  html::Plot plot;
  plot.title = "Stabilizing (K, K_i) of " + name + " at K_d = " + FormatValue(r.at("Kd_s").get<double>()) + " s";
  plot.x_label = "K";
  plot.y_label = "K_i [1/s]";
  plot.width_px = 640;
  plot.height_px = 440;
  AddPieces(plot, r.at("boundary"), "stability boundary (D-decomposition)", html::PaletteColor(0), false);
  AddPieces(plot, m.at("boundary"),
            "meets |GM| ≥ " + FormatValue(m.at("min_gain_margin_dB").get<double>()) + " dB, PM ≥ " +
                FormatValue(m.at("min_phase_margin_deg").get<double>()) + "°",
            html::PaletteColor(2), true);
  const double K = loop.at("K").get<double>(), Ki = loop.at("Ki_per_s").get<double>();
  double top_K = std::max(K, OptionalNumber(loop.at("k_max")).value_or(0.0));
  double top_Ki = Ki;
  auto mark = [&](std::string label, double k, double ki, html::MarkerShape shape, int color) {
    plot.series.push_back(html::Markers(std::move(label), {k}, {ki}, shape, html::PaletteColor(color)));
    top_K = std::max(top_K, k);
    top_Ki = std::max(top_Ki, ki);
  };
  mark(name + " (K = " + FormatValue(K) + ", K_i = " + FormatValue(Ki) + ")", K, Ki, html::MarkerShape::kSquare, 3);
  if (const auto k_max = OptionalNumber(loop.at("k_max")))
    mark("k_max = " + FormatValue(*k_max) + " (K_i fixed)", *k_max, Ki, html::MarkerShape::kDiamond, 1);
  if (tuning.contains("ziegler_nichols_step") && tuning.at("ziegler_nichols_step").value("applicable", true)) {
    const Json& zn = tuning.at("ziegler_nichols_step");
    mark("Ziegler–Nichols seed (K̃, 1/T_i; T_d = " + FormatValue(zn.at("Td_s").get<double>()) + " s)",
         zn.at("K").get<double>(), 1.0 / zn.at("Ti_s").get<double>(), html::MarkerShape::kCross, 4);
  }
  if (tuned)
    mark("tuned (tune.json" + (tuned->Kd_s ? ", K_d = " + FormatValue(*tuned->Kd_s) + " s" : std::string()) + ")",
         tuned->K, tuned->Ki_per_s, html::MarkerShape::kCircle, 5);
  if (const auto range = r.at("K_range"); !range.is_null()) top_K = std::max(top_K, range.at(1).get<double>());
  top_Ki = std::max(top_Ki, OptionalNumber(r.at("Ki_max_per_s")).value_or(0.0));
  plot.x_range = html::AxisRange{0.0, 1.08 * top_K};
  plot.y_range = html::AxisRange{0.0, 1.08 * (top_Ki > 0.0 ? top_Ki : 1.0)};
  return plot;
}

void AddRegionPlots(html::HtmlPage& page, const Json& d, int level, const std::optional<TunedPoint>& tuned) {
  page.Heading("Stabilizing regions (D-decomposition)", level);
  for (const auto& [name, l] : d.at("loops").items()) {
    const Json& r = l.at("stability_region");
    page.Figure(html::RenderSvg(RegionPlot(name, l, d.at("tuning"), tuned)),
                "Every (K, K_i) inside the solid boundary keeps the " + d.at("domain").get<std::string>() +
                    " loop of " + name + " stable at K_d = " + FormatValue(r.at("Kd_s").get<double>()) +
                    " s; inside the dashed one it also meets the margin limits. The boundaries are solved exactly "
                    "(real roots at z = 1 / s = 0 and z = −1, complex roots along the unit circle / imaginary axis), not "
                    "found on a grid of gains.");
  }
}

}  // namespace

std::optional<TunedPoint> TunedPointOf(const Json& tune) {
  const std::string prefix = "controller.transport.before_sync.";
  if (!tune.is_object() || !tune.contains("tuned") || !tune.at("tuned").is_object()) return std::nullopt;
  const Json& p = tune.at("tuned").value("parameters", Json::object());
  if (!p.is_object()) return std::nullopt;
  const auto K = p.contains(prefix + "K_N_per_m") ? OptionalNumber(p.at(prefix + "K_N_per_m")) : std::nullopt;
  const auto Ki = p.contains(prefix + "Ki_per_s") ? OptionalNumber(p.at(prefix + "Ki_per_s")) : std::nullopt;
  if (!K || !Ki) return std::nullopt;
  return TunedPoint{*K, *Ki, p.contains(prefix + "Kd_s") ? OptionalNumber(p.at(prefix + "Kd_s")) : std::nullopt};
}

// Each loop with measured, Smith and Kalman feedback: a table, and S and T of the first loop.
void AddPredictorSection(html::HtmlPage& page, const Json& d, int level) {
  const Json& loops = d.at("loops");
  if (loops.empty() || !(loops.begin()->contains("smith") || loops.begin()->contains("kalman"))) return;
  page.Heading("Delay-compensating feedback (Smith, Kalman)", level);
  std::vector<std::vector<html::Cell>> rows;
  auto num = [](std::optional<double> v, int digits = 4) { return html::Cell(FormatValue(v, digits), "num"); };
  for (const auto& [name, l] : loops.items())
    for (const char* kind : {"measured", "smith", "kalman"}) {
      const Json* p = std::string(kind) == "measured" ? &l : (l.contains(kind) ? &l.at(kind) : nullptr);
      if (!p) continue;
      const Json& m = p->at("margins");
      rows.push_back({name, kind, p->at("closed_loop_stable").get<bool>() ? "yes" : "no",
                      num(OptionalNumber(p->at("k_max"))), num(OptionalNumber(m.at("gain_margin_dB")), 3),
                      num(OptionalNumber(m.at("phase_margin_deg")), 3), num(Scaled(m.at("delay_margin_s"), 1e3), 3),
                      num(OptionalNumber(m.at("Ms")), 3), num(OptionalNumber(m.at("Mt")), 3)});
    }
  page.Table({"loop", "feedback", "stable", "k_max", "GM [dB]", "PM [deg]", "delay margin [ms]", "Ms", "Mt"}, rows);
  page.Paragraph(kPredictorNote);
  const std::string first = loops.begin().key();
  const Json& l = loops.begin().value();
  Json curves = Json::object();
  curves[first + " measured"] = l;
  for (const char* kind : {"smith", "kalman"})
    if (l.contains(kind)) curves[first + " " + kind] = l.at(kind);
  html::Plot s = FrequencyPlot(curves, "S_magnitude_dB", "Sensitivity |S(jω)| of " + first + " by feedback", "|S| [dB]");
  s.horizontal_lines = {{0.0, "0 dB"}, {20.0 * std::log10(2.0), "Ms = 2"}};
  page.Figure(html::RenderSvg(s), "S = 1/(1 + L) with L broken at the plant input.");
  html::Plot t = FrequencyPlot(curves, "T_magnitude_dB", "Complementary sensitivity |T(jω)| of " + first + " by feedback",
                               "|T| [dB]");
  t.horizontal_lines = {{0.0, "0 dB"}};
  page.Figure(html::RenderSvg(t), "T = L/(1 + L) = 1 − S at the plant input.");
}

void AddDesignSections(html::HtmlPage& page, const Json& design, int level, const std::optional<TunedPoint>& tuned) {
  AddTables(page, design, level);
  AddPlots(page, design, level);
  AddPredictorSection(page, design, level);
  AddRegionPlots(page, design, level, tuned);
}

void AddDesignSections(html::HtmlPage& page, const Json& design, int level) {
  AddDesignSections(page, design, level, std::nullopt);
}

std::string DesignHtml(const Json& design, const std::optional<TunedPoint>& tuned) {
  html::HtmlPage page("dctsync design — stability-margin report");
  page.Subtitle("dctsync " + design.value("dctsync_version", std::string("?")) +
                " · linear analysis of the transport loop (thesis sections 3 and 4.3.1)");
  AddDesignSections(page, design, 2, tuned);
  return page.Render();
}

}  // namespace dctsync::reports

#include "design/stability_region.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "design/frequency_function.hpp"
#include "design/root_locus.hpp"
#include "design/margins.hpp"
#include "design/scalar_solvers.hpp"
#include "design/stability.hpp"

namespace dctsync::design {

namespace {

using Complex = std::complex<double>;
constexpr double kPi = std::numbers::pi;

struct Point {
  double K = 0.0, Ki = 0.0;
};

// c0 + cx·K + cy·K·K_i = 0: a real-root (or root-at-infinity) boundary, linear in (K, K·K_i).
struct Line {
  std::string kind;
  double c0 = 0.0, cx = 0.0, cy = 0.0;
};

// The characteristic function A + x·B + y·E (x = K, y = K·K_i) of one loop on the boundary
// (z = e^{jωT} or s = jω), its real-root lines, and the stability test at a point.
struct Family {
  std::function<std::array<Complex, 3>(double)> abe;
  double w_low = 0.0, w_high = 0.0;
  std::vector<Line> lines;
  std::function<bool(const PidController&)> stable;
  std::function<bool(const PidController&)> meets;
  // The gain limit of the ray K·C(1, K_i, K_d)·P, the boundary gains beyond any window included.
  std::function<GainLimit(double Ki)> ray_gain_limit;
  double Kd_s = 0.0;
};

// A boundary curve p(t), t in [t0, t1], and the K scale of the gain-margin copies.
struct Candidate {
  std::string kind;
  std::function<std::optional<Point>(double)> at;
  double t0 = 0.0, t1 = 0.0;
};

struct Window {
  double K = 1.0, Ki = 1.0;  // [0, K] × [0, Ki]
};

struct Sample {
  double t;
  std::optional<Point> p;
};

// Solves A·e^{jφ} + x·B + y·E = 0 for real (x, y); the point (x/γ, y/x), or nullopt where the
// system is singular or K <= 0.
std::optional<Point> Solve(const std::array<Complex, 3>& v, double phase_rad, double gamma) {
  const Complex a = v[0] * std::polar(1.0, phase_rad), b = v[1], e = v[2];
  const double det = b.real() * e.imag() - e.real() * b.imag();
  if (!(std::abs(det) > 1e-13 * std::abs(b) * std::abs(e))) return std::nullopt;
  const double x = (-a.real() * e.imag() + a.imag() * e.real()) / det;
  const double y = (-a.imag() * b.real() + a.real() * b.imag()) / det;
  if (!(x > 0.0) || !std::isfinite(x) || !std::isfinite(y)) return std::nullopt;
  return Point{x / gamma, y / x};
}

Candidate ComplexCurve(const Family& f, std::string kind, double phase_rad, double gamma) {
  return {std::move(kind), [&f, phase_rad, gamma](double w) { return Solve(f.abe(w), phase_rad, gamma); },
          f.w_low, f.w_high};
}

Candidate LineCurve(const Line& l, std::string kind, double gamma, const Window& w) {
  if (l.cy != 0.0) {
    return {std::move(kind),
            [l, gamma](double K) -> std::optional<Point> {
              return Point{K / gamma, -(l.c0 + l.cx * K) / (l.cy * K)};
            },
            1e-6 * w.K * gamma, 2.0 * w.K * gamma};
  }
  const double K0 = -l.c0 / l.cx;
  return {std::move(kind), [K0, gamma](double Ki) { return std::optional<Point>(Point{K0 / gamma, Ki}); }, 0.0,
          2.0 * w.Ki};
}

double Scaled(const Point& a, const Point& b, const Window& w) {
  return std::hypot((a.K - b.K) / w.K, (a.Ki - b.Ki) / w.Ki);
}

// K below 1e-3 of the window is left out: as K → 0 the closed-loop poles cluster at z = 1 (s = 0)
// with the plant's and controller's integrators, where no root-based test is reliable.
constexpr double kLowestK = 1e-3;

bool InWindow(const Point& p, const Window& w) {
  return p.K > kLowestK * w.K && p.K <= w.K && p.Ki >= 0.0 && p.Ki <= w.Ki;
}

// Samples c on a grid of n points (log-spaced when t0 > 0, joined by a uniform grid), then
// bisects segments that are long in window units.
std::vector<Sample> Trace(const Candidate& c, const Window& w, int n) {
  std::vector<double> ts;
  for (int i = 0; i < n; ++i) ts.push_back(c.t0 + (c.t1 - c.t0) * i / (n - 1));
  if (c.t0 > 0.0)
    for (int i = 0; i < n; ++i) ts.push_back(c.t0 * std::pow(c.t1 / c.t0, double(i) / (n - 1)));
  std::sort(ts.begin(), ts.end());
  std::vector<Sample> s;
  for (double t : ts) s.push_back({t, c.at(t)});
  std::vector<Sample> out{s.front()};
  const std::size_t cap = static_cast<std::size_t>(n) * 12;
  for (std::size_t i = 1; i < s.size(); ++i) {
    std::vector<Sample> pending{s[i]};
    while (!pending.empty()) {
      const Sample& prev = out.back();
      const Sample next = pending.back();
      const bool long_segment = prev.p && next.p && Scaled(*prev.p, *next.p, w) > 0.01 &&
                                (InWindow(*prev.p, w) || InWindow(*next.p, w));
      if (long_segment && next.t - prev.t > 1e-12 * std::abs(next.t) && out.size() + pending.size() < cap) {
        const double tm = 0.5 * (prev.t + next.t);
        pending.push_back({tm, c.at(tm)});
        continue;
      }
      out.push_back(next);
      pending.pop_back();
    }
  }
  return out;
}

// Whether segment i (s[i-1] → s[i]) of a traced curve lies in the window and separates points
// where `in` differs: tested just either side of the curve's point at the segment's middle.
bool Separates(const Candidate& c, const std::vector<Sample>& s, std::size_t i, const Window& w,
               const std::function<bool(const Point&)>& in) {
  if (!s[i - 1].p || !s[i].p) return false;
  const std::optional<Point> m = c.at(0.5 * (s[i - 1].t + s[i].t));
  const double dK = (s[i].p->K - s[i - 1].p->K) / w.K, dKi = (s[i].p->Ki - s[i - 1].p->Ki) / w.Ki;
  const double length = std::hypot(dK, dKi);
  if (!m || !InWindow(*m, w) || !(length > 0.0)) return false;
  const double d = std::clamp(1e-3 * length, 1e-9, 1e-4);
  const Point plus{m->K - d * dKi / length * w.K, m->Ki + d * dK / length * w.Ki};
  const Point minus{m->K + d * dKi / length * w.K, m->Ki - d * dK / length * w.Ki};
  return in(plus) != in(minus);
}

struct Traced {
  const Candidate* curve;
  std::vector<Sample> s;
  std::vector<bool> crossed;  // per segment: another segment (of any curve) crosses it
};

// Window-scaled coordinates of a sample.
std::array<double, 2> InWindowUnits(const Point& p, const Window& w) { return {p.K / w.K, p.Ki / w.Ki}; }

bool SegmentsCross(std::array<double, 2> a, std::array<double, 2> b, std::array<double, 2> c, std::array<double, 2> d) {
  auto side = [](std::array<double, 2> p, std::array<double, 2> q, std::array<double, 2> r) {
    const double v = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
    return (v > 0.0) - (v < 0.0);
  };
  const int s1 = side(a, b, c), s2 = side(a, b, d), s3 = side(c, d, a), s4 = side(c, d, b);
  return s1 != s2 && s3 != s4 && !(s1 == 0 && s2 == 0);
}

// Marks every segment that another segment crosses, via a grid over the window (segments
// outside it are never boundary, so they need no cut).
void MarkCrossings(std::vector<Traced>& curves, const Window& w) {
  constexpr int kCells = 48;
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> grid(kCells * kCells);
  auto cell = [](double v) {  // clamped before the conversion, which is undefined beyond int's range (and for NaN)
    const double c = std::floor(v * kCells);
    return c >= kCells - 1 ? kCells - 1 : c > 0.0 ? static_cast<int>(c) : 0;
  };
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const auto& s = curves[k].s;
    curves[k].crossed.assign(s.size(), false);
    for (std::size_t i = 1; i < s.size(); ++i) {
      if (!s[i - 1].p || !s[i].p) continue;
      const auto a = InWindowUnits(*s[i - 1].p, w), b = InWindowUnits(*s[i].p, w);
      if (std::max(a[0], b[0]) < 0.0 || std::min(a[0], b[0]) > 1.0 || std::max(a[1], b[1]) < 0.0 ||
          std::min(a[1], b[1]) > 1.0)
        continue;
      for (int x = cell(std::min(a[0], b[0])); x <= cell(std::max(a[0], b[0])); ++x)
        for (int y = cell(std::min(a[1], b[1])); y <= cell(std::max(a[1], b[1])); ++y) grid[x * kCells + y].emplace_back(k, i);
    }
  }
  for (const auto& members : grid)
    for (std::size_t u = 0; u < members.size(); ++u)
      for (std::size_t v = u + 1; v < members.size(); ++v) {
        const auto [k1, i1] = members[u];
        const auto [k2, i2] = members[v];
        if (k1 == k2 && (i1 == i2 || i1 + 1 == i2 || i2 + 1 == i1)) continue;
        const auto& s1 = curves[k1].s;
        const auto& s2 = curves[k2].s;
        if (!SegmentsCross(InWindowUnits(*s1[i1 - 1].p, w), InWindowUnits(*s1[i1].p, w), InWindowUnits(*s2[i2 - 1].p, w),
                           InWindowUnits(*s2[i2].p, w)))
          continue;
        curves[k1].crossed[i1] = true;
        curves[k2].crossed[i2] = true;
      }
}

// The separating segments of one traced curve. Which cells of the D-decomposition lie either
// side of a curve changes only where another curve crosses it, so each run of uncrossed
// segments is tested at its ends and middle and, where those agree, takes their answer; a
// crossed segment, or a run whose tests disagree, is tested segment by segment.
std::vector<RegionPiece> Separating(const Traced& t, const Window& w, const std::function<bool(const Point&)>& in) {
  const auto& s = t.s;
  std::vector<bool> boundary(s.size(), false);
  auto test = [&](std::size_t i) { return Separates(*t.curve, s, i, w, in); };
  auto in_window = [&](std::size_t i) {
    return s[i - 1].p && s[i].p && (InWindow(*s[i - 1].p, w) || InWindow(*s[i].p, w));
  };
  for (std::size_t i = 1; i < s.size();) {
    if (!in_window(i) || t.crossed[i]) {
      boundary[i] = in_window(i) && test(i);
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end + 1 < s.size() && in_window(end + 1) && !t.crossed[end + 1]) ++end;
    const bool first = test(i);
    const bool agree = end == i || (test((i + end) / 2) == first && test(end) == first);
    for (std::size_t j = i; j <= end; ++j) boundary[j] = agree ? first : test(j);
    i = end + 1;
  }
  std::vector<RegionPiece> pieces;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (!boundary[i]) continue;
    if (!boundary[i - 1]) pieces.push_back({t.curve->kind, {s[i - 1].p->K}, {s[i - 1].p->Ki}});
    pieces.back().K.push_back(s[i].p->K);
    pieces.back().Ki_per_s.push_back(s[i].p->Ki);
  }
  return pieces;
}

std::vector<Candidate> StabilityCandidates(const Family& f, const Window& w) {
  std::vector<Candidate> c{ComplexCurve(f, "complex_root", 0.0, 1.0)};
  for (const auto& l : f.lines) c.push_back(LineCurve(l, l.kind, 1.0, w));
  return c;
}

// The gain-margin copies of the stability boundary (K scaled by 1/Γ and Γ) and the curves on
// which the loop has a gain crossover with exactly the phase margin (±).
std::vector<Candidate> MarginCandidates(const Family& f, const Window& w, const StabilityRegionOptions& o) {
  const double gamma = std::pow(10.0, o.min_gain_margin_dB / 20.0);
  const double phase = o.min_phase_margin_deg * kPi / 180.0;
  std::vector<Candidate> c;
  for (double g : {gamma, 1.0 / gamma}) {
    c.push_back(ComplexCurve(f, "gain_margin", 0.0, g));
    for (const auto& l : f.lines)
      if (l.c0 != 0.0 || l.cx != 0.0) c.push_back(LineCurve(l, "gain_margin", g, w));  // K_i = 0 scales to itself
  }
  c.push_back(ComplexCurve(f, "phase_margin", phase, 1.0));
  c.push_back(ComplexCurve(f, "phase_margin", -phase, 1.0));
  c.push_back(LineCurve({"", 0.0, 0.0, 1.0}, "real_root_K_i_0", 1.0, w));  // K_i = 0 edge of the set
  return c;
}

std::vector<RegionPiece> Boundary(const std::vector<Candidate>& candidates, const Window& w, int n,
                                  const std::function<bool(const Point&)>& in) {
  std::vector<Traced> curves;
  for (const auto& c : candidates) curves.push_back({&c, Trace(c, w, n), {}});
  MarkCrossings(curves, w);
  std::vector<RegionPiece> out;
  for (const auto& t : curves)
    for (auto& piece : Separating(t, w, in)) out.push_back(std::move(piece));
  return out;
}

void Extent(const std::vector<RegionPiece>& pieces, std::optional<std::pair<double, double>>& k_range,
            std::optional<double>& ki_max) {
  for (const auto& p : pieces)
    for (std::size_t i = 0; i < p.K.size(); ++i) {
      k_range = k_range ? std::pair{std::min(k_range->first, p.K[i]), std::max(k_range->second, p.K[i])}
                        : std::pair{p.K[i], p.K[i]};
      ki_max = std::max(ki_max.value_or(0.0), p.Ki_per_s[i]);
    }
}

// Initial window from the complex-root curve near the scale of the loops (K, K_i: their largest).
Window FirstWindow(const Family& f, double K, double Ki, int n) {
  const Candidate c = ComplexCurve(f, "", 0.0, 1.0);
  const double K_cap = 20.0 * K;
  double K_top = 1.5 * K, Ki_top = 1.5 * Ki;
  std::vector<double> kis;
  for (int i = 0; i < 4 * n; ++i) {
    const double t = c.t0 * std::pow(c.t1 / c.t0, double(i) / (4 * n - 1));
    if (const auto p = c.at(t); p && p->Ki >= 0.0 && p->K <= K_cap) {
      K_top = std::max(K_top, p->K);
      kis.push_back(p->Ki);
    }
  }
  std::sort(kis.begin(), kis.end());
  const double Ki_ref = Ki > 0.0 ? Ki : (kis.empty() ? 1.0 : std::max(kis[kis.size() / 2], 1e-12));
  for (double ki : kis) if (ki <= 20.0 * Ki_ref) Ki_top = std::max(Ki_top, ki);
  return {K_top, Ki_top > 0.0 ? Ki_top : Ki_ref};
}

// K values along K_i = Ki where a stability candidate crosses, then the stable intervals.
std::vector<std::pair<double, double>> IntervalsAlong(const Family& f, const std::vector<Candidate>& candidates,
                                                      const Window& w, int n, double Ki) {
  std::vector<double> cuts{0.0, 2.0 * w.K};
  for (const auto& c : candidates) {
    const auto s = Trace(c, w, n);
    auto offset = [&](double t) { const auto p = c.at(t); return p ? p->Ki - Ki : NAN; };
    for (std::size_t i = 1; i < s.size(); ++i) {
      if (!s[i - 1].p || !s[i].p) continue;
      const double a = s[i - 1].p->Ki - Ki, b = s[i].p->Ki - Ki;
      if ((a > 0) == (b > 0)) continue;
      const double t = FindRootBrent(offset, s[i - 1].t, s[i].t);
      if (const auto p = c.at(t); p && p->K > 0.0) cuts.push_back(p->K);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<std::pair<double, double>> intervals;
  for (std::size_t i = 1; i < cuts.size(); ++i) {
    if (!(cuts[i] > cuts[i - 1])) continue;
    if (!f.stable({0.5 * (cuts[i - 1] + cuts[i]), Ki, f.Kd_s})) continue;
    if (!intervals.empty() && intervals.back().second == cuts[i - 1]) intervals.back().second = cuts[i];
    else intervals.emplace_back(cuts[i - 1], cuts[i]);
  }
  // An interval reaching the last cut, stable just beyond it (the window's end, not a crossing),
  // goes on to the first boundary gain of the ray after which the loop is unstable, or for ever.
  const double top = cuts.back();
  if (intervals.empty() || intervals.back().second != top || !f.stable({top * (1.0 + 1e-6), Ki, f.Kd_s}))
    return intervals;
  std::vector<double> beyond;
  for (double g : f.ray_gain_limit(Ki).boundary_gains)
    if (g > top) beyond.push_back(g);
  double end = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < beyond.size(); ++i) {
    const double probe = i + 1 < beyond.size() ? 0.5 * (beyond[i] + beyond[i + 1]) : 2.0 * beyond[i];
    if (!f.stable({probe, Ki, f.Kd_s})) {
      end = beyond[i];
      break;
    }
  }
  intervals.back().second = end;
  return intervals;
}

// The region at f's K_d, traced over a window that holds every loop, then located for each loop.
std::vector<StabilityRegion> Compute(const Family& f, const std::vector<PidController>& loops,
                                     const StabilityRegionOptions& o) {
  if (o.curve_points < 8) throw std::invalid_argument("curve_points = " + std::to_string(o.curve_points) + "; must be >= 8");
  auto pid = [&](const Point& p) { return PidController{p.K, p.Ki, f.Kd_s}; };
  auto stable = [&](const Point& p) { return p.K > 0.0 && p.Ki >= 0.0 && f.stable(pid(p)); };
  auto meets = [&](const Point& p) { return stable(p) && f.meets(pid(p)); };
  double K = 0.0, Ki = 0.0;
  for (const auto& l : loops) {
    K = std::max(K, l.K);
    Ki = std::max(Ki, l.Ki_per_s);
  }
  StabilityRegion r;
  r.Kd_s = f.Kd_s;
  // Pass 1 finds where the sets lie; pass 2 traces them again at the resolution of their extent.
  Window w = FirstWindow(f, K, Ki, o.curve_points);
  for (int pass = 0; pass < 2; ++pass) {
    const int n = pass == 0 ? std::max(8, o.curve_points / 3) : o.curve_points;
    r.boundary = Boundary(StabilityCandidates(f, w), w, n, stable);
    if (pass == 1) r.margin_boundary = Boundary(MarginCandidates(f, w, o), w, n, meets);
    r.K_range.reset();
    r.Ki_max_per_s.reset();
    r.margin_K_range.reset();
    r.margin_Ki_max_per_s.reset();
    Extent(r.boundary, r.K_range, r.Ki_max_per_s);
    Extent(r.margin_boundary, r.margin_K_range, r.margin_Ki_max_per_s);
    if (pass == 0 && r.K_range) w = {1.15 * std::max(r.K_range->second, K), 1.15 * std::max(*r.Ki_max_per_s, Ki)};
  }
  std::vector<StabilityRegion> located;
  for (const auto& loop : loops) {
    StabilityRegion l = r;
    if (loop.Ki_per_s > 0.0)
      l.K_intervals = IntervalsAlong(f, StabilityCandidates(f, w), w, o.curve_points, loop.Ki_per_s);
    l.loop_inside = stable({loop.K, loop.Ki_per_s});
    l.loop_meets_margins = l.loop_inside && f.meets(loop);
    located.push_back(std::move(l));
  }
  return located;
}

// Loops for one region: validated, all at one K_d.
void ValidateSharedKd(const std::vector<PidController>& loops) {
  if (loops.empty()) throw std::invalid_argument("no loops given for the stabilizing region");
  for (const auto& l : loops) {
    Validate(l);
    if (l.Kd_s != loops.front().Kd_s)
      throw std::invalid_argument("Kd_s = " + std::to_string(l.Kd_s) + " s and " + std::to_string(loops.front().Kd_s) +
                                  " s; the loops of one region share K_d");
  }
}

std::function<bool(const PidController&)> MarginTest(std::function<Margins(const PidController&)> margins,
                                                     const StabilityRegionOptions& o) {
  return [margins = std::move(margins), o](const PidController& c) {
    const Margins m = margins(c);
    return (!m.gain_margin_dB || std::abs(*m.gain_margin_dB) >= o.min_gain_margin_dB) &&
           (!m.phase_margin_deg || std::abs(*m.phase_margin_deg) >= o.min_phase_margin_deg);
  };
}

// GM and PM only, bracketed on a 300-point grid (4–5 % apart), with delay points only where |L|
// exceeds a quarter of the gain-margin limit 1/Γ: the test runs at thousands of points.
MarginOptions ScreeningMargins(const StabilityRegionOptions& o) {
  MarginOptions m;
  m.grid_points = 300;
  m.peaks = false;
  m.crossover_roots = false;
  m.delay_points_min_gain = 0.25 * std::pow(10.0, -o.min_gain_margin_dB / 20.0);
  return m;
}

}  // namespace

std::vector<StabilityRegion> ComputeStabilityRegions(const DiscreteTransferFunction& path,
                                                     const std::vector<PidController>& loops,
                                                     const StabilityRegionOptions& options) {
  ValidatePlant(path);
  ValidateSharedKd(loops);
  const DiscreteTransferFunction folded = FoldDelay(path);
  const Polynomial np = folded.num, dp = folded.den;
  const double T = path.sample_time_s, Kd = loops.front().Kd_s;
  Family f;
  f.Kd_s = Kd;
  // T z(z − 1)·D + K((T + K_d)z² − (T + 2K_d)z + K_d)·N + K·K_i·T² z²·N (eq. 4.10 over T z(z − 1)).
  f.abe = [=](double w) {
    const Complex z = std::polar(1.0, w * T);
    const Complex n = np(z);
    return std::array<Complex, 3>{T * z * (z - 1.0) * dp(z), ((T + Kd) * z * z - (T + 2 * Kd) * z + Kd) * n,
                                  T * T * z * z * n};
  };
  f.w_high = kPi / T * (1 - 1e-7);
  f.w_low = kPi / T * 1e-5;
  f.lines = {{"real_root_z_1", 0.0, 0.0, 1.0},
             {"real_root_z_minus_1", 2 * T * dp(-1.0), (2 * T + 4 * Kd) * np(-1.0), T * T * np(-1.0)}};
  if (f.lines[1].cx == 0.0 && f.lines[1].cy == 0.0) f.lines.pop_back();
  f.stable = [=](const PidController& c) { return IsClosedLoopStable(Series(DiscretePid(c, T), path)); };
  f.ray_gain_limit = [=](double Ki) { return LargestStableGain(Series(DiscretePid({1.0, Ki, Kd}, T), path)); };
  f.meets = MarginTest([=](const PidController& c) { return ComputeMargins(Series(DiscretePid(c, T), path), ScreeningMargins(options)); },
                       options);
  return Compute(f, loops, options);
}

std::vector<StabilityRegion> ComputeStabilityRegions(const TransferFunction& plant, const std::vector<PidController>& loops,
                                                     const StabilityRegionOptions& options) {
  ValidatePlant(plant);
  ValidateSharedKd(loops);
  const Polynomial np = plant.num.Trimmed(), dp = plant.den;
  const double tau = plant.input_delay_s, Kd = loops.front().Kd_s;
  const int n = dp.Degree(), m = np.Degree();
  if (Kd > 0.0 && m + 2 > n + 1) {
    throw std::invalid_argument("Kd_s = " + std::to_string(Kd) + " s on a plant of relative degree " +
                                std::to_string(n - m) + "; a continuous PID needs a strictly proper plant");
  }
  Family f;
  f.Kd_s = Kd;
  // s·D + K(K_d s² + s)·N·e^{−sτ} + K·K_i·N·e^{−sτ} (eq. 4.8 over s).
  f.abe = [=](double w) {
    const Complex s(0.0, w), d = std::polar(1.0, -w * tau), v = np(s) * d;
    return std::array<Complex, 3>{s * dp(s), (Kd * s * s + s) * v, v};
  };
  const auto [lo, hi] = ToFrequencyFunction(plant).NaturalRange();
  f.w_low = lo / 10.0;
  f.w_high = hi;
  f.lines = {{"real_root_s_0", 0.0, 0.0, 1.0}};
  // The top coefficient of the characteristic function vanishes (without delay a root through
  // s = ∞; with one, the neutral root chain reaching the axis).
  const double top = Kd > 0.0 ? (m + 2 == n + 1 ? Kd * np.Leading() : 0.0) : (m == n ? np.Leading() : 0.0);
  if (top != 0.0) {
    const double ratio = dp.Leading() / top;
    f.lines.push_back({"infinite_root", tau > 0.0 ? -std::abs(ratio) : ratio, 1.0, 0.0});
  }
  f.stable = [=](const PidController& c) { return IsClosedLoopStable(Series(ContinuousPid(c), plant)); };
  f.ray_gain_limit = [=](double Ki) { return LargestStableGain(Series(ContinuousPid({1.0, Ki, Kd}), plant)); };
  f.meets = MarginTest([=](const PidController& c) { return ComputeMargins(Series(ContinuousPid(c), plant), ScreeningMargins(options)); },
                       options);
  return Compute(f, loops, options);
}

StabilityRegion ComputeStabilityRegion(const DiscreteTransferFunction& path, const PidController& loop,
                                       const StabilityRegionOptions& options) {
  return ComputeStabilityRegions(path, {loop}, options).front();
}

StabilityRegion ComputeStabilityRegion(const TransferFunction& plant, const PidController& loop,
                                       const StabilityRegionOptions& options) {
  return ComputeStabilityRegions(plant, {loop}, options).front();
}

}  // namespace dctsync::design

#include "optimize/sweep/sweep_plan.hpp"

#include <algorithm>
#include <cmath>

#include "optimize/solver/random.hpp"
#include "sim/config/json_path.hpp"

namespace dctsync::optimize::sweep {
namespace {

using config::InputError;
using config::Json;

// Streams of the seed: the per-case draws and the per-axis strata permutations.
constexpr std::uint64_t kCaseStream = 0x5357454550ULL;    // "SWEEP"
constexpr std::uint64_t kStrataStream = 0x4C4853ULL;      // "LHS"
constexpr double kMaxCases = 1e8;

void CollectLeaves(const Json& j, const std::string& path, std::vector<std::string>& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) CollectLeaves(value, config::JoinPath(path, key), out);
  } else if (j.is_array() && !j.empty() && j.front().is_object()) {
    for (std::size_t i = 0; i < j.size(); ++i) CollectLeaves(j[i], path + "[" + std::to_string(i) + "]", out);
  } else {
    out.push_back(path);
  }
}

std::string NumberText(double v) { return config::FormatNumber(v); }

SweepAxis CheckAxis(const sim::SweepAxisParams& given, const std::string& at, sim::SweepMode mode,
                    const std::vector<config::ResolvedConfig>& bases, const std::vector<std::string>& scenarios) {
  SweepAxis axis;
  axis.path = given.path;
  axis.count = given.count;
  if (!given.values.empty()) {
    axis.kind = AxisKind::kValues;
    axis.values = given.values;
  } else if (given.min) {
    axis.kind = AxisKind::kRange;
    axis.low = *given.min;
    axis.high = *given.max;
  } else {
    axis.kind = AxisKind::kFactor;
    axis.low = *given.factor_min;
    axis.high = *given.factor_max;
  }
  const std::string field = at + ".path = '" + given.path + "'";
  for (std::size_t s = 0; s < bases.size(); ++s) {
    const Json dump = config::WriteJson(bases[s].config);
    const Json* leaf = FindLeaf(dump, given.path);
    if (!leaf) {
      std::vector<std::string> leaves;
      CollectLeaves(dump, "", leaves);
      throw InputError(field + ": no such config leaf" + config::DidYouMean(given.path, leaves) +
                       " (`dctsync config --dump` lists them)");
    }
    if (!leaf->is_number() && !leaf->is_null())
      throw InputError(field + ": the leaf is " + (leaf->is_object() ? "a group" : "a " + config::JsonTypeName(*leaf)) +
                       " (" + leaf->dump().substr(0, 60) + "); a sweep axis must be a numeric leaf");
    const std::string scenario = " (scenario '" + scenarios[s] + "')";
    if (leaf->is_number_integer() && !(axis.kind == AxisKind::kValues &&
                                       std::all_of(axis.values.begin(), axis.values.end(),
                                                   [](double v) { return v == std::round(v); })))
      throw InputError(field + ": the leaf is an integer; give integer values, not a range");
    if (leaf->is_null() && (axis.kind == AxisKind::kFactor || mode == sim::SweepMode::kOneAtATime))
      throw InputError(field + ": the leaf is null in the base configuration" + scenario + "; " +
                       (axis.kind == AxisKind::kFactor ? "a factor range" : "one_at_a_time") +
                       " needs a nominal value (give one with --set or in the config file)");
    // The leaf must accept a number through the same path as --set (e.g. not an optional group).
    const double probe = leaf->is_number() ? leaf->get<double>() : axis.kind == AxisKind::kValues ? axis.values[0] : axis.low;
    config::ResolvedConfig copy = bases[s];
    try {
      config::ApplySet(given.path + "=" + NumberText(probe), copy);
    } catch (const InputError& e) {
      throw InputError(field + ": not a numeric leaf: " + e.what());
    }
  }
  return axis;
}

std::size_t GridSize(const SweepAxis& a) { return a.kind == AxisKind::kValues ? a.values.size() : static_cast<std::size_t>(a.count); }

// Fisher–Yates permutation of 0..n-1 from its own stream of the seed.
std::vector<std::uint32_t> Permutation(std::size_t n, std::uint64_t seed) {
  std::vector<std::uint32_t> p(n);
  for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<std::uint32_t>(i);
  std::mt19937_64 rng(seed);
  for (std::size_t i = n; i > 1; --i) std::swap(p[i - 1], p[UniformIndex(rng, i)]);
  return p;
}

// Maps a unit draw u in [0, 1) onto the axis (a value chosen uniformly, or a uniform range).
AxisPoint FromUnit(const SweepAxis& a, double u) {
  if (a.kind == AxisKind::kValues) {
    const auto i = std::min(static_cast<std::size_t>(u * static_cast<double>(a.values.size())), a.values.size() - 1);
    return {a.values[i], false};
  }
  return {a.low + u * (a.high - a.low), a.kind == AxisKind::kFactor};
}

AxisPoint GridPoint(const SweepAxis& a, std::size_t k) {
  if (a.kind == AxisKind::kValues) return {a.values[k], false};
  const double v = k + 1 == GridSize(a) ? a.high : a.low + (a.high - a.low) * static_cast<double>(k) / (a.count - 1);
  return {v, a.kind == AxisKind::kFactor};
}

// one_at_a_time ends: the smallest and largest value, or the range's ends.
AxisPoint End(const SweepAxis& a, bool high) {
  if (a.kind == AxisKind::kValues)
    return {high ? *std::max_element(a.values.begin(), a.values.end()) : *std::min_element(a.values.begin(), a.values.end()), false};
  return {high ? a.high : a.low, a.kind == AxisKind::kFactor};
}

}  // namespace

const Json* FindLeaf(const Json& document, const std::string& path) {
  try {
    const Json::json_pointer pointer = config::PointerOfPath(path);
    return document.contains(pointer) ? &document.at(pointer) : nullptr;
  } catch (const Json::exception&) {
    return nullptr;
  }
}

std::vector<AxisPoint> SweepPlan::CasePoint(std::size_t case_index) const {
  std::vector<AxisPoint> point(axes.size());
  switch (mode) {
    case sim::SweepMode::kGrid: {  // the last axis varies fastest
      std::size_t rest = case_index;
      for (std::size_t j = axes.size(); j-- > 0;) {
        const std::size_t n = GridSize(axes[j]);
        point[j] = GridPoint(axes[j], rest % n);
        rest /= n;
      }
      break;
    }
    case sim::SweepMode::kMonteCarlo:
    case sim::SweepMode::kLatinHypercube: {
      std::mt19937_64 rng(DeriveSeed(DeriveSeed(seed, kCaseStream), case_index));
      for (std::size_t j = 0; j < axes.size(); ++j) {
        double u = Uniform01(rng);
        if (mode == sim::SweepMode::kLatinHypercube) u = (strata[j][case_index] + u) / static_cast<double>(cases);
        point[j] = FromUnit(axes[j], u);
      }
      break;
    }
    case sim::SweepMode::kOneAtATime:  // case 0 nominal; case 1 + 2j axis j low, 2 + 2j high
      for (std::size_t j = 0; j < axes.size(); ++j) point[j] = {1.0, true};
      if (case_index > 0) point[(case_index - 1) / 2] = End(axes[(case_index - 1) / 2], case_index % 2 == 0);
      break;
  }
  return point;
}

SweepPlan MakeSweepPlan(const config::Config& config, const std::vector<config::ResolvedConfig>& bases) {
  const sim::SweepParams& p = config.sweep;
  if (p.axes.empty())
    throw InputError("sweep.axes: no axes; name at least one config leaf to vary, e.g. "
                     "{\"sweep\": {\"axes\": [{\"path\": \"plant.hydraulics.delay_s\", \"values\": [0.005, 0.008]}]}}");
  SweepPlan plan;
  plan.mode = p.mode;
  plan.seed = config.seed;
  for (std::size_t j = 0; j < p.axes.size(); ++j)
    plan.axes.push_back(CheckAxis(p.axes[j], "sweep.axes[" + std::to_string(j) + "]", p.mode, bases, p.scenarios));
  switch (p.mode) {
    case sim::SweepMode::kGrid: {
      double cases = 1.0;
      for (const auto& a : plan.axes) cases *= static_cast<double>(GridSize(a));
      if (cases > kMaxCases)
        throw InputError("sweep.axes: the grid has " + NumberText(cases) + " cases; must be <= 1e8 (use monte_carlo)");
      plan.cases = static_cast<std::size_t>(cases);
      break;
    }
    case sim::SweepMode::kMonteCarlo: plan.cases = static_cast<std::size_t>(p.cases); break;
    case sim::SweepMode::kLatinHypercube:
      plan.cases = static_cast<std::size_t>(p.cases);
      for (std::size_t j = 0; j < plan.axes.size(); ++j)
        plan.strata.push_back(Permutation(plan.cases, DeriveSeed(DeriveSeed(plan.seed, kStrataStream), j)));
      break;
    case sim::SweepMode::kOneAtATime: plan.cases = 1 + 2 * plan.axes.size(); break;
  }
  return plan;
}

}  // namespace dctsync::optimize::sweep

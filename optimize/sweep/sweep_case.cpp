#include "optimize/sweep/sweep_case.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "sim/analysis/transport_margins.hpp"
#include "sim/closed_loop/closed_loop.hpp"
#include "sim/config/format.hpp"
#include "sim/plant/plant.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::optimize::sweep {
namespace {

using config::InputError;
using config::Json;
using Cells = std::map<std::string, std::string>;

bool WantsClosedLoop(const config::Config& c) { return c.sweep.analysis != sim::SweepAnalysis::kMargins; }
bool WantsMargins(const config::Config& c) { return c.sweep.analysis != sim::SweepAnalysis::kClosedLoop; }

// A text cell: quoted when it holds a separator or a quote; line breaks become spaces, so every
// row is one line (resume and merge work on lines).
std::string CsvText(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  if (text.find_first_of(",\"") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string Cell(const Json& j) {
  if (j.is_boolean()) return j.get<bool>() ? "1" : "0";
  if (j.is_number()) return CsvNumber(j.get<double>());
  if (j.is_string()) return CsvText(j.get<std::string>());
  return "";
}

// Every scalar of `object` as "<prefix>.<key>" (nested objects as "<prefix>.<key>.<sub>"); the
// gear is in the prefix already.
void Flatten(const Json& object, const std::string& prefix, Cells& cells, std::vector<std::string>* names) {
  for (const auto& [key, value] : object.items()) {
    if (key == "gear" || value.is_array()) continue;
    const std::string name = prefix + "." + key;
    if (value.is_object()) {
      Flatten(value, name, cells, names);
      continue;
    }
    if (names) names->push_back(name);
    cells[name] = Cell(value);
  }
}

// "positive", "negative", and "positive_2" for a gear's second request in the run.
std::vector<std::string> EngagementLabels(const sim::ScenarioParams& scenario) {
  std::vector<std::string> labels;
  std::map<sim::Gear, int> seen;
  for (const auto& r : scenario.gear_requests) {
    if (r.gear == sim::Gear::kNeutral) continue;
    const std::string gear = r.gear == sim::Gear::kPositive ? "positive" : "negative";
    const int n = ++seen[r.gear];
    labels.push_back(n == 1 ? gear : gear + "_" + std::to_string(n));
  }
  return labels;
}

void AddClosedLoopCells(const std::vector<sim::metrics::EngagementMetrics>& metrics,
                        const sim::ScenarioParams& scenario, Cells& cells, std::vector<std::string>* names) {
  const auto labels = EngagementLabels(scenario);
  const Json engagements = sim::metrics::EngagementsJson(metrics);
  for (std::size_t k = 0; k < std::min(labels.size(), engagements.size()); ++k)
    Flatten(engagements[k], labels[k], cells, names);
}

void AddMarginCells(const std::vector<sim::StateLoopMargins>& margins, Cells& cells, std::vector<std::string>* names) {
  auto put = [&](const std::string& name, const std::string& value) {
    if (names) names->push_back(name);
    cells[name] = value;
  };
  auto number = [](const std::optional<double>& v) { return v ? CsvNumber(*v) : std::string(); };
  for (const auto& m : margins) {
    put(m.state + ".gain_margin_dB", number(m.gain_margin_dB));
    put(m.state + ".phase_margin_deg", number(m.phase_margin_deg));
    put(m.state + ".delay_margin_s", number(m.delay_margin_s));
    put(m.state + ".k_max", number(m.k_max));
    put(m.state + ".stable", m.stable ? "1" : "0");
  }
}

std::vector<sim::StateLoopMargins> CaseMargins(const config::Config& c) {
  // The true plant in the loop; the predictors keep the controller's model (the nominal plant).
  return sim::TransportLoopMargins(sim::plant::TruePlantParams(c), c.controller,
                                   {.gain_limits = true, .predictor_model = &c.plant});
}

// The case's configuration of one scenario: its base with every axis value set like --set.
config::ResolvedConfig CaseConfig(const SweepSetup& setup, std::size_t scenario, const std::vector<double>& values) {
  config::ResolvedConfig resolved = setup.scenario_bases[scenario];
  for (std::size_t j = 0; j < values.size(); ++j)
    config::ApplySet(setup.plan.axes[j].path + "=" + CsvNumber(values[j]), resolved);
  config::Validate(resolved.config, "", resolved.sources);
  config::ResolveDerivedFields(resolved);
  return resolved;
}

}  // namespace

std::string CsvNumber(double value) {
  if (!std::isfinite(value)) return "";
  return config::ShortestNumber(value);
}

SweepSetup PrepareSweep(const config::ConfigRequest& request) {
  SweepSetup setup;
  setup.base = config::ResolveConfig(request, sim::BuiltinScenarioPatch).config;
  const auto& scenarios = setup.base.sweep.scenarios;
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    if (!sim::BuiltinScenarioPatch(scenarios[s]))
      throw InputError("sweep.scenarios[" + std::to_string(s) + "] = '" + scenarios[s] +
                       "': unknown scenario; expected one of " + sim::BuiltinScenarioNames());
    config::ConfigRequest with_scenario = request;
    with_scenario.scenario_name = scenarios[s];
    setup.scenario_bases.push_back(config::ResolveConfig(with_scenario, sim::BuiltinScenarioPatch));
  }
  setup.plan = MakeSweepPlan(setup.base, setup.scenario_bases);
  for (const auto& b : setup.scenario_bases) {
    const Json dump = config::WriteJson(b.config);
    std::vector<double> nominal;
    for (const auto& a : setup.plan.axes) {
      const Json* leaf = FindLeaf(dump, a.path);
      nominal.push_back(leaf && leaf->is_number() ? leaf->get<double>() : NAN);
    }
    setup.nominals.push_back(std::move(nominal));
  }
  setup.columns = SweepColumns(setup.base, setup.scenario_bases, setup.plan);
  return setup;
}

std::vector<std::string> SweepColumns(const config::Config& base, const std::vector<config::ResolvedConfig>& scenario_bases,
                                      const SweepPlan& plan) {
  std::vector<std::string> columns = {"case", "scenario"};
  for (const auto& a : plan.axes) columns.push_back(a.path);
  columns.push_back("status");
  std::vector<std::string> metrics;
  auto add_unique = [&](const std::vector<std::string>& names) {
    for (const auto& n : names)
      if (std::find(metrics.begin(), metrics.end(), n) == metrics.end()) metrics.push_back(n);
  };
  Cells ignored;
  if (WantsClosedLoop(base))
    for (const auto& b : scenario_bases) {
      sim::closed_loop::ClosedLoopResult dry;  // a run that did not happen: the metrics' names
      for (const auto& r : b.config.scenario.gear_requests)
        if (r.gear != sim::Gear::kNeutral) dry.engagements.emplace_back().gear = r.gear;
      std::vector<std::string> names;
      AddClosedLoopCells(dry.engagements, b.config.scenario, ignored, &names);
      add_unique(names);
    }
  if (WantsMargins(base)) {
    std::vector<std::string> names;
    AddMarginCells(sim::TransportLoopMargins(scenario_bases.front().config.plant, scenario_bases.front().config.controller),
                   ignored, &names);
    add_unique(names);
  }
  columns.insert(columns.end(), metrics.begin(), metrics.end());
  columns.push_back("message");
  return columns;
}

CaseOutput RunSweepCase(const SweepSetup& setup, std::size_t case_index) {
  const std::vector<AxisPoint> point = setup.plan.CasePoint(case_index);
  CaseOutput out;
  for (std::size_t s = 0; s < setup.scenario_bases.size(); ++s) {
    std::vector<double> values;
    for (std::size_t j = 0; j < point.size(); ++j)
      values.push_back(point[j].factor ? point[j].value * setup.nominals[s][j] : point[j].value);
    Cells cells;
    cells["case"] = std::to_string(case_index);
    cells["scenario"] = CsvText(setup.base.sweep.scenarios[s]);
    for (std::size_t j = 0; j < values.size(); ++j) cells[setup.plan.axes[j].path] = CsvNumber(values[j]);
    std::string status = "ok", message;
    try {
      const config::Config c = CaseConfig(setup, s, values).config;
      if (WantsClosedLoop(c)) {
        const auto result = sim::closed_loop::RunClosedLoop(c);
        AddClosedLoopCells(result.engagements, c.scenario, cells, nullptr);
        if (result.status != sim::closed_loop::RunStatus::kOk) {
          status = sim::closed_loop::RunStatusName(result.status);
          message = result.message;
        } else if (!result.AllEngaged()) {
          status = "not_engaged";
          message = "a requested gear did not engage before the next request or the end of the run";
        }
      }
      if (WantsMargins(c)) {
        const auto margins = CaseMargins(c);
        AddMarginCells(margins, cells, nullptr);
        for (const auto& m : margins)
          if (!m.stable && status == "ok") {
            status = "unstable_loop";
            message = "the transport loop of state " + m.state + " is unstable";
          }
      }
    } catch (const InputError& e) {
      status = "invalid_config";
      message = e.what();
    } catch (const std::exception& e) {  // e.g. a transport model the linear analysis refuses
      status = "analysis_error";
      message = e.what();
    }
    cells["status"] = status;
    cells["message"] = CsvText(message);
    out.failed_rows += status != "ok";
    for (std::size_t c = 0; c < setup.columns.size(); ++c) {
      const auto it = cells.find(setup.columns[c]);
      out.rows.append(c == 0 ? "" : ",").append(it == cells.end() ? "" : it->second);
    }
    out.rows += "\n";
  }
  return out;
}

}  // namespace dctsync::optimize::sweep

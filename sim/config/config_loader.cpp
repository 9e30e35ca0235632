#include "sim/config/config_loader.hpp"

#include "sim/control/transport_gains.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace dctsync::config {

Json ParseJsonText(const std::string& text, const std::string& source) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    // nlohmann reports the byte offset; convert it to line and column for the user.
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') ++line, column = 1;
      else ++column;
    }
    std::string what = e.what();
    const auto colon = what.rfind(": ");
    throw InputError(source + ":" + std::to_string(line) + ":" + std::to_string(column) +
                     ": malformed JSON: " + (colon == std::string::npos ? what : what.substr(colon + 2)));
  } catch (const Json::out_of_range& e) {
    throw InputError(source + ": a number is out of range (not finite): " + e.what());
  }
}

Json ReadJsonFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file (does it exist and is it readable?)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return ParseJsonText(buffer.str(), path);
}

void ApplyPatch(const Json& patch, const std::string& source, ResolvedConfig& resolved) {
  ReadJson(patch, resolved.config, "", source, resolved.sources);
}

std::vector<FieldStep> SplitPath(const std::string& path, const std::string& source) {
  std::vector<FieldStep> steps;
  std::stringstream stream(path);
  std::string part;
  while (std::getline(stream, part, '.')) {
    FieldStep step;
    const auto bracket = part.find('[');
    step.key = part.substr(0, bracket);
    if (bracket != std::string::npos) {
      const auto close = part.find(']', bracket);
      const std::string digits = part.substr(bracket + 1, close == std::string::npos ? 0 : close - bracket - 1);
      if (close != part.size() - 1 || digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
        throw InputError(source + ": '" + path + "': malformed index in '" + part + "'; expected key[N]");
      step.index = std::stoul(digits);
    }
    if (step.key.empty()) throw InputError(source + ": '" + path + "': empty key in the path");
    steps.push_back(step);
  }
  if (steps.empty()) throw InputError(source + ": empty path; expected PATH=VALUE");
  return steps;
}

void ApplySet(const std::string& assignment, ResolvedConfig& resolved) {
  const std::string source = "--set " + assignment;
  const auto equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0)
    throw InputError(source + ": expected PATH=VALUE, e.g. plant.hydraulics.delay_s=0.008");
  const std::string path = assignment.substr(0, equals);
  const std::string text = assignment.substr(equals + 1);
  Json value;
  try {
    value = Json::parse(text);
  } catch (const Json::parse_error&) {
    value = text;  // not JSON: a plain string such as a scenario name
  } catch (const Json::out_of_range&) {
    throw InputError(source + ": " + path + " = " + text + "; must be a finite number");
  }
  // The patch names only the assigned leaf; a list element patches a copy of its whole list,
  // because list elements are read onto defaults.
  const Json current = WriteJson(resolved.config);
  const auto steps = SplitPath(path, source);
  Json patch = Json::object();
  Json* cursor = &patch;
  const Json* here = &current;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const FieldStep& step = steps[i];
    here = (here && here->is_object() && here->contains(step.key)) ? &(*here)[step.key] : nullptr;
    const bool last = i + 1 == steps.size();
    if (!step.index || !here) {  // an unknown key is left in the patch for the reader to report
      if (last || !here) { (*cursor)[step.key] = value; break; }
      cursor = &((*cursor)[step.key] = Json::object());
      continue;
    }
    Json list = *here;
    Json* target = &list;
    for (std::size_t j = i; j < steps.size(); ++j) {
      if (j > i) {
        if (!target->is_object()) throw InputError(source + ": " + path + ": '" + steps[j].key + "' is not inside an object");
        target = &(*target)[steps[j].key];
      }
      if (!steps[j].index) continue;
      if (!target->is_array())
        throw InputError(source + ": " + path + ": '" + steps[j].key + "' is not a list; remove the [index]");
      if (*steps[j].index >= target->size())
        throw InputError(source + ": " + path + ": index " + std::to_string(*steps[j].index) + " is out of range; '" +
                         steps[j].key + "' has " + std::to_string(target->size()) + " elements");
      target = &(*target)[*steps[j].index];
    }
    *target = value;
    (*cursor)[step.key] = std::move(list);
    break;
  }
  ApplyPatch(patch, source, resolved);
}

ResolvedConfig ResolveConfig(const ConfigRequest& request,
                             const std::function<std::optional<Json>(const std::string&)>& scenario_patch) {
  ResolvedConfig resolved;
  if (request.scenario_name) {
    const auto patch = scenario_patch(*request.scenario_name);
    if (!patch) throw InputError("--scenario " + *request.scenario_name + ": unknown scenario (see `dctsync scenarios`)");
    ApplyPatch(*patch, "scenario '" + *request.scenario_name + "'", resolved);
  }
  if (request.config_file) ApplyPatch(ReadJsonFile(*request.config_file), *request.config_file, resolved);
  if (request.config_document) ApplyPatch(*request.config_document, "config", resolved);
  for (const auto& assignment : request.sets) ApplySet(assignment, resolved);
  Validate(resolved.config, "", resolved.sources);
  ResolveDerivedFields(resolved);
  return resolved;
}

void ResolveDerivedFields(ResolvedConfig& resolved) {
  auto& controller = resolved.config.controller;
  const sim::ControllerParams derived = sim::WithDerivedTransportGains(controller, resolved.config.plant);
  // A given gain that disagrees with the derived one is a contradiction; an equal one (a
  // re-run from a result file's own "config") is fine.
  const std::pair<const char*, std::pair<const sim::StatePid*, const sim::StatePid*>> states[] = {
      {"before_sync", {&controller.transport.before_sync, &derived.transport.before_sync}},
      {"after_sync", {&controller.transport.after_sync, &derived.transport.after_sync}},
      {"engaging", {&controller.transport.engaging, &derived.transport.engaging}},
      {"disengaging", {&controller.transport.disengaging, &derived.transport.disengaging}}};
  for (const auto& [name, pair] : states) {
    const auto& [given, computed] = pair;
    const std::pair<const char*, std::pair<double, double>> gains[] = {
        {"K_N_per_m", {given->K_N_per_m, computed->K_N_per_m}},
        {"Ki_per_s", {given->Ki_per_s, computed->Ki_per_s}},
        {"Kd_s", {given->Kd_s, computed->Kd_s}}};
    for (const auto& [field, values] : gains) {
      const std::string path = std::string("controller.transport.") + name + "." + field;
      const bool given_by_user = resolved.sources.count(path) > 0;
      const bool differs = std::abs(values.first - values.second) > 1e-9 * std::abs(values.second);
      if (controller.transport.derive_from_model && given_by_user && differs)
        throw InputError(SourceOf(resolved.sources, path) + ": " + path + " = " + FormatNumber(values.first) +
                         " contradicts controller.transport.derive_from_model = true (derived: " +
                         FormatNumber(values.second) + "); set derive_from_model to false to give the gains");
    }
  }
  controller = derived;
}

}  // namespace dctsync::config

#include "sim/config/config_loader.hpp"

#include "sim/config/input_limits.hpp"
#include "sim/control/transport_gains.hpp"

#include <cmath>
#include <iterator>
#include <sstream>
#include <unordered_map>

namespace dctsync::config {

namespace {

/// Text that is not JSON syntax (as opposed to JSON the strict reader refuses).
class MalformedJson : public InputError {
 public:
  using InputError::InputError;
};

/// A character pointer that records how far the JSON lexer has read, so that SAX events know their line.
struct TrackedChar {
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  const char* at;
  const char** furthest;

  reference operator*() const { return *at; }
  TrackedChar& operator++() {
    *furthest = ++at;
    return *this;
  }
  TrackedChar operator++(int) {
    TrackedChar before = *this;
    ++*this;
    return before;
  }
  bool operator==(const TrackedChar& other) const { return at == other.at; }
};

/// Returns "line:column" of byte `offset` of `text` (both from 1).
std::string LineColumn(const std::string& text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') ++line, column = 1;
    else ++column;
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

/// Builds the document from nlohmann's SAX events, refusing a key given twice in one object and
/// nesting deeper than kMaxJsonDepth before either can cost memory or stack.
class StrictJsonBuilder {
 public:
  StrictJsonBuilder(const std::string& text, const std::string& source, const char** furthest)
      : text_(text), source_(source), furthest_(furthest) {}

  bool null() { return Put(nullptr); }
  bool boolean(bool b) { return Put(b); }
  bool number_integer(Json::number_integer_t n) { return Put(n); }
  bool number_unsigned(Json::number_unsigned_t n) { return Put(n); }
  bool number_float(Json::number_float_t x, const std::string&) { return Put(x); }
  bool string(std::string& s) { return Put(std::move(s)); }
  bool binary(Json::binary_t& b) { return Put(std::move(b)); }
  bool start_object(std::size_t) { return Open(Json::object()); }
  bool start_array(std::size_t) { return Open(Json::array()); }
  bool end_object() { return Close(); }
  bool end_array() { return Close(); }
  bool key(std::string& name) {
    Level& level = open_.back();
    const std::size_t line = CurrentLine();
    const auto [it, inserted] = level.key_lines.emplace(name, line);
    if (!inserted)
      throw InputError(source_ + ":" + std::to_string(line) + ": " + JoinPath(level.path, name) + ": key '" + name +
                       "' given twice in one object (lines " + std::to_string(it->second) + " and " +
                       std::to_string(line) + "); which one is meant is ambiguous, keep one");
    key_ = std::move(name);
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) {
    const std::string where = source_ + ":" + LineColumn(text_, position == 0 ? 0 : position - 1);
    std::string what = e.what();
    const auto colon = what.rfind(": ");
    if (dynamic_cast<const Json::out_of_range*>(&e))
      throw InputError(where + ": a number is out of range; must be a finite number (" + what + ")");
    throw MalformedJson(where + ": malformed JSON: " + (colon == std::string::npos ? what : what.substr(colon + 2)));
  }

  Json Take() { return std::move(root_); }

 private:
  /// One open object or array: where it is, and for an object the line of each key.
  struct Level {
    Json* value;
    std::string path;
    std::unordered_map<std::string, std::size_t> key_lines;
  };

  template <class V>
  bool Put(V&& v) {
    Place(Json(std::forward<V>(v)));
    return true;
  }
  // Appends to the open container without a key search (ordered_json's own insert is linear).
  Json& Place(Json value) {
    if (open_.empty()) return root_ = std::move(value);
    Json& parent = *open_.back().value;
    if (parent.is_array()) {
      auto& array = parent.get_ref<Json::array_t&>();
      array.push_back(std::move(value));
      return array.back();
    }
    auto& object = parent.get_ref<Json::object_t&>();
    object.Container::emplace_back(key_, std::move(value));
    return object.Container::back().second;
  }
  bool Open(Json empty) {
    if (open_.size() >= kMaxJsonDepth)
      throw InputError(source_ + ":" + std::to_string(CurrentLine()) + ": JSON nested deeper than " +
                       std::to_string(kMaxJsonDepth) + " levels (the limit on JSON nesting depth)");
    std::string path;
    if (!open_.empty()) {
      const Level& parent = open_.back();
      path = parent.value->is_array() ? parent.path + "[" + std::to_string(parent.value->size()) + "]"
                                      : JoinPath(parent.path, key_);
    }
    Json& placed = Place(std::move(empty));
    open_.push_back({&placed, std::move(path), {}});
    return true;
  }
  bool Close() {
    open_.pop_back();
    return true;
  }
  std::size_t CurrentLine() {
    const std::size_t upto = static_cast<std::size_t>(*furthest_ - text_.data());
    for (; counted_ < upto; ++counted_) line_ += text_[counted_] == '\n';
    return line_;
  }

  const std::string& text_;
  const std::string& source_;
  const char** furthest_;
  Json root_;
  std::vector<Level> open_;
  std::string key_;
  std::size_t counted_ = 0;
  std::size_t line_ = 1;
};

}  // namespace

Json ParseJsonText(const std::string& text, const std::string& source) {
  const char* furthest = text.data();
  StrictJsonBuilder builder(text, source, &furthest);
  Json::sax_parse(TrackedChar{text.data(), &furthest}, TrackedChar{text.data() + text.size(), &furthest}, &builder);
  return builder.Take();
}

Json ReadJsonFile(const std::string& path) { return ParseJsonText(ReadInputFile(path), path); }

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
  // Not JSON syntax: a plain string such as a scenario name. JSON with an overflowing number, a
  // key given twice or nesting too deep is an error.
  Json value;
  try {
    value = ParseJsonText(text, source);
  } catch (const MalformedJson&) {
    value = text;
    try {
      (void)value.dump();  // every string of a configuration is UTF-8 (a JSON file's are checked by the parser)
    } catch (const Json::type_error& e) {
      const std::string what = e.what();
      throw InputError(source.substr(0, source.find('=') + 1) + "...: the value is neither JSON nor UTF-8 text (" +
                       what.substr(what.rfind("] ") + 2) + "); a plain string value must be UTF-8");
    }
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
  if (request.config_file) {
    const std::string& name = *request.config_file;
    ApplyPatch(request.config_text ? ParseJsonText(*request.config_text, name) : ReadJsonFile(name), name, resolved);
  }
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
      if (controller.transport.derive_from_model && !std::isfinite(values.second))
        throw InputError(path + ": the gain derived from the nominal plant is " + FormatNumber(values.second) +
                         ", not finite; the plant is outside what the derivation can use (e.g. a friction near the "
                         "largest double), or set controller.transport.derive_from_model to false and give the gains");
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

#pragma once
// One field list per configuration struct drives JSON load, JSON dump and validation.
//
// A configuration struct S declares its fields once:
//   template <class Self, class V> static void Fields(Self& s, V& v) {
//     v.Number("mass_kg", s.mass_kg, Rule::Positive(), "kg");
//     v.Group("fork", s.fork);
//   }
// and may add cross-field rules with `void Check(Checker& c) const`.
// ReadJson, WriteJson and Validate below are the only visitors; a field cannot be loaded
// without being dumped and validated.

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/config/format.hpp"
#include "sim/config/input_error.hpp"
#include "sim/config/rule.hpp"

namespace dctsync::config {

using Json = nlohmann::ordered_json;

/// Names of an enumeration's values as they appear in JSON.
template <class E>
using Choices = std::vector<std::pair<const char*, E>>;

/// Where each leaf value came from ("built-in default", a file name, "--set"), by field path.
using SourceMap = std::map<std::string, std::string>;

/// Joins a parent path and a field name ("plant" + "fork" -> "plant.fork").
inline std::string JoinPath(const std::string& parent, const std::string& name) {
  return parent.empty() ? name : parent + "." + name;
}

/// Returns the source recorded for `path`, or "built-in default".
inline std::string SourceOf(const SourceMap& sources, const std::string& path) {
  auto it = sources.find(path);
  return it == sources.end() ? "built-in default" : it->second;
}

/// Returns the JSON type name used in messages ("number", "string", ...).
inline std::string JsonTypeName(const Json& j) {
  if (j.is_number()) return "number";
  return j.type_name();
}

/// Cross-field rule checker handed to a struct's Check(); throws InputError on the first failure.
class Checker {
 public:
  Checker(std::string path, const SourceMap& sources) : path_(std::move(path)), sources_(sources) {}

  /// Throws unless `ok`: "<source>: <path>.<field> = <value> <unit>; <rule>".
  void Require(bool ok, const char* field, double value, const char* unit, const std::string& rule) const {
    if (ok) return;
    const std::string path = JoinPath(path_, field);
    std::string text = FormatNumber(value);
    if (unit && *unit) text += std::string(" ") + unit;
    throw InputError(SourceOf(sources_, path) + ": " + path + " = " + text + "; " + rule,
                     {path, FormatNumber(value), unit ? unit : "", rule});
  }
  /// Throws unless `ok`, for rules on a field that is not a single number.
  void RequireThat(bool ok, const char* field, const std::string& rule) const {
    if (ok) return;
    const std::string path = JoinPath(path_, field);
    throw InputError(SourceOf(sources_, path) + ": " + path + ": " + rule, {path, "", "", rule});
  }
  const std::string& path() const { return path_; }
  /// Returns where each leaf value came from, for rules that check other structs.
  const SourceMap& sources() const { return sources_; }

 private:
  std::string path_;
  const SourceMap& sources_;
};

template <class S>
concept HasCheck = requires(const S& s, Checker& c) { s.Check(c); };

template <class S>
void ReadJson(const Json& j, S& s, const std::string& path, const std::string& source, SourceMap& sources);
template <class S>
Json WriteJson(const S& s);
template <class S>
void Validate(const S& s, const std::string& path, const SourceMap& sources);

/// Visitor that overwrites the fields present in a JSON object and rejects unknown keys.
class JsonReader {
 public:
  JsonReader(const Json& object, std::string path, std::string source, SourceMap& sources)
      : object_(object), path_(std::move(path)), source_(std::move(source)), sources_(sources) {}

  void Number(const char* name, double& x, const Rule& = {}, const char* unit = "") {
    if (const Json* j = Take(name)) {
      if (!j->is_number()) Fail(name, "expected a number" + Unit(unit), *j);
      x = j->get<double>();
    }
  }
  void Number(const char* name, std::optional<double>& x, const Rule& = {}, const char* unit = "") {
    if (const Json* j = Take(name)) {
      if (j->is_null()) { x.reset(); return; }
      if (!j->is_number()) Fail(name, "expected a number" + Unit(unit) + " or null", *j);
      x = j->get<double>();
    }
  }
  template <class I>
    requires std::is_integral_v<I>
  void Integer(const char* name, I& x, const Rule& = {}, const char* unit = "") {
    if (const Json* j = Take(name)) {
      if (!j->is_number_integer()) Fail(name, "expected an integer" + Unit(unit), *j);
      if (std::is_unsigned_v<I> && !j->is_number_unsigned() && j->get<std::int64_t>() < 0)
        Fail(name, "expected a non-negative integer", *j);
      const bool fits = j->is_number_unsigned() ? std::in_range<I>(j->get<std::uint64_t>())
                                                : std::in_range<I>(j->get<std::int64_t>());
      if (!fits)
        Fail(name, "expected an integer between " + std::to_string(std::numeric_limits<I>::min()) + " and " +
                       std::to_string(std::numeric_limits<I>::max()),
             *j);
      x = j->get<I>();
    }
  }
  void Flag(const char* name, bool& x) {
    if (const Json* j = Take(name)) {
      if (!j->is_boolean()) Fail(name, "expected true or false", *j);
      x = j->get<bool>();
    }
  }
  void Text(const char* name, std::string& x) {
    if (const Json* j = Take(name)) {
      if (!j->is_string()) Fail(name, "expected a string", *j);
      x = j->get<std::string>();
    }
  }
  template <class E>
  void Choice(const char* name, E& x, const Choices<E>& choices) {
    if (const Json* j = Take(name)) {
      std::vector<std::string> names;
      for (const auto& [text, value] : choices) names.emplace_back(text);
      if (!j->is_string()) Fail(name, "expected one of " + List(names), *j);
      const std::string given = j->get<std::string>();
      for (const auto& [text, value] : choices)
        if (given == text) { x = value; return; }
      Fail(name, "unknown value '" + given + "'; expected one of " + List(names) + DidYouMean(given, names), *j);
    }
  }
  template <class E>
  void Choice(const char* name, std::optional<E>& x, const Choices<E>& choices) {
    if (const Json* j = Take(name)) {
      if (j->is_null()) { x.reset(); return; }
      // The same rule as a plain choice, read from a one-key object.
      const Json single = {{name, *j}};
      JsonReader one(single, path_, source_, sources_);
      E value = choices.front().second;
      one.Choice(name, value, choices);
      x = value;
    }
  }
  void Numbers(const char* name, std::vector<double>& x, const Rule& = {}, const char* unit = "") {
    if (const Json* j = Take(name)) {
      if (!j->is_array()) Fail(name, "expected an array of numbers" + Unit(unit), *j);
      std::vector<double> values;
      for (std::size_t i = 0; i < j->size(); ++i) {
        if (!(*j)[i].is_number())
          Fail(name, "element [" + std::to_string(i) + "]: expected a number", (*j)[i]);
        values.push_back((*j)[i].get<double>());
      }
      x = std::move(values);
    }
  }
  void Strings(const char* name, std::vector<std::string>& x) {
    if (const Json* j = Take(name)) {
      if (!j->is_array()) Fail(name, "expected an array of strings", *j);
      std::vector<std::string> values;
      for (std::size_t i = 0; i < j->size(); ++i) {
        if (!(*j)[i].is_string()) Fail(name, "element [" + std::to_string(i) + "]: expected a string", (*j)[i]);
        values.push_back((*j)[i].get<std::string>());
      }
      x = std::move(values);
    }
  }
  template <class S>
  void Group(const char* name, S& sub) {
    if (const Json* j = Take(name)) ReadJson(*j, sub, JoinPath(path_, name), source_, sources_);
  }
  template <class S>
  void Optional(const char* name, std::optional<S>& sub) {
    if (const Json* j = Take(name)) {
      if (j->is_null()) { sub.reset(); return; }
      if (!sub) sub.emplace();
      ReadJson(*j, *sub, JoinPath(path_, name), source_, sources_);
    }
  }
  template <class S>
  void List(const char* name, std::vector<S>& items) {
    if (const Json* j = Take(name)) {
      if (!j->is_array()) Fail(name, "expected an array of objects", *j);
      std::vector<S> loaded(j->size());
      for (std::size_t i = 0; i < j->size(); ++i)
        ReadJson((*j)[i], loaded[i], JoinPath(path_, name) + "[" + std::to_string(i) + "]", source_, sources_);
      items = std::move(loaded);
    }
  }

  /// Throws for the first key of the object that no field consumed.
  void RejectUnknownKeys() const {
    for (const auto& [key, value] : object_.items()) {
      bool known = false;
      for (const auto& name : names_) known = known || name == key;
      if (!known)
        throw InputError(source_ + ": " + JoinPath(path_, key) + ": unknown key" + DidYouMean(key, names_),
                         {JoinPath(path_, key), "", "", "unknown key" + DidYouMean(key, names_)});
    }
  }

 private:
  const Json* Take(const char* name) {
    names_.emplace_back(name);
    auto it = object_.find(name);
    if (it == object_.end()) return nullptr;
    MarkSource(JoinPath(path_, name), *it);
    return &*it;
  }
  // A list's elements are attributed one by one up to kMaxAttributedElements: every list
  // field's length limit is below it, so a longer list is refused (naming the list), and a
  // hostile 10⁷-element list costs no 10⁷ map entries first.
  static constexpr std::size_t kMaxAttributedElements = 1000000;
  void MarkSource(const std::string& path, const Json& j) {
    sources_[path] = source_;
    if (j.is_array() && j.size() <= kMaxAttributedElements)
      for (std::size_t i = 0; i < j.size(); ++i) sources_[path + "[" + std::to_string(i) + "]"] = source_;
  }
  [[noreturn]] void Fail(const char* name, const std::string& rule, const Json& got) const {
    throw InputError(source_ + ": " + JoinPath(path_, name) + " = " + got.dump() + " (" + JsonTypeName(got) +
                     "); " + rule, {JoinPath(path_, name), got.dump(), "", rule});
  }
  static std::string Unit(const char* unit) { return unit && *unit ? std::string(" in ") + unit : ""; }
  static std::string List(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
    return out;
  }

  const Json& object_;
  std::string path_;
  std::string source_;
  SourceMap& sources_;
  std::vector<std::string> names_;
};

/// Visitor that writes every field to a JSON object, in declaration order.
class JsonWriter {
 public:
  void Number(const char* name, const double& x, const Rule& = {}, const char* = "") { out_[name] = x; }
  void Number(const char* name, const std::optional<double>& x, const Rule& = {}, const char* = "") {
    out_[name] = x ? Json(*x) : Json(nullptr);
  }
  template <class I>
  void Integer(const char* name, const I& x, const Rule& = {}, const char* = "") { out_[name] = x; }
  void Flag(const char* name, const bool& x) { out_[name] = x; }
  void Text(const char* name, const std::string& x) { out_[name] = x; }
  template <class E>
  void Choice(const char* name, const E& x, const Choices<E>& choices) {
    for (const auto& [text, value] : choices)
      if (value == x) out_[name] = text;
  }
  template <class E>
  void Choice(const char* name, const std::optional<E>& x, const Choices<E>& choices) {
    if (x) Choice(name, *x, choices);
    else out_[name] = nullptr;
  }
  void Numbers(const char* name, const std::vector<double>& x, const Rule& = {}, const char* = "") { out_[name] = x; }
  void Strings(const char* name, const std::vector<std::string>& x) { out_[name] = x; }
  template <class S>
  void Group(const char* name, const S& sub) { out_[name] = WriteJson(sub); }
  template <class S>
  void Optional(const char* name, const std::optional<S>& sub) { out_[name] = sub ? WriteJson(*sub) : Json(nullptr); }
  template <class S>
  void List(const char* name, const std::vector<S>& items) {
    Json array = Json::array();
    for (const auto& item : items) array.push_back(WriteJson(item));
    out_[name] = std::move(array);
  }
  Json Take() { return std::move(out_); }

 private:
  Json out_ = Json::object();
};

/// Visitor that checks every numeric field against its rule, then each struct's Check().
class Validator {
 public:
  Validator(std::string path, const SourceMap& sources) : path_(std::move(path)), sources_(sources) {}

  void Number(const char* name, const double& x, const Rule& rule = {}, const char* unit = "") {
    if (!rule.Admits(x)) Fail(JoinPath(path_, name), x, rule, unit);
  }
  void Number(const char* name, const std::optional<double>& x, const Rule& rule = {}, const char* unit = "") {
    if (x && !rule.Admits(*x)) Fail(JoinPath(path_, name), *x, rule, unit);
  }
  template <class I>
  void Integer(const char* name, const I& x, const Rule& rule = {}, const char* unit = "") {
    if (!rule.Admits(static_cast<double>(x))) Fail(JoinPath(path_, name), static_cast<double>(x), rule, unit);
  }
  void Flag(const char*, const bool&) {}
  void Text(const char*, const std::string&) {}
  template <class E>
  void Choice(const char*, const E&, const Choices<E>&) {}
  template <class E>
  void Choice(const char*, const std::optional<E>&, const Choices<E>&) {}
  void Numbers(const char* name, const std::vector<double>& x, const Rule& rule = {}, const char* unit = "") {
    if (x.size() > rule.max_count)
      throw InputError(SourceOf(sources_, JoinPath(path_, name)) + ": " + JoinPath(path_, name) + " has " +
                       std::to_string(x.size()) + " elements; must have at most " + std::to_string(rule.max_count) +
                       " (the limit on its length)");
    for (std::size_t i = 0; i < x.size(); ++i)
      if (!rule.Admits(x[i])) Fail(JoinPath(path_, name) + "[" + std::to_string(i) + "]", x[i], rule, unit);
  }
  void Strings(const char*, const std::vector<std::string>&) {}
  template <class S>
  void Group(const char* name, const S& sub) { Validate(sub, JoinPath(path_, name), sources_); }
  template <class S>
  void Optional(const char* name, const std::optional<S>& sub) {
    if (sub) Validate(*sub, JoinPath(path_, name), sources_);
  }
  template <class S>
  void List(const char* name, const std::vector<S>& items) {
    for (std::size_t i = 0; i < items.size(); ++i)
      Validate(items[i], JoinPath(path_, name) + "[" + std::to_string(i) + "]", sources_);
  }

 private:
  // The path is joined only for a value its rule rejects: validation runs once per tuning evaluation.
  [[noreturn]] void Fail(const std::string& path, double value, const Rule& rule, const char* unit) const {
    std::string text = FormatNumber(value);
    if (unit && *unit) text += std::string(" ") + unit;
    throw InputError(SourceOf(sources_, path) + ": " + path + " = " + text + "; " + rule.Describe(),
                     {path, FormatNumber(value), unit ? unit : "", rule.Describe()});
  }
  std::string path_;
  const SourceMap& sources_;
};

/// One step of a field path: "gear_requests[1]" is the key "gear_requests" and the index 1.
struct FieldStep {
  std::string key;
  std::optional<std::size_t> index;
};

/// Visitor that sets the numeric leaf at a path of steps to a value, as the same value read from
/// JSON would (an integer field takes the value rounded to the nearest integer); `found` tells
/// whether the path named a numeric leaf.
class NumberSetter {
 public:
  NumberSetter(const std::vector<FieldStep>& steps, std::size_t depth, double value, const std::string& message_path)
      : steps_(steps), depth_(depth), value_(value), message_path_(message_path) {}

  void Number(const char* name, double& x, const Rule& = {}, const char* = "") {
    if (AtLeaf(name)) Set(x, value_);
  }
  void Number(const char* name, std::optional<double>& x, const Rule& = {}, const char* = "") {
    if (AtLeaf(name)) Set(x, value_);
  }
  template <class I>
    requires std::is_integral_v<I>
  void Integer(const char* name, I& x, const Rule& = {}, const char* = "") {
    if (!AtLeaf(name)) return;
    const long long rounded = std::llround(value_);
    if (std::is_unsigned_v<I> && rounded < 0)
      throw InputError("design vector: " + message_path_ + " = " + std::to_string(rounded) +
                       " (number); expected a non-negative integer");
    Set(x, static_cast<I>(rounded));
  }
  void Flag(const char*, bool&) {}
  void Text(const char*, std::string&) {}
  template <class E>
  void Choice(const char*, E&, const Choices<E>&) {}
  template <class E>
  void Choice(const char*, std::optional<E>&, const Choices<E>&) {}
  void Numbers(const char* name, std::vector<double>& x, const Rule& = {}, const char* = "") {
    const FieldStep& step = steps_[depth_];
    if (depth_ + 1 == steps_.size() && step.key == name && step.index && *step.index < x.size()) Set(x[*step.index], value_);
  }
  void Strings(const char*, std::vector<std::string>&) {}
  template <class S>
  void Group(const char* name, S& sub) {
    if (Inner(name) && !steps_[depth_].index) Descend(sub);
  }
  template <class S>
  void Optional(const char* name, std::optional<S>& sub) {
    if (Inner(name) && !steps_[depth_].index && sub) Descend(*sub);
  }
  template <class S>
  void List(const char* name, std::vector<S>& items) {
    const auto& index = steps_[depth_].index;
    if (Inner(name) && index && *index < items.size()) Descend(items[*index]);
  }
  bool found() const { return found_; }

 private:
  bool AtLeaf(const char* name) const {
    return depth_ + 1 == steps_.size() && steps_[depth_].key == name && !steps_[depth_].index;
  }
  bool Inner(const char* name) const { return depth_ + 1 < steps_.size() && steps_[depth_].key == name; }
  template <class T, class U>
  void Set(T& x, U value) {
    x = value;
    found_ = true;
  }
  template <class S>
  void Descend(S& sub) {
    NumberSetter inner(steps_, depth_ + 1, value_, message_path_);
    S::Fields(sub, inner);
    found_ = inner.found_;
  }

  const std::vector<FieldStep>& steps_;
  std::size_t depth_;
  double value_;
  const std::string& message_path_;
  bool found_ = false;
};

/// Sets the numeric leaf of `s` at `steps` to `value` (see NumberSetter); returns false when the
/// steps name no numeric leaf of `s`. `message_path` names the leaf in an error.
template <class S>
bool SetNumber(S& s, const std::vector<FieldStep>& steps, double value, const std::string& message_path) {
  if (steps.empty()) return false;
  NumberSetter setter(steps, 0, value, message_path);
  S::Fields(s, setter);
  return setter.found();
}

/// Overwrites the fields of `s` named in JSON object `j`; throws InputError on unknown keys or wrong types.
template <class S>
void ReadJson(const Json& j, S& s, const std::string& path, const std::string& source, SourceMap& sources) {
  if (!j.is_object())
    throw InputError(source + ": " + (path.empty() ? "<top level>" : path) + " = " + j.dump() + " (" +
                     JsonTypeName(j) + "); expected an object");
  JsonReader reader(j, path, source, sources);
  S::Fields(s, reader);
  reader.RejectUnknownKeys();
}

/// Returns every field of `s` as a JSON object.
template <class S>
Json WriteJson(const S& s) {
  JsonWriter writer;
  S::Fields(s, writer);
  return writer.Take();
}

/// Checks every field rule and cross-field rule of `s`; throws InputError naming the first violation.
template <class S>
void Validate(const S& s, const std::string& path, const SourceMap& sources) {
  Validator validator(path, sources);
  S::Fields(s, validator);
  if constexpr (HasCheck<S>) {
    Checker checker(path, sources);
    s.Check(checker);
  }
}

}  // namespace dctsync::config

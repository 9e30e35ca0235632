#include "fuzz/mutation_support.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include "sim/config/config_loader.hpp"

namespace dctsync::fuzz {
namespace {

void CollectLeaves(const config::Json& j, const std::string& path, std::vector<std::string>& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) CollectLeaves(value, path.empty() ? key : path + "." + key, out);
  } else if (j.is_array() && !j.empty() && j.front().is_object()) {
    for (std::size_t i = 0; i < j.size(); ++i) CollectLeaves(j[i], path + "[" + std::to_string(i) + "]", out);
  } else {
    out.push_back(path);
  }
}

}  // namespace

const config::Json& BaselineJson() {
  static const config::Json baseline = config::WriteJson(config::Config{});
  return baseline;
}

const std::vector<std::string>& BaselineLeafPaths() {
  static const std::vector<std::string> paths = [] {
    std::vector<std::string> out;
    CollectLeaves(BaselineJson(), "", out);
    return out;
  }();
  return paths;
}

config::Json BaselineAt(const std::string& path) {
  std::vector<config::FieldStep> steps;
  try {
    steps = config::SplitPath(path, "mutator");
  } catch (const config::InputError&) {
    return nullptr;
  }
  const config::Json* at = &BaselineJson();
  for (const auto& step : steps) {
    if (!at->is_object() || !at->contains(step.key)) return nullptr;
    at = &(*at)[step.key];
    if (step.index) {
      if (!at->is_array() || *step.index >= at->size()) return nullptr;
      at = &(*at)[*step.index];
    }
  }
  return *at;
}

config::Json EdgeValue(std::minstd_rand& random, const config::Json& near) {
  const double x = near.is_number() ? near.get<double>() : 1.0;
  switch (random() % 16) {
    case 0: return 0;
    case 1: return -1;
    case 2: return 1;
    case 3: return std::numeric_limits<int>::max();
    case 4: return std::numeric_limits<std::int64_t>::min();
    case 5: return std::numeric_limits<double>::max();
    case 6: return std::numeric_limits<double>::denorm_min();
    case 7: return std::pow(10.0, static_cast<int>(random() % 40) - 20);
    case 8: return -x;
    case 9: return x * 1e6;
    case 10: return x * 1e-6;
    case 11: return x * (1.0 + 1e-9);
    case 12: return "";
    case 13: return config::Json::array({x, x});
    case 14: return nullptr;
    default: return std::nextafter(x, 0.0);
  }
}

}  // namespace dctsync::fuzz

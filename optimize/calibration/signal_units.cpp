#include "optimize/calibration/signal_units.hpp"

#include <cmath>
#include <utility>
#include <vector>

namespace dctsync::optimize::calibration {

namespace {

struct NamedUnit {
  const char* name;
  UnitConversion conversion;
};

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The units of the dimension `signal`'s suffix names; the SI unit first.
std::vector<NamedUnit> UnitsOf(const std::string& signal) {
  if (EndsWith(signal, "_rad_per_s"))
    return {{"rad/s", {1.0, 0.0}}, {"rpm", {2.0 * M_PI / 60.0, 0.0}}, {"deg/s", {M_PI / 180.0, 0.0}}};
  if (EndsWith(signal, "_Pa"))
    return {{"Pa", {1.0, 0.0}}, {"kPa", {1.0e3, 0.0}}, {"MPa", {1.0e6, 0.0}}, {"bar", {1.0e5, 0.0}}};
  if (EndsWith(signal, "_m")) return {{"m", {1.0, 0.0}}, {"mm", {1.0e-3, 0.0}}, {"um", {1.0e-6, 0.0}}};
  if (EndsWith(signal, "_s")) return {{"s", {1.0, 0.0}}, {"ms", {1.0e-3, 0.0}}, {"us", {1.0e-6, 0.0}}};
  if (EndsWith(signal, "_C")) return {{"degC", {1.0, 0.0}}, {"K", {1.0, -273.15}}, {"degF", {5.0 / 9.0, -160.0 / 9.0}}};
  return {};
}

}  // namespace

std::optional<UnitConversion> ParseUnit(const std::string& signal, const std::string& unit) {
  const auto units = UnitsOf(signal);
  if (unit.empty()) return units.empty() ? std::nullopt : std::optional<UnitConversion>(UnitConversion{});
  for (const auto& u : units)
    if (unit == u.name) return u.conversion;
  return std::nullopt;
}

std::string AcceptedUnits(const std::string& signal) {
  std::string out;
  for (const auto& u : UnitsOf(signal)) out += (out.empty() ? "" : ", ") + std::string(u.name);
  return out;
}

}  // namespace dctsync::optimize::calibration

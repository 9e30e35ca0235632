#pragma once
// Units a log column may be written in, converted to the SI unit its signal's name carries.

#include <optional>
#include <string>

namespace dctsync::optimize::calibration {

/// An affine conversion to SI: si = factor·value + offset.
struct UnitConversion {
  double factor = 1.0;
  double offset = 0.0;
};

/// Returns the conversion of `unit` for `signal` (by its SI suffix: _s, _Pa, _m, _rad_per_s,
/// _C), e.g. "mm" for a _m signal; empty = SI; nullopt when the unit does not parse for it.
std::optional<UnitConversion> ParseUnit(const std::string& signal, const std::string& unit);

/// Returns the units ParseUnit accepts for `signal`, for messages ("m, mm, um").
std::string AcceptedUnits(const std::string& signal);

}  // namespace dctsync::optimize::calibration

#include "optimize/solver/summary.hpp"

#include "sim/config/format.hpp"

namespace dctsync::optimize {

using config::FormatNumber;

std::string Summary::BriefReport() const {
  std::string out = algorithm + ": " + std::string(ToString(status)) + " (" + message + ")";
  out += ", f = " + FormatNumber(objective);
  out += feasible ? ", feasible" : ", infeasible (max violation " + FormatNumber(max_violation) + ")";
  out += ", " + std::to_string(evaluations) + " evaluations";
  if (failed_evaluations > 0) out += " (" + std::to_string(failed_evaluations) + " failed)";
  out += ", " + FormatNumber(wall_s, 3) + " s";
  return out;
}

}  // namespace dctsync::optimize

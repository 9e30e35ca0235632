#include "optimize/solver/problem.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/config/format.hpp"

namespace dctsync::optimize {

using config::FormatNumber;

std::string VariableField(const Problem& problem, const std::string& field, int i) {
  std::string out = field + "[" + std::to_string(i) + "]";
  if (i >= 0 && i < static_cast<int>(problem.variable_names.size()))
    out += " (" + problem.variable_names[static_cast<std::size_t>(i)] + ")";
  return out;
}

namespace {

[[noreturn]] void Fail(const std::string& message) { throw std::invalid_argument(message); }

void CheckSize(const std::string& field, std::size_t size, std::size_t n, bool may_be_empty) {
  if ((may_be_empty && size == 0) || size == n) return;
  Fail(field + " has " + std::to_string(size) + " entries; must have " + std::to_string(n) +
       (may_be_empty ? " (problem.start.size()) or be empty" : " (problem.start.size())"));
}

}  // namespace

void ValidateProblem(const Problem& p) {
  const std::size_t n = p.start.size();
  if (n == 0) Fail("problem.start is empty; must have at least one variable");
  CheckSize("problem.lower", p.lower.size(), n, false);
  CheckSize("problem.upper", p.upper.size(), n, false);
  CheckSize("problem.scale", p.scale.size(), n, true);
  CheckSize("problem.variable_names", p.variable_names.size(), n, true);
  for (std::size_t k = 0; k < n; ++k) {
    const int i = static_cast<int>(k);
    const double lo = p.lower[k], hi = p.upper[k], x0 = p.start[k];
    if (std::isnan(lo)) Fail(VariableField(p, "problem.lower", i) + " = nan; must be a number or -inf");
    if (std::isnan(hi)) Fail(VariableField(p, "problem.upper", i) + " = nan; must be a number or +inf");
    if (lo == INFINITY) Fail(VariableField(p, "problem.lower", i) + " = +inf; must be < +inf");
    if (hi == -INFINITY) Fail(VariableField(p, "problem.upper", i) + " = -inf; must be > -inf");
    if (lo > hi)
      Fail(VariableField(p, "problem.lower", i) + " = " + FormatNumber(lo) + " > " +
           VariableField(p, "problem.upper", i) + " = " + FormatNumber(hi) + "; must be <= upper");
    if (!std::isfinite(x0))
      Fail(VariableField(p, "problem.start", i) + " = " + FormatNumber(x0) + "; must be finite");
    if (x0 < lo || x0 > hi)
      Fail(VariableField(p, "problem.start", i) + " = " + FormatNumber(x0) + " is outside [" +
           FormatNumber(lo) + ", " + FormatNumber(hi) + "]; must be within the bounds");
    if (!p.scale.empty() && !(std::isfinite(p.scale[k]) && p.scale[k] > 0))
      Fail(VariableField(p, "problem.scale", i) + " = " + FormatNumber(p.scale[k]) +
           "; must be finite and > 0");
  }
  if (p.num_constraints < 0)
    Fail("problem.num_constraints = " + std::to_string(p.num_constraints) + "; must be >= 0");
  CheckSize("problem.constraint_names", p.constraint_names.size(),
            static_cast<std::size_t>(p.num_constraints), true);
  if (p.evaluate) {
    if (p.objective || p.constraints)
      Fail("problem.evaluate is set together with problem.objective/constraints; set one of them");
  } else {
    if (!p.objective) Fail("problem.objective is empty; must set problem.objective or problem.evaluate");
    if (p.num_constraints > 0 && !p.constraints)
      Fail("problem.constraints is empty but problem.num_constraints = " +
           std::to_string(p.num_constraints) + "; must be set when num_constraints > 0");
  }
}

}  // namespace dctsync::optimize

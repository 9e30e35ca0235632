#include "optimize/solver/options.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/config/format.hpp"

namespace dctsync::optimize {

using config::FormatNumber;

namespace {

void NonNegativeFinite(const char* field, double v) {
  if (!(std::isfinite(v) && v >= 0))
    throw std::invalid_argument(std::string("options.") + field + " = " + FormatNumber(v) +
                                "; must be finite and >= 0");
}

void Positive(const char* field, double v, bool allow_inf) {
  if (!(v > 0) || (!allow_inf && std::isinf(v)))
    throw std::invalid_argument(std::string("options.") + field + " = " + FormatNumber(v) +
                                (allow_inf ? "; must be > 0" : "; must be finite and > 0"));
}

}  // namespace

void ValidateOptions(const Options& o) {
  if (o.max_evaluations <= 0)
    throw std::invalid_argument("options.max_evaluations = " + std::to_string(o.max_evaluations) +
                                "; must be > 0");
  Positive("max_time_s", o.max_time_s, true);
  NonNegativeFinite("xtol_rel", o.xtol_rel);
  NonNegativeFinite("xtol_abs", o.xtol_abs);
  NonNegativeFinite("ftol_rel", o.ftol_rel);
  NonNegativeFinite("ftol_abs", o.ftol_abs);
  Positive("kkt_tolerance", o.kkt_tolerance, false);
  NonNegativeFinite("constraint_tolerance", o.constraint_tolerance);
  if (o.multi_start < 1)
    throw std::invalid_argument("options.multi_start = " + std::to_string(o.multi_start) +
                                "; must be >= 1");
  if (o.multi_start > o.max_evaluations)
    throw std::invalid_argument("options.multi_start = " + std::to_string(o.multi_start) +
                                " > options.max_evaluations = " + std::to_string(o.max_evaluations) +
                                "; every start needs at least one evaluation");
  if (o.restarts < 0)
    throw std::invalid_argument("options.restarts = " + std::to_string(o.restarts) + "; must be >= 0");
  if (o.threads < 0)
    throw std::invalid_argument("options.threads = " + std::to_string(o.threads) +
                                "; must be >= 0 (0 = hardware_concurrency)");
  NonNegativeFinite("failure_penalty", o.failure_penalty);
  Positive("penalty_weight", o.penalty_weight, false);
  NonNegativeFinite("fd_relative_step", o.fd_relative_step);
}

}  // namespace dctsync::optimize

#include "design/pid.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dctsync::design {

namespace {

void Check(const char* field, double value, bool non_negative) {
  if (!std::isfinite(value) || (non_negative && value < 0.0)) {
    std::ostringstream m;
    m << field << " = " << value << "; must be finite" << (non_negative ? " and >= 0" : "");
    throw std::invalid_argument(m.str());
  }
}

}  // namespace

void Validate(const PidController& pid) {
  Check("K", pid.K, false);
  Check("Ki_per_s", pid.Ki_per_s, true);
  Check("Kd_s", pid.Kd_s, true);
}

std::string Kind(const PidController& pid) {
  if (pid.Ki_per_s > 0.0) return pid.Kd_s > 0.0 ? "PID" : "PI";
  return pid.Kd_s > 0.0 ? "PD" : "gain";
}

PidController WithGain(const PidController& pid, double K) { return {K, pid.Ki_per_s, pid.Kd_s}; }

TransferFunction ContinuousPid(const PidController& p) {
  Validate(p);
  if (p.Ki_per_s == 0.0) return {Polynomial{p.K * p.Kd_s, p.K}.Trimmed(), {1.0}, 0.0};
  return {Polynomial{p.K * p.Kd_s, p.K, p.K * p.Ki_per_s}.Trimmed(), {1.0, 0.0}, 0.0};
}

DiscreteTransferFunction DiscretePid(const PidController& p, double T) {
  Validate(p);
  if (!std::isfinite(T) || T <= 0.0) {
    std::ostringstream m;
    m << "sample_time_s = " << T << " s; must be finite and > 0";
    throw std::invalid_argument(m.str());
  }
  const double K = p.K, Ki = p.Ki_per_s, Kd = p.Kd_s;
  if (Ki == 0.0) {
    // K(1 + Kd(z − 1)/(Tz)) = K((T + Kd)z − Kd)/(Tz)
    return {Polynomial{K * (T + Kd), -K * Kd}.Trimmed(), {T, 0.0}, T, 0};
  }
  // Over the common denominator T·z(z − 1):
  // T z(z − 1) + Ki T² z² + Kd (z − 1)² = (T + Ki T² + Kd) z² − (T + 2Kd) z + Kd.
  return {Polynomial{K * (T + Ki * T * T + Kd), -K * (T + 2 * Kd), K * Kd}.Trimmed(), {T, -T, 0.0}, T, 0};
}

}  // namespace dctsync::design

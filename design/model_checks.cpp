#include "design/model_checks.hpp"

#include <sstream>
#include <stdexcept>
#include <string>

namespace dctsync::design::detail {

namespace {

std::string Describe(const Polynomial& p) {
  std::ostringstream s;
  s << "[";
  const auto d = p.Descending();
  for (std::size_t i = 0; i < d.size(); ++i) s << (i ? ", " : "") << d[i];
  s << "]";
  return s.str();
}

}  // namespace

void CheckRationalStructure(const Polynomial& num, const Polynomial& den) {
  if (num.Degree() < 0) throw std::invalid_argument("num = []; must have at least one coefficient");
  if (den.Degree() < 0) throw std::invalid_argument("den = []; must have at least one coefficient");
  if (!num.IsFinite()) throw std::invalid_argument("num = " + Describe(num) + "; every coefficient must be finite");
  if (!den.IsFinite()) throw std::invalid_argument("den = " + Describe(den) + "; every coefficient must be finite");
  if (den.Leading() == 0.0) {
    throw std::invalid_argument("den = " + Describe(den) +
                                ": denominator leading coefficient is 0; must be nonzero");
  }
}

void CheckPlantDegrees(const Polynomial& num, const Polynomial& den) {
  if (den.Degree() < 1) {
    throw std::invalid_argument("den = " + Describe(den) +
                                " has degree 0; a plant denominator must have degree >= 1");
  }
  const int num_degree = num.Trimmed().Degree();
  if (num_degree > den.Degree()) {
    throw std::invalid_argument("num = " + Describe(num) + " has degree " + std::to_string(num_degree) +
                                " > degree(den) = " + std::to_string(den.Degree()) +
                                "; the plant must be proper (degree(num) <= degree(den))");
  }
}

}  // namespace dctsync::design::detail

#pragma once
// Shared validation rules for continuous and discrete rational models (internal helpers).

#include "design/polynomial.hpp"

namespace dctsync::design::detail {

/// Checks finite, non-empty num and den and a nonzero leading den coefficient; throws
/// std::invalid_argument naming num/den, the value and the rule.
void CheckRationalStructure(const Polynomial& num, const Polynomial& den);
/// Checks degree(den) >= 1 and degree(num) <= degree(den) (after dropping exact leading zeros
/// of num); throws std::invalid_argument naming num/den, the degrees and the rule.
void CheckPlantDegrees(const Polynomial& num, const Polynomial& den);

}  // namespace dctsync::design::detail

#pragma once
// Bracketed scalar root finding and maximisation (Brent's method, golden section).

#include <functional>

namespace dctsync::design {

/// Returns a root of f in [a, b] by Brent's method to an absolute x tolerance of
/// ~4·eps·|x|; throws std::invalid_argument if f(a) and f(b) have the same strict sign.
double FindRootBrent(const std::function<double(double)>& f, double a, double b);
/// Returns the argument maximising f on [a, b] by golden-section search (f unimodal there) to a
/// relative x tolerance of 1e-10.
double MaximizeGolden(const std::function<double(double)>& f, double a, double b);

}  // namespace dctsync::design

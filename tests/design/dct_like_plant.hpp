#pragma once
// A representative 5th-order integrating plant with delay (numbers of the bench brief), shared
// by tests that need a realistic stiff loop. Nothing transmission-specific is assumed.

#include "design/transfer_function.hpp"

namespace dctsync::design::testing {

inline TransferFunction FifthOrderPlant() {
  const double mf = 0.35, ms = 0.25, k = 1e5, c = 100, mua = 200, mus = 100, a = 1e-3;
  const Polynomial cubic{mf * ms, c * (mf + ms) + mf * mus + ms * mua,
                         k * (ms + mf) + c * (mua + mus) + mus * mua, k * (mua + mus)};
  return {{ms, c + mus, k}, Polynomial{a, 1.0} * Polynomial{1.0, 0.0} * cubic, 6.5e-3};
}

}  // namespace dctsync::design::testing

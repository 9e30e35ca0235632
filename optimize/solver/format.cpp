#include "optimize/solver/format.hpp"

#include <cmath>
#include <cstdio>

namespace dctsync::optimize {

std::string FormatNumber(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

}  // namespace dctsync::optimize

#include "optimize/solver/algorithms.hpp"

#include "sim/config/format.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

namespace dctsync::optimize {

namespace {

const std::vector<std::pair<std::string, std::string>>& Table() {
  static const std::vector<std::pair<std::string, std::string>> table = {
      {"nlopt:LN_BOBYQA", "local, quadratic models (Powell); constraints via AUGLAG"},
      {"nlopt:LN_COBYLA", "local, linear models (Powell); native inequality constraints"},
      {"nlopt:LN_SBPLX", "local, subplex (Nelder-Mead on subspaces); constraints via AUGLAG"},
      {"nlopt:LN_NELDERMEAD", "local, Nelder-Mead simplex; constraints via AUGLAG"},
      {"nlopt:GN_CRS2_LM", "global, controlled random search; constraints via exact penalty"},
      {"nlopt:GN_ISRES", "global, evolution strategy; native inequality constraints"},
      {"nlopt:GN_DIRECT_L", "global, DIRECT-L (deterministic); constraints via exact penalty"},
      {"nlopt:GN_ESCH", "global, evolutionary; constraints via exact penalty"},
      {"nlopt:G_MLSL_LDS+LN_BOBYQA", "global, MLSL (low-discrepancy) + BOBYQA; exact penalty"},
      {"nlopt:G_MLSL_LDS+LN_COBYLA", "global, MLSL (low-discrepancy) + COBYLA; exact penalty"},
      {"nlopt:G_MLSL_LDS+LN_SBPLX", "global, MLSL (low-discrepancy) + SBPLX; exact penalty"},
      {"nlopt:G_MLSL_LDS+LN_NELDERMEAD", "global, MLSL (low-discrepancy) + Nelder-Mead; exact penalty"},
      {"ipopt", "local, interior point, finite-difference gradients, L-BFGS Hessian; native constraints"},
  };
  return table;
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

const std::vector<std::string>& SupportedAlgorithms() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& [name, _] : Table()) out.push_back(name);
    return out;
  }();
  return names;
}

std::string DescribeAlgorithm(const std::string& name) {
  for (const auto& [n, d] : Table())
    if (n == name) return d;
  return "";
}

std::string ClosestAlgorithm(const std::string& name) {
  const std::string query = Lower(name);
  std::string best;
  std::size_t best_d = static_cast<std::size_t>(-1);
  for (const std::string& candidate : SupportedAlgorithms()) {
    const std::string c = Lower(candidate);
    std::size_t d = config::EditDistance(query, c);
    // Also compare without the "nlopt:" prefix, so "LN_BOBYQA" suggests "nlopt:LN_BOBYQA".
    if (c.rfind("nlopt:", 0) == 0) d = std::min(d, config::EditDistance(query, c.substr(6)) + 1);
    if (d < best_d) {
      best_d = d;
      best = candidate;
    }
  }
  return best;
}

std::string UnknownAlgorithmMessage(const std::string& name) {
  std::string msg = "options.algorithm = \"" + name + "\" is not a known algorithm; did you mean \"" +
                    ClosestAlgorithm(name) + "\"? Known: ";
  bool first = true;
  for (const std::string& n : SupportedAlgorithms()) {
    msg += (first ? "" : ", ") + n;
    first = false;
  }
  return msg;
}

}  // namespace dctsync::optimize

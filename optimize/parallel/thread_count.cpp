#include "optimize/parallel/parallel_map.hpp"

namespace dctsync::optimize {

int ResolveThreadCount(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

}  // namespace dctsync::optimize

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "fuzz/fuzz_target.hpp"

namespace dctsync::fuzz {

std::filesystem::path ScratchFolder() {
  static const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("dctsync_fuzz_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

void Require(bool ok, const std::string& what) {
  if (ok) return;
  std::fprintf(stderr, "property violated: %s\n", what.c_str());
  std::abort();
}

}  // namespace dctsync::fuzz

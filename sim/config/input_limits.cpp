#include "sim/config/input_limits.hpp"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "sim/config/input_error.hpp"

namespace dctsync::config {

std::uintmax_t MaxInputBytes() {
  const char* text = std::getenv("DCTSYNC_MAX_INPUT_BYTES");
  if (!text || !*text) return kDefaultMaxInputBytes;
  char* end = nullptr;
  errno = 0;
  const unsigned long long bytes = std::strtoull(text, &end, 10);
  if (*end != '\0' || errno != 0 || bytes == 0 || text[0] == '-')
    throw InputError(std::string("DCTSYNC_MAX_INPUT_BYTES = ") + text + "; must be a positive integer (bytes)");
  return bytes;
}

std::string ReadInputFile(const std::filesystem::path& path) {
  std::error_code error;
  const bool regular = std::filesystem::is_regular_file(path, error);
  std::ifstream in(path, std::ios::binary);
  if (!in || !regular)
    throw InputError(path.string() + ": cannot open the file (does it exist, is it a regular file, is it readable?)");
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  const std::uintmax_t limit = MaxInputBytes();
  if (error || bytes > limit)
    throw InputError(path.string() + ": " + std::to_string(bytes) + " bytes; input files must be <= " +
                     std::to_string(limit) + " bytes (the input-file size limit; set DCTSYNC_MAX_INPUT_BYTES to raise it)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace dctsync::config

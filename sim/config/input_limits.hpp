#pragma once
// Limits on input that are not a configuration field's rule: how deep JSON may nest and how
// large a file any reader takes (docs/hostile_input.md lists every limit).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace dctsync::config {

/// The deepest JSON nesting any reader accepts; a configuration is 5 levels deep.
inline constexpr std::size_t kMaxJsonDepth = 64;

/// The largest input file read when DCTSYNC_MAX_INPUT_BYTES is not set: 256 MiB.
inline constexpr std::uintmax_t kDefaultMaxInputBytes = std::uintmax_t{256} << 20;

/// Returns the input-file size limit in bytes: DCTSYNC_MAX_INPUT_BYTES if set, else the default;
/// throws InputError when the variable is not a positive integer.
std::uintmax_t MaxInputBytes();

/// Returns the whole content of an input file; throws InputError when it cannot be read or is
/// larger than MaxInputBytes().
std::string ReadInputFile(const std::filesystem::path& path);

}  // namespace dctsync::config

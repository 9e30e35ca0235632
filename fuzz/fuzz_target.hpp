#pragma once
// The libFuzzer entry point every target defines, and what the targets share: bad input is an
// InputError (exit 2 for the user), anything else escaping a reader is a finding.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace dctsync::fuzz {

/// One target's entry: runs one input through a reader; returns 0 (libFuzzer's convention),
/// aborts on a violated property.
using TargetFunction = int (*)(const std::uint8_t* data, std::size_t size);

/// Registers a target of the replay executable under `name`; returns true.
bool RegisterTarget(const char* name, TargetFunction function);

/// Returns the input as text.
inline std::string AsText(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Returns an empty folder of this process for the files a target writes (created once, emptied each call).
std::filesystem::path ScratchFolder();

/// Aborts with `what` on stderr when `ok` is false: a property the mathematics or the contract guarantees.
void Require(bool ok, const std::string& what);

}  // namespace dctsync::fuzz

// DCTSYNC_FUZZ_TARGET(name) { body } defines a target: libFuzzer's LLVMFuzzerTestOneInput in a
// fuzzer build, a function registered under `name` in the one replay executable (which links
// every target, so that the test build links the libraries once).
#ifdef DCTSYNC_FUZZ_REPLAY
#define DCTSYNC_FUZZ_TARGET(name)                                                                    \
  static int FuzzTarget_##name(const std::uint8_t* data, std::size_t size);                          \
  [[maybe_unused]] static const bool kRegistered_##name =                                            \
      ::dctsync::fuzz::RegisterTarget(#name, FuzzTarget_##name);                                     \
  static int FuzzTarget_##name(const std::uint8_t* data, std::size_t size)
#else
#define DCTSYNC_FUZZ_TARGET(name) extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
#endif

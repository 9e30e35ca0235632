#pragma once
// Bad user input: thrown with a message naming the source, field path, value, unit and rule.

#include <stdexcept>
#include <string>

namespace dctsync::config {

/// Error in user input (configuration file, --set, command line); maps to exit status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace dctsync::config

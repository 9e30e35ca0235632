#pragma once
// Bad user input: thrown with a message naming the source, field path, value, unit and rule.

#include <stdexcept>
#include <string>

namespace dctsync::config {

/// The parts of an input error about one field (empty where the error names none).
struct InputErrorDetail {
  std::string field;  // config path, e.g. "plant.fork.mass_kg"
  std::string value;  // as written in the message, e.g. "-0.4"
  std::string unit;   // e.g. "kg"
  std::string rule;   // e.g. "must be > 0"
};

/// Error in user input (configuration file, --set, command line); maps to exit status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message, InputErrorDetail detail = {})
      : std::runtime_error(message), detail_(std::move(detail)) {}
  /// Returns the field, value, unit and rule the message names.
  const InputErrorDetail& detail() const { return detail_; }

 private:
  InputErrorDetail detail_;
};

}  // namespace dctsync::config

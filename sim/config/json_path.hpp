#pragma once
// Configuration paths as JSON pointers: "scenario.gear_requests[1].time_s" names the same leaf
// as the pointer "/scenario/gear_requests/1/time_s".

#include <string>

#include "sim/config/fields.hpp"

namespace dctsync::config {

/// Converts a configuration path "a.b[2].c" to the JSON pointer "/a/b/2/c"; throws
/// Json::exception when the result is not a valid pointer (e.g. an unescaped '~').
inline Json::json_pointer PointerOfPath(const std::string& path) {
  std::string pointer = "/";
  for (const char c : path) {
    if (c == '.' || c == '[') pointer += '/';
    else if (c != ']') pointer += c;
  }
  return Json::json_pointer(pointer);
}

}  // namespace dctsync::config

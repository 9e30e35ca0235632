#include "sim/config/json_text.hpp"

#include <cmath>

#include "sim/config/format.hpp"

namespace dctsync::config {
namespace {

void Append(const Json& j, int depth, std::string& out) {
  const auto indent = [&](int d) { out.append(2 * static_cast<std::size_t>(d), ' '); };
  switch (j.type()) {
    case Json::value_t::object: {
      if (j.empty()) return void(out += "{}");
      out += "{\n";
      bool first = true;
      for (const auto& [key, value] : j.items()) {
        if (!first) out += ",\n";
        first = false;
        indent(depth + 1);
        out += Json(key).dump();
        out += ": ";
        Append(value, depth + 1, out);
      }
      out += "\n";
      indent(depth);
      out += "}";
      return;
    }
    case Json::value_t::array: {
      if (j.empty()) return void(out += "[]");
      out += "[\n";
      for (std::size_t i = 0; i < j.size(); ++i) {
        if (i) out += ",\n";
        indent(depth + 1);
        Append(j[i], depth + 1, out);
      }
      out += "\n";
      indent(depth);
      out += "]";
      return;
    }
    case Json::value_t::number_float: {
      const double v = j.get<double>();
      if (!std::isfinite(v)) return void(out += "null");
      const std::string text = ShortestNumber(v);
      out += text;
      if (text.find_first_of(".e") == std::string::npos) out += ".0";
      return;
    }
    default:
      out += j.dump();  // strings (nlohmann's escaping), integers, booleans, null
  }
}

}  // namespace

std::string JsonText(const Json& document) {
  std::string out;
  Append(document, 0, out);
  return out + "\n";
}

}  // namespace dctsync::config

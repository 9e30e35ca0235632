#include "reports/io/envelope.hpp"

#include "sim/config/json_number.hpp"

namespace dctsync::reports {

Json Envelope(const config::Config& config) {
  Json out = Json::object();
  out["dctsync_version"] = DCTSYNC_VERSION;
  out["config"] = config::WriteJson(config);
  return out;
}

Json OrNull(const std::optional<double>& value) {
  return value ? config::NumberOrNull(*value) : Json(nullptr);
}

}  // namespace dctsync::reports

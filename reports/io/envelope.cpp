#include "reports/io/envelope.hpp"

#include <cmath>

namespace dctsync::reports {

Json Envelope(const config::Config& config) {
  Json out = Json::object();
  out["dctsync_version"] = DCTSYNC_VERSION;
  out["config"] = config::WriteJson(config);
  return out;
}

Json OrNull(const std::optional<double>& value) {
  return value && std::isfinite(*value) ? Json(*value) : Json(nullptr);
}

}  // namespace dctsync::reports

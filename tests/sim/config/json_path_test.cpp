// Configuration paths map onto JSON pointers that find the same leaf a reader of the path expects.

#include "sim/config/json_path.hpp"

#include <gtest/gtest.h>

namespace dctsync::config {
namespace {

TEST(PointerOfPath, DotsAndIndicesBecomePointerSegments) {
  EXPECT_EQ(PointerOfPath("seed").to_string(), "/seed");
  EXPECT_EQ(PointerOfPath("plant.hydraulics.delay_s").to_string(), "/plant/hydraulics/delay_s");
  EXPECT_EQ(PointerOfPath("scenario.gear_requests[1].time_s").to_string(), "/scenario/gear_requests/1/time_s");
  EXPECT_EQ(PointerOfPath("a.b[2][3]").to_string(), "/a/b/2/3");
}

TEST(PointerOfPath, FindsTheLeafThePathNames) {
  const Json document = Json::parse(
      R"({"plant": {"hydraulics": {"delay_s": 0.0065}},
          "scenario": {"gear_requests": [{"time_s": 0.1}, {"time_s": 0.7}]}})");
  EXPECT_EQ(document.at(PointerOfPath("plant.hydraulics.delay_s")).get<double>(), 0.0065);
  EXPECT_EQ(document.at(PointerOfPath("scenario.gear_requests[1].time_s")).get<double>(), 0.7);
  EXPECT_FALSE(document.contains(PointerOfPath("scenario.gear_requests[2].time_s")));
  EXPECT_FALSE(document.contains(PointerOfPath("plant.fork")));
}

TEST(PointerOfPath, AnInvalidPointerThrows) {
  // '~' must be followed by 0 or 1 in a JSON pointer (RFC 6901); a path cannot smuggle one in.
  EXPECT_THROW(PointerOfPath("plant.~x"), Json::exception);
}

}  // namespace
}  // namespace dctsync::config

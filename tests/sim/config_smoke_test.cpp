#include <gtest/gtest.h>
#include "sim/config/config_loader.hpp"
TEST(Smoke, Builds) { dctsync::config::Config c; EXPECT_GT(dctsync::config::WriteJson(c).size(), 3u); }

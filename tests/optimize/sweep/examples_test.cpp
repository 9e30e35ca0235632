// Every study in examples/sweeps/ resolves and plans (its cases are run by hand: see docs/commands/sweep.md).

#include <gtest/gtest.h>

#include <filesystem>

#include "optimize/sweep/sweep_case.hpp"

namespace dctsync::optimize::sweep {
namespace {

TEST(SweepExamples, EveryExampleResolvesAndPlansItsCases) {
  const std::pair<const char*, std::size_t> expected[] = {{"temperature_slip.json", 25}, {"delay_detent.json", 11},
                                                          {"margin_map.json", 176}, {"table_5_1_monte_carlo.json", 1000},
                                                          {"tornado_uncertain.json", 21}, {"delay_compensation.json", 200},
                                                          {"post_release_clean.json", 400}};
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(DCTSYNC_SOURCE_DIR) + "/examples/sweeps")) {
    ++files;
    const SweepSetup setup = PrepareSweep({std::nullopt, entry.path().string(), {}});
    std::size_t cases = 0;
    for (const auto& [name, n] : expected)
      if (entry.path().filename() == name) cases = n;
    EXPECT_EQ(setup.plan.cases, cases) << entry.path();
  }
  EXPECT_EQ(files, std::size(expected));
}

}  // namespace
}  // namespace dctsync::optimize::sweep

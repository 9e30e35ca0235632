// The ensemble's choice among its tunes (optimize/tuning/tune_run.hpp): usable first, then the
// fewest engagements lost on the selection draws, then the lowest mean objective there.

#include <gtest/gtest.h>

#include "optimize/tuning/tune_run.hpp"

namespace dctsync::optimize {
namespace {

EnsembleMember Member(bool usable, int lost, double objective) {
  EnsembleMember m;
  m.usable = usable;
  m.selection_lost = lost;
  m.selection_mean_objective = objective;
  return m;
}

TEST(EnsembleChoice, UsableBeforeFewerLostBeforeALowerObjective) {
  // A usable tune wins over an unusable one that lost nothing and scores better.
  EXPECT_TRUE(BetterEnsembleMember(Member(true, 3, 4.0), Member(false, 0, 2.0)));
  EXPECT_FALSE(BetterEnsembleMember(Member(false, 0, 2.0), Member(true, 3, 4.0)));
  // Both usable: fewer lost engagements win over a lower objective.
  EXPECT_TRUE(BetterEnsembleMember(Member(true, 1, 4.0), Member(true, 2, 2.0)));
  // Same lost count: the lower mean objective wins.
  EXPECT_TRUE(BetterEnsembleMember(Member(true, 1, 3.0), Member(true, 1, 3.5)));
  // A tie keeps the earlier tune.
  EXPECT_FALSE(BetterEnsembleMember(Member(true, 1, 3.0), Member(true, 1, 3.0)));
}

}  // namespace
}  // namespace dctsync::optimize

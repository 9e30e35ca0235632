// Case generation: which screened cases join the tuning set, in which order, and how the budget
// is shared by the solves.

#include "optimize/tuning/case_generation.hpp"

#include <gtest/gtest.h>

namespace dctsync::optimize {
namespace {

// A case that engaged (cleanly or not) or did not, with objective `objective`.
CaseOutcome Outcome(int grade, double objective) {
  CaseOutcome o;
  o.score.run_ok = true;
  o.score.all_engaged = grade >= 1;
  o.score.all_engaged_cleanly = grade >= 2;
  o.score.objective = objective;
  return o;
}

TuningEvaluation Evaluation(const std::vector<std::pair<int, double>>& cases) {
  TuningEvaluation e;
  e.valid = true;
  for (const auto& [grade, objective] : cases) e.cases.push_back(Outcome(grade, objective));
  return e;
}

TEST(CaseGeneration, LostEngagementsComeFirstThenTheLargestObjectiveRise) {
  const TuningEvaluation baseline = Evaluation({{1, 2.0}, {1, 2.0}, {2, 2.0}, {1, 2.0}, {0, 9.0}, {1, 3.0}});
  const TuningEvaluation tuned = Evaluation({{1, 2.5}, {0, 9.0}, {1, 1.0}, {1, 1.5}, {0, 8.0}, {1, 3.9}});
  // Case 1 lost its engagement (1 → 0), case 2 its cleanliness (2 → 1): one grade
  // each, ordered by the objective's rise (7.0 before −1.0); then the rises 0.9 (case 5) and 0.5
  // (case 0). Case 3 improved, case 4 failed with both controllers and improved.
  EXPECT_EQ(RankRegressions(baseline, tuned, {}), (std::vector<std::size_t>{1, 2, 5, 0}));
  // Cases already in the tuning set are not screened again.
  EXPECT_EQ(RankRegressions(baseline, tuned, {false, true, false, false, false, false}),
            (std::vector<std::size_t>{2, 5, 0}));
  EXPECT_TRUE(RankRegressions(baseline, baseline, {}).empty());  // no case is worse than itself
}

TEST(CaseGeneration, ALossOfTwoGradesOutranksAnyLossOfOne) {
  const TuningEvaluation baseline = Evaluation({{2, 1.0}, {1, 1.0}});
  const TuningEvaluation tuned = Evaluation({{0, 1.5}, {0, 50.0}});
  EXPECT_EQ(RankRegressions(baseline, tuned, {}), (std::vector<std::size_t>{0, 1}));
}

TEST(CaseGeneration, TheSharesSpendTheWholeBudgetAndTheFirstSolveWeighsTwice) {
  for (int rounds = 0; rounds <= 5; ++rounds) {
    double left = 1.0, first = 0.0;
    for (int r = 0; r <= rounds; ++r) {
      const double spent = RoundBudgetShare(r, rounds) * left;
      if (r == 0) first = spent;
      else EXPECT_NEAR(spent, first / 2.0, 1e-12) << rounds << " " << r;
      left -= spent;
    }
    EXPECT_NEAR(left, 0.0, 1e-12) << rounds;  // the last solve gets what is left
    EXPECT_NEAR(first, 2.0 / (rounds + 2.0), 1e-12) << rounds;
  }
}

}  // namespace
}  // namespace dctsync::optimize

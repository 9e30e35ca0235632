#include "optimize/tuning/case_generation.hpp"

#include <algorithm>
#include <numeric>

#include "optimize/tuning/validation.hpp"

namespace dctsync::optimize {

std::vector<std::size_t> RankRegressions(const TuningEvaluation& baseline, const TuningEvaluation& tuned,
                                         const std::vector<bool>& skip) {
  struct Loss {
    std::size_t index;
    int grades;
    double objective;
  };
  std::vector<Loss> losses;
  for (std::size_t i = 0; i < tuned.cases.size() && i < baseline.cases.size(); ++i) {
    if (i < skip.size() && skip[i]) continue;
    const Loss loss{i, EngagementGrade(baseline.cases[i].score) - EngagementGrade(tuned.cases[i].score),
                    tuned.cases[i].score.objective - baseline.cases[i].score.objective};
    if (loss.grades > 0 || (loss.grades == 0 && loss.objective > 0.0)) losses.push_back(loss);
  }
  std::stable_sort(losses.begin(), losses.end(), [](const Loss& a, const Loss& b) {
    return a.grades != b.grades ? a.grades > b.grades : a.objective > b.objective;
  });
  std::vector<std::size_t> out;
  for (const auto& l : losses) out.push_back(l.index);
  return out;
}

double RoundBudgetShare(int round, int rounds) {
  const auto weight = [](int r) { return r == 0 ? 2.0 : 1.0; };
  double left = 0.0;
  for (int r = round; r <= rounds; ++r) left += weight(r);
  return weight(round) / left;
}

}  // namespace dctsync::optimize

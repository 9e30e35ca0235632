#include "optimize/tuning/case_generation.hpp"

#include <algorithm>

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

ScreeningPool::ScreeningPool(const config::Config& base, std::vector<TuningCase> pool,
                             std::vector<DesignVariable> variables, int threads)
    : problem_(base, std::move(pool), std::move(variables), GoalOf(base.tune), threads),
      taken_(problem_.cases().size(), false) {}

int ScreeningPool::Grow(const std::vector<double>& baseline_x, const std::vector<double>& x, int max_added,
                        std::vector<TuningCase>& cases, GenerationRound& round) {
  int evaluations = 0;
  if (!baseline_.valid) {
    baseline_ = problem_.Evaluate(baseline_x);
    ++evaluations;
  }
  const TuningEvaluation tuned = problem_.Evaluate(x);
  ++evaluations;
  round.screened = static_cast<int>(std::count(taken_.begin(), taken_.end(), false));
  const auto losses = RankRegressions(baseline_, tuned, taken_);
  for (std::size_t k = 0; k < losses.size(); ++k) {
    const TuningCase& c = problem_.cases()[losses[k]];
    round.regressions.push_back(c.name);
    if (static_cast<int>(k) >= max_added) continue;
    round.added.push_back(c.name);
    taken_[losses[k]] = true;
    cases.push_back(c);
  }
  return evaluations;
}

double RoundBudgetShare(int round, int rounds) {
  const auto weight = [](int r) { return r == 0 ? 2.0 : 1.0; };
  double left = 0.0;
  for (int r = round; r <= rounds; ++r) left += weight(r);
  return weight(round) / left;
}

}  // namespace dctsync::optimize

#include "sim/analysis/delay_compensation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/closed_loop/closed_loop.hpp"

namespace dctsync::sim {

const char* FeedbackName(TransportFeedback feedback) {
  for (const auto& [name, value] : TransportFeedbackChoices())
    if (value == feedback) return name;
  return "unknown";
}

namespace {

// Mean and max of `values` (NaN for none).
std::pair<double, double> MeanMax(const std::vector<double>& values) {
  if (values.empty()) return {std::nan(""), std::nan("")};
  double sum = 0.0, top = -std::numeric_limits<double>::infinity();
  for (double v : values) {
    sum += v;
    top = std::max(top, v);
  }
  return {sum / static_cast<double>(values.size()), top};
}

void Summarize(FeedbackStudy& s) {
  std::vector<double> end_stop, sync, time;
  for (const auto& c : s.cases)
    for (const auto& e : c.engagements) {
      ++s.requested;
      if (!e.engaged) continue;
      ++s.engaged;
      s.engaged_cleanly += e.engaged_cleanly ? 1 : 0;
      if (std::isfinite(e.sleeve_speed_at_end_stop_m_per_s)) end_stop.push_back(std::abs(e.sleeve_speed_at_end_stop_m_per_s));
      if (std::isfinite(e.sleeve_speed_at_sync_m_per_s)) sync.push_back(std::abs(e.sleeve_speed_at_sync_m_per_s));
      time.push_back(e.engagement_time_s());
    }
  std::tie(s.mean_end_stop_speed_m_per_s, s.max_end_stop_speed_m_per_s) = MeanMax(end_stop);
  std::tie(s.mean_sync_speed_m_per_s, s.max_sync_speed_m_per_s) = MeanMax(sync);
  std::tie(s.mean_engagement_time_s, s.max_engagement_time_s) = MeanMax(time);
}

}  // namespace

std::vector<FeedbackStudy> RunDelayCompensation(const std::vector<std::string>& scenarios, const ScenarioResolver& resolve) {
  std::vector<FeedbackStudy> out;
  for (const auto& [name, feedback] : TransportFeedbackChoices()) {
    FeedbackStudy study;
    study.feedback = feedback;
    for (const auto& scenario : scenarios) {
      config::Config config = resolve(scenario);
      FeedbackCase c{scenario, true, "", "", {}};
      if (feedback != TransportFeedback::kMeasured && config.controller.observer.prediction_for_feedback) {
        c.applicable = false;
        c.reason = "the scenario feeds back the thesis prediction (controller.observer.prediction_for_feedback)";
        study.cases.push_back(std::move(c));
        continue;
      }
      config.controller.transport.feedback = feedback;
      config.controller.transport.feedback_per_state = {};
      const closed_loop::ClosedLoopResult r = closed_loop::RunClosedLoop(config);
      c.status = closed_loop::RunStatusName(r.status);
      c.engagements = r.engagements;
      study.cases.push_back(std::move(c));
    }
    Summarize(study);
    out.push_back(std::move(study));
  }
  return out;
}

}  // namespace dctsync::sim

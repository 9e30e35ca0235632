#pragma once
// The delay-compensation comparison: the chapter-5 scenarios run with each transport
// feedback (measured, smith, kalman), the same gains, and their engagements side by side.

#include <string>
#include <vector>

#include "sim/analysis/reproduction.hpp"
#include "sim/metrics/engagement_metrics.hpp"
#include "sim/params/controller_params.hpp"

namespace dctsync::sim {

/// One scenario run with one feedback.
struct FeedbackCase {
  std::string scenario;
  bool applicable = true;    // false: the scenario's own settings exclude the feedback (reason below)
  std::string reason;
  std::string status;        // the run's status ("ok", "diverged", ...)
  std::vector<metrics::EngagementMetrics> engagements;
};

/// The engagements of every scenario with one feedback, and their summary.
struct FeedbackStudy {
  TransportFeedback feedback = TransportFeedback::kMeasured;
  std::vector<FeedbackCase> cases;
  int requested = 0, engaged = 0, engaged_cleanly = 0;  // over every engagement of every case
  // Over the engaged gears (NaN when none): sleeve speed at the end stop and at the
  // synchronization position, engagement time (request -> engaged).
  double mean_end_stop_speed_m_per_s = 0.0, max_end_stop_speed_m_per_s = 0.0;
  double mean_sync_speed_m_per_s = 0.0, max_sync_speed_m_per_s = 0.0;
  double mean_engagement_time_s = 0.0, max_engagement_time_s = 0.0;
};

/// Runs each scenario of `scenarios` (configurations from `resolve`) with controller.transport.feedback
/// set to each of measured, smith, kalman (feedback_per_state cleared; a scenario that feeds back
/// the thesis prediction is not applicable to the predictors); numerical trouble is a case status.
std::vector<FeedbackStudy> RunDelayCompensation(const std::vector<std::string>& scenarios, const ScenarioResolver& resolve);

/// Returns "measured", "smith" or "kalman".
const char* FeedbackName(TransportFeedback feedback);

}  // namespace dctsync::sim

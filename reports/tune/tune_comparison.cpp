#include "reports/tune/tune_comparison.hpp"

#include "reports/html/json_values.hpp"
#include "reports/html/number_format.hpp"

namespace dctsync::reports {
namespace {

using config::Json;
using html::Cell;
using html::FormatValue;
using html::OptionalNumber;

constexpr std::size_t kLostNamesShown = 4;

// "baseline → tuned" of one aggregate metric, scaled (e.g. s to ms); "—" where a run has none (null,
// or a tune.json older than the metric).
Cell Change(const Json& validation, const char* key, double factor, int digits) {
  auto value = [&](const char* side) {
    const Json& aggregate = validation.at(side).at("aggregate");
    const auto v = aggregate.contains(key) ? OptionalNumber(aggregate.at(key)) : std::nullopt;
    return v ? std::optional<double>(*v * factor) : std::nullopt;
  };
  return Cell(FormatValue(value("baseline"), digits) + " → " + FormatValue(value("tuned"), digits), "num");
}

std::string Count(const Json& aggregate, const char* key) {
  return std::to_string(aggregate.at(key).get<int>()) + "/" + std::to_string(aggregate.at("cases").get<int>());
}

}  // namespace

void AddTuneComparison(html::HtmlPage& page, const std::vector<std::pair<std::string, Json>>& runs, int level) {
  page.Heading("Tune runs compared on their held-out validation", level);
  std::vector<std::vector<Cell>> rows;
  for (const auto& [label, tune] : runs) {
    const Json& v = tune.at("validation");
    const Json& b = v.at("baseline");
    const Json& t = v.at("tuned");
    int passed = 0, criteria = 0;
    for (const auto& c : v.at("criteria")) {
      ++criteria;
      passed += c.at("pass").get<bool>() ? 1 : 0;
    }
    const double before = b.at("mean_objective").get<double>(), after = t.at("mean_objective").get<double>();
    // The count and the first few names: the run's tune.html lists them all.
    const Json& regressions = v.at("regressions");
    std::string lost = std::to_string(regressions.size());
    for (std::size_t i = 0; i < regressions.size() && i < kLostNamesShown; ++i) {
      lost += i == 0 ? ": " : ", ";
      lost += regressions[i].get<std::string>();
    }
    if (regressions.size() > kLostNamesShown) lost += ", …";
    bool usable = true;
    for (const auto& point : tune.at("operating_points")) usable = usable && point.at("tuned_usable").get<bool>();
    rows.push_back({label, tune.at("config").at("controller").at("transport").at("feedback").get<std::string>(),
                    tune.at("solver").get<std::string>(), Cell(std::to_string(tune.at("evaluations").get<int>()), "num"),
                    Cell(usable ? "yes" : "NO", usable ? "pass" : "fail"),
                    Count(b.at("aggregate"), "cases_engaged") + " → " + Count(t.at("aggregate"), "cases_engaged"),
                    Count(t.at("aggregate"), "cases_engaged_cleanly"),
                    Cell(FormatValue(before, 4) + " → " + FormatValue(after, 4) + " (" +
                             FormatValue(100.0 * (after / before - 1.0), 3) + " %)",
                         "num"),
                    Change(v, "censored_mean_engagement_time_s", 1e3, 3),
                    Change(v, "censored_worst_engagement_time_s", 1e3, 3),
                    Change(v, "worst_sleeve_speed_at_sync_m_per_s", 1.0, 3),
                    Change(v, "worst_sleeve_speed_at_end_stop_m_per_s", 1.0, 3),
                    Change(v, "worst_slip_at_lock_rad_per_s", 1.0, 3),
                    Cell(FormatValue(OptionalNumber(t.at("aggregate").at("min_gain_margin_dB")), 3) + " / " +
                             FormatValue(OptionalNumber(t.at("aggregate").at("min_phase_margin_deg")), 3),
                         "num"),
                    lost, std::to_string(passed) + "/" + std::to_string(criteria)});
  }
  page.Table({"run", "feedback", "solver", "evaluations", "tuned usable", "engaged (baseline → tuned)", "clean (tuned)",
              "mean objective", "mean engagement [ms]", "worst engagement [ms]", "worst sleeve speed at sync [m/s]",
              "worst end-stop speed [m/s]", "worst |slip| at lock [rad/s]", "tuned GM [dB] / PM [deg]", "lost cases",
              "criteria passed"},
             rows);
  page.Paragraph("Each run's validation: every built-in scenario and its held-out draws, the baseline (the run's own "
                 "starting controller) against its tuned controller. Engagement times are censored (a gear that did "
                 "not engage counts its whole window). Tuned usable: the tuned point met every constraint on its "
                 "final tuning set (else `dctsync tune` exits 1 and the validation judges an infeasible point). Each "
                 "run's folder holds its tune.html with every case.");
}

}  // namespace dctsync::reports

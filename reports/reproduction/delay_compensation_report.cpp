#include "reports/reproduction/delay_compensation_report.hpp"

#include <cmath>
#include <optional>
#include <sstream>

#include "reports/html/number_format.hpp"
#include "reports/html/svg_plot.hpp"
#include "reports/io/envelope.hpp"
#include "reports/io/markdown.hpp"

namespace dctsync::reports {
namespace {

using config::Json;

std::optional<double> Finite(double v) { return std::isfinite(v) ? std::optional<double>(v) : std::nullopt; }

const char* GearName(sim::Gear gear) { return gear == sim::Gear::kPositive ? "positive" : "negative"; }

// One engagement's four compared quantities (speeds as magnitudes; NaN when the gear did not engage).
struct Compared {
  double end_stop_m_per_s, sync_m_per_s, engagement_s;
  bool engaged, clean;
};

Compared Of(const sim::metrics::EngagementMetrics& e) {
  const double nan = std::nan("");
  return {e.engaged ? std::abs(e.sleeve_speed_at_end_stop_m_per_s) : nan,
          e.engaged ? std::abs(e.sleeve_speed_at_sync_m_per_s) : nan, e.engaged ? e.engagement_time_s() : nan, e.engaged,
          e.engaged && e.engaged_cleanly};
}

std::string Rate(int part, int whole) { return std::to_string(part) + " / " + std::to_string(whole); }

// Rows: scenario and gear; per feedback, the engagement of that case (nullptr when not run).
struct EngagementRow {
  std::string scenario, gear;
  std::vector<const sim::metrics::EngagementMetrics*> by_feedback;
};

std::vector<EngagementRow> Rows(const std::vector<sim::FeedbackStudy>& studies) {
  std::vector<EngagementRow> rows;
  if (studies.empty()) return rows;
  for (std::size_t c = 0; c < studies.front().cases.size(); ++c) {
    std::size_t count = 0;
    for (const auto& s : studies) count = std::max(count, s.cases[c].engagements.size());
    for (std::size_t e = 0; e < count; ++e) {
      EngagementRow row{studies.front().cases[c].scenario, "", {}};
      for (const auto& s : studies) {
        const auto& list = s.cases[c].engagements;
        row.by_feedback.push_back(e < list.size() ? &list[e] : nullptr);
        if (e < list.size()) row.gear = GearName(list[e].gear);
      }
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

std::string Number(const sim::metrics::EngagementMetrics* e, double Compared::*field, double scale, int digits = 3) {
  return e ? html::FormatValue(Finite(Of(*e).*field * scale), digits) : "n/a";
}

std::string Clean(const sim::metrics::EngagementMetrics* e) {
  if (!e) return "n/a";
  const Compared c = Of(*e);
  return c.clean ? "yes" : (c.engaged ? "unclean" : "not engaged");
}

}  // namespace

Json DelayCompensationJson(const std::vector<sim::FeedbackStudy>& studies) {
  Json out = Json::object();
  for (const auto& s : studies) {
    Json cases = Json::array();
    for (const auto& c : s.cases) {
      Json engagements = Json::array();
      for (const auto& e : c.engagements) {
        const Compared m = Of(e);
        engagements.push_back({{"gear", GearName(e.gear)},
                               {"engaged", m.engaged},
                               {"engaged_cleanly", m.clean},
                               {"sleeve_speed_at_end_stop_m_per_s", OrNull(Finite(m.end_stop_m_per_s))},
                               {"sleeve_speed_at_sync_m_per_s", OrNull(Finite(m.sync_m_per_s))},
                               {"engagement_time_s", OrNull(Finite(m.engagement_s))}});
      }
      cases.push_back({{"scenario", c.scenario},
                       {"applicable", c.applicable},
                       {"reason", c.reason},
                       {"status", c.status},
                       {"engagements", engagements}});
    }
    out[sim::FeedbackName(s.feedback)] = {
        {"requested", s.requested},
        {"engaged", s.engaged},
        {"engaged_cleanly", s.engaged_cleanly},
        {"mean_sleeve_speed_at_end_stop_m_per_s", OrNull(Finite(s.mean_end_stop_speed_m_per_s))},
        {"max_sleeve_speed_at_end_stop_m_per_s", OrNull(Finite(s.max_end_stop_speed_m_per_s))},
        {"mean_sleeve_speed_at_sync_m_per_s", OrNull(Finite(s.mean_sync_speed_m_per_s))},
        {"max_sleeve_speed_at_sync_m_per_s", OrNull(Finite(s.max_sync_speed_m_per_s))},
        {"mean_engagement_time_s", OrNull(Finite(s.mean_engagement_time_s))},
        {"max_engagement_time_s", OrNull(Finite(s.max_engagement_time_s))},
        {"cases", cases}};
  }
  return out;
}

namespace {

const char* const kIntro =
    "Every chapter-5 scenario with the transport PID feeding back the measured position (the thesis), the Smith "
    "predictor's or the Kalman predictor's (controller.transport.feedback), the same gains; thesis: ≈ 0.4 m/s at the "
    "end stop, < 0.1 m/s at the synchronization position, ≈ 400 ms engagement. Speeds are magnitudes over the engaged "
    "gears; clean: engaged without clash, throw-back or double bump beyond simulation.clean_engagement.";

std::vector<std::string> SummaryHeader() {
  return {"feedback", "engaged", "engaged cleanly", "end stop mean / max [m/s]", "at sync mean / max [m/s]",
          "engagement mean / max [ms]"};
}

std::vector<std::string> SummaryRow(const sim::FeedbackStudy& s) {
  auto pair = [](double mean, double max, double scale) {
    return html::FormatValue(Finite(mean * scale), 3) + " / " + html::FormatValue(Finite(max * scale), 3);
  };
  return {sim::FeedbackName(s.feedback), Rate(s.engaged, s.requested), Rate(s.engaged_cleanly, s.requested),
          pair(s.mean_end_stop_speed_m_per_s, s.max_end_stop_speed_m_per_s, 1.0),
          pair(s.mean_sync_speed_m_per_s, s.max_sync_speed_m_per_s, 1.0),
          pair(s.mean_engagement_time_s, s.max_engagement_time_s, 1e3)};
}

std::vector<std::string> EngagementHeader(const std::vector<sim::FeedbackStudy>& studies) {
  std::vector<std::string> h = {"scenario", "gear"};
  for (const char* what : {"end stop [m/s]", "at sync [m/s]", "engagement [ms]", "clean"})
    for (const auto& s : studies) h.push_back(std::string(what) + " " + sim::FeedbackName(s.feedback));
  return h;
}

std::vector<std::string> EngagementCells(const EngagementRow& r) {
  std::vector<std::string> cells = {r.scenario, r.gear};
  for (const auto& e : r.by_feedback) cells.push_back(Number(e, &Compared::end_stop_m_per_s, 1.0));
  for (const auto& e : r.by_feedback) cells.push_back(Number(e, &Compared::sync_m_per_s, 1.0));
  for (const auto& e : r.by_feedback) cells.push_back(Number(e, &Compared::engagement_s, 1e3));
  for (const auto& e : r.by_feedback) cells.push_back(Clean(e));
  return cells;
}

}  // namespace

std::string DelayCompensationMarkdown(const std::vector<sim::FeedbackStudy>& studies) {
  std::ostringstream md;
  md << "\n## Delay-compensating feedback (issue 15)\n\n" << kIntro << "\n\n";
  MarkdownTable summary(SummaryHeader());
  for (const auto& s : studies) summary.Row(SummaryRow(s));
  md << summary.Render() << "\n";
  MarkdownTable rows(EngagementHeader(studies));
  for (const auto& r : Rows(studies)) rows.Row(EngagementCells(r));
  md << rows.Render();
  return md.str();
}

void AddDelayCompensationSection(html::HtmlPage& page, const std::vector<sim::FeedbackStudy>& studies, int level) {
  page.Heading("Delay-compensating feedback (issue 15)", level);
  page.Paragraph(kIntro);
  auto cells = [](const std::vector<std::string>& texts) {
    std::vector<html::Cell> out;
    for (const auto& t : texts) out.emplace_back(t);
    return out;
  };
  std::vector<std::vector<html::Cell>> summary;
  for (const auto& s : studies) summary.push_back(cells(SummaryRow(s)));
  page.Table(SummaryHeader(), summary);

  html::Plot plot;
  plot.title = "End-stop speed against engagement time, every engaged gear";
  plot.x_label = "engagement time [ms]";
  plot.y_label = "sleeve speed at the end stop [m/s]";
  const html::MarkerShape shapes[] = {html::MarkerShape::kCircle, html::MarkerShape::kSquare, html::MarkerShape::kDiamond};
  int index = 0;
  for (const auto& s : studies) {
    std::vector<double> x, y;
    for (const auto& c : s.cases)
      for (const auto& e : c.engagements) {
        const Compared m = Of(e);
        if (m.engaged && std::isfinite(m.end_stop_m_per_s)) {
          x.push_back(m.engagement_s * 1e3);
          y.push_back(m.end_stop_m_per_s);
        }
      }
    plot.series.push_back(html::Markers(sim::FeedbackName(s.feedback), x, y, shapes[index % 3], html::PaletteColor(index)));
    ++index;
  }
  plot.horizontal_lines.push_back({0.4, "thesis ≈ 0.4 m/s"});
  plot.vertical_lines.push_back({400.0, "thesis ≈ 400 ms"});
  page.Figure(html::RenderSvg(plot), "Each marker is one engaged gear of one chapter-5 scenario; lower and further left "
                                     "is better.");
  std::vector<std::vector<html::Cell>> rows;
  for (const auto& r : Rows(studies)) rows.push_back(cells(EngagementCells(r)));
  page.Table(EngagementHeader(studies), rows);
}

}  // namespace dctsync::reports

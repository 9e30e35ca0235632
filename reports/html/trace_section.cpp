#include "reports/html/trace_section.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "reports/html/svg_plot.hpp"
#include "sim/config/input_error.hpp"

namespace dctsync::reports::html {
namespace {

constexpr std::size_t kMaxPoints = 3000;  // rows kept per plot (every n-th row beyond this)

/// A quantity recognised by the unit suffix of a column name.
struct Quantity {
  const char* suffix;
  const char* title;
  const char* axis;
  double scale;  // SI value -> plotted value
};

// Longest suffixes first, so "_m_per_s" is not taken for "_s" or "_m".
constexpr Quantity kQuantities[] = {
    {"_rad_per_s", "Input-shaft speed and slips", "ω [rad/s]", 1.0},
    {"_m_per_s", "Velocities", "v [m/s]", 1.0},
    {"_m", "Positions", "x [mm]", 1e3},
    {"_Pa", "Pressures", "p [bar]", 1e-5},
    {"_Nm", "Torques", "M [N·m]", 1.0},
    {"_N", "Forces", "F [N]", 1.0},
};

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

const Quantity* QuantityOf(const std::string& column) {
  for (const auto& q : kQuantities)
    if (EndsWith(column, q.suffix)) return &q;
  return nullptr;
}

// Every `stride`-th row index, and the last one.
std::vector<std::size_t> KeptRows(std::size_t count, std::size_t stride) {
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < count; i += stride) rows.push_back(i);
  if (count > 0 && rows.back() != count - 1) rows.push_back(count - 1);
  return rows;
}

std::vector<double> Pick(const std::vector<double>& values, const std::vector<std::size_t>& rows) {
  std::vector<double> out;
  for (const std::size_t r : rows) out.push_back(values[r]);
  return out;
}

Plot TimePlot(std::string title, std::string y_label) {
  Plot plot;
  plot.title = std::move(title);
  plot.x_label = "t [s]";
  plot.y_label = std::move(y_label);
  plot.height_px = 300;
  return plot;
}

}  // namespace

void AddTraceSection(HtmlPage& page, const CsvTable& trace, const std::string& file) {
  const auto t_column = trace.Column("t_s");
  if (!t_column || !trace.IsNumeric(*t_column)) throw config::InputError(file + ": no numeric t_s column");
  const std::size_t stride = std::max<std::size_t>(1, (trace.rows.size() + kMaxPoints - 1) / kMaxPoints);
  const std::vector<std::size_t> kept = KeptRows(trace.rows.size(), stride);
  const std::vector<double> t = Pick(trace.Numbers(*t_column), kept);

  std::vector<Plot> grouped;
  std::vector<const Quantity*> grouped_by;
  std::vector<Plot> discrete;
  for (std::size_t c = 0; c < trace.header.size(); ++c) {
    const std::string& name = trace.header[c];
    if (c == *t_column) continue;
    const Quantity* q = QuantityOf(name);
    if (q && trace.IsNumeric(c)) {
      auto it = std::find(grouped_by.begin(), grouped_by.end(), q);
      if (it == grouped_by.end()) {
        grouped.push_back(TimePlot(q->title, q->axis));
        grouped_by.push_back(q);
        it = grouped_by.end() - 1;
      }
      std::vector<double> y = Pick(trace.Numbers(c), kept);
      for (double& v : y) v *= q->scale;
      grouped[it - grouped_by.begin()].series.push_back(Line(name.substr(0, name.size() - std::string(q->suffix).size()), t, y));
      continue;
    }
    Plot plot = TimePlot(name, name);  // unitless: state, requests, modes
    plot.height_px = 220;
    Series s = Line(name, t, {});
    s.steps = true;
    if (trace.IsNumeric(c)) {
      s.y = Pick(trace.Numbers(c), kept);
    } else {  // text values as categories, numbered in order of appearance
      std::map<std::string, double> level;
      for (const std::size_t r : kept) {
        const std::string& v = trace.rows[r][c];
        const auto found = level.try_emplace(v, static_cast<double>(level.size()));
        if (found.second) plot.y_tick_labels.emplace_back(found.first->second, v);
        s.y.push_back(found.first->second);
      }
      plot.y_range = AxisRange{-0.5, static_cast<double>(level.size()) - 0.5};
    }
    plot.series.push_back(std::move(s));
    discrete.push_back(std::move(plot));
  }
  for (const auto& plot : grouped) page.Figure(RenderSvg(plot));
  for (const auto& plot : discrete) page.Figure(RenderSvg(plot));
  if (stride > 1)
    page.Paragraph("Plots show every " + std::to_string(stride) + "th of the " + std::to_string(trace.rows.size()) +
                   " trace rows.");
}

}  // namespace dctsync::reports::html

#include "reports/reproduction/reproduction_report.hpp"

#include <algorithm>
#include <sstream>

#include "reports/io/envelope.hpp"
#include "reports/io/markdown.hpp"

namespace dctsync::reports {

config::Json ReproductionJson(const std::vector<sim::ReproductionRow>& rows, const config::Config& config) {
  config::Json out = Envelope(config);
  config::Json list = config::Json::array();
  for (const auto& r : rows)
    list.push_back({{"id", r.id},
                    {"quantity", r.quantity},
                    {"unit", r.unit},
                    {"thesis", r.thesis ? config::Json(*r.thesis) : config::Json(r.thesis_text)},
                    {"ours", OrNull(r.ours)},
                    {"tolerance", r.tolerance},
                    {"pass", r.pass},
                    {"measured", r.measured}});
  out["rows"] = list;
  out["all_pass"] = std::all_of(rows.begin(), rows.end(), [](const auto& r) { return r.pass; });
  return out;
}

std::string ReproductionMarkdown(const std::vector<sim::ReproductionRow>& rows) {
  const auto passed = std::count_if(rows.begin(), rows.end(), [](const auto& r) { return r.pass; });
  std::ostringstream md;
  md << "# dctsync reproduce — the thesis' results, row by row\n\n"
     << passed << " of " << rows.size() << " rows pass. Row ids are those of REFERENCE.md; qualitative rows are "
     << "decided by the measured numbers shown.\n\n";
  MarkdownTable table({"id", "quantity", "thesis", "ours", "tolerance", "result", "measured"});
  for (const auto& r : rows)
    table.Row({r.id, r.quantity + (r.unit.empty() ? "" : " [" + r.unit + "]"),
               r.thesis ? FormatSignificant(*r.thesis, 4) : r.thesis_text,
               r.ours ? FormatSignificant(*r.ours, 4) : "—", r.tolerance, r.pass ? "pass" : "**FAIL**", r.measured});
  md << table.Render();
  return md.str();
}

}  // namespace dctsync::reports

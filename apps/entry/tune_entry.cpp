#include <cmath>

#include "apps/entry/entry_points.hpp"
#include "reports/tune/gain_table.hpp"
#include "reports/tune/gain_table_header.hpp"
#include "reports/tune/tune_html.hpp"
#include "reports/tune/tune_json.hpp"
#include "sim/config/format.hpp"

namespace dctsync::apps {
namespace {

using config::FormatNumber;

// The closing lines: each point's solve, the run's speed, then each point's validation.
std::vector<std::string> TuneMessages(const optimize::TuneResult& result, const std::filesystem::path& folder,
                                      bool& regressed) {
  std::vector<std::string> lines;
  for (const auto& p : result.points)
    lines.push_back("dctsync tune: " + p.summary.algorithm + " " + std::string(optimize::ToString(p.summary.status)) +
                    ": objective " + FormatNumber(p.baseline.objective, 6) + " (baseline) -> " +
                    FormatNumber(p.tuned.objective, 6) + (p.tuned_usable ? "" : " (NOT usable: see tune.json)") + ", " +
                    std::to_string(p.summary.evaluations) + " evaluations");
  lines.push_back("dctsync tune: " + std::to_string(result.evaluations) + " evaluations in " +
                  FormatNumber(result.wall_s, 3) + " s (" +
                  FormatNumber(result.evaluations / std::max(result.wall_s, 1e-9), 3) + " per s); wrote " +
                  (folder / "gain_table.md").string() + ", gain_table.h, tuned_config.json, tune.json, tune.html");
  regressed = false;
  for (const auto& p : result.points) {
    const auto& v = p.validation;
    lines.push_back("dctsync tune: validation on " + std::to_string(v.cases.size()) + " held-out cases: mean objective " +
                    FormatNumber(v.baseline_mean_objective, 6) + " (baseline) -> " +
                    FormatNumber(v.tuned_mean_objective, 6) + ", " +
                    std::to_string(v.tuned_aggregate.cases_engaged_cleanly) + " engaged cleanly (baseline " +
                    std::to_string(v.baseline_aggregate.cases_engaged_cleanly) + ")");
    for (const auto& name : v.regressions) {
      std::string line = "dctsync tune: FAILED validation case " + name +
                         ": the tuned controller does worse than the baseline there";
      for (const auto& l : v.lost_reruns)
        if (l.name == name)
          line += "; run to " + FormatNumber(l.duration_s, 4) + " s, " +
                  (l.after_end_s ? "its last gear engages " + FormatNumber(std::round(1e4 * *l.after_end_s) / 10.0) +
                                       " ms after the case's end"
                                 : std::string("a gear still does not engage"));
      lines.push_back(line + " (see tune.json validation)");
    }
    regressed = regressed || !v.regressions.empty();
  }
  return lines;
}

}  // namespace

RunOutput RunTuneCommand(const config::ConfigRequest& request, const std::filesystem::path& folder,
                         const TuneProgressFactory& progress) {
  const auto base = ResolveRequest(request).config;
  const optimize::CaseResolver resolve = [&](const std::optional<std::string>& scenario,
                                             const std::vector<std::string>& extra_sets) {
    config::ConfigRequest at = request;
    at.scenario_name = scenario;
    at.sets.insert(at.sets.end(), extra_sets.begin(), extra_sets.end());
    return ResolveRequest(at).config;
  };
  const auto result = optimize::RunTune(base, resolve, progress ? progress(base) : optimize::TuneProgressCallback{});
  const auto json = reports::TuneJson(result, base);
  const auto gain_table = reports::GainTableJson(result, base);
  const std::string version = json.at("dctsync_version").get<std::string>();
  RunOutput output;
  output.files = {{"gain_table.csv", reports::GainTableCsv(result)},
                  {"gain_table.md", reports::GainTableMarkdown(result)},
                  {"gain_table.h", reports::GainTableHeader(result, version)},
                  {"tune.html", reports::TuneHtml(json, gain_table)}};
  output.documents = {{"tune.json", json},
                      {"gain_table.json", gain_table},
                      {"tuned_config.json", reports::TunedConfigJson(result.points.front())}};
  bool regressed = false;
  output.messages = TuneMessages(result, folder, regressed);
  output.status = result.AllUsable() && !regressed ? kSuccess : kResultFailure;
  return output;
}

}  // namespace dctsync::apps

#include "apps/entry/entry_points.hpp"
#include "optimize/sweep/merge.hpp"
#include "reports/html/csv_table.hpp"
#include "reports/sweep/sweep_html.hpp"
#include "reports/sweep/sweep_summary.hpp"
#include "sim/config/format.hpp"
#include "sim/config/input_limits.hpp"
#include "sim/config/json_text.hpp"

namespace dctsync::apps {
namespace {

namespace sw = optimize::sweep;

// Writes summary.json and sweep.html from results.csv as it is on disk; returns the closing line and status.
RunOutput Finish(const std::filesystem::path& folder, const config::Json& config, const reports::SweepTiming& timing) {
  const auto results = reports::html::ParseCsv(config::ReadInputFile(folder / sw::kResultsFile), (folder / sw::kResultsFile).string());
  const config::Json summary = reports::SweepSummaryJson(results, config, timing);
  reports::WriteOutputs(folder, {{"summary.json", config::JsonText(summary)}, {"sweep.html", reports::SweepHtml(results, summary)}});
  RunOutput output;
  output.messages.push_back("dctsync sweep: " + std::to_string(summary.at("cases").get<std::size_t>()) + " cases, " +
                            std::to_string(summary.at("failed").get<std::size_t>()) + " failed, " +
                            config::FormatNumber(summary.at("cases_per_s").get<double>(), 4) + " cases/s; wrote " +
                            (folder / sw::kResultsFile).string() + ", summary.json, sweep.html");
  output.status = summary.at("failed").get<std::size_t>() > 0 ? kResultFailure : kSuccess;
  return output;
}

}  // namespace

RunOutput RunSweepCommand(const config::ConfigRequest& request, const std::filesystem::path& folder,
                          const sw::SweepRunOptions& options) {
  const sw::SweepSetup setup = sw::PrepareSweep(request);
  const sw::SweepRunSummary done = sw::RunSweep(setup, folder, options, reports::WriteFileAtomically);
  if (!done.writer) return {};
  return Finish(folder, config::WriteJson(setup.base), {done.wall_s, done.run_cases});
}

RunOutput RunSweepMerge(const std::vector<std::filesystem::path>& shards, const std::filesystem::path& folder) {
  sw::MergeShards(shards, folder, reports::WriteFileAtomically);
  reports::SweepTiming timing;  // the shards ran side by side: the longest one's wall time
  for (const auto& shard : shards)
    if (std::filesystem::is_regular_file(shard / "summary.json")) {
      const auto s = config::ParseJsonText(config::ReadInputFile(shard / "summary.json"), (shard / "summary.json").string());
      timing.wall_s = std::max(timing.wall_s, s.value("wall_s", 0.0));
      timing.cases_run += s.value("cases_run", std::size_t{0});
    }
  const auto run = config::ParseJsonText(config::ReadInputFile(folder / sw::kRunFile), (folder / sw::kRunFile).string());
  return Finish(folder, run.at("config"), timing);
}

}  // namespace dctsync::apps

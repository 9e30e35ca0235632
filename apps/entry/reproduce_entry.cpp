#include "apps/entry/entry_points.hpp"
#include "reports/reproduction/delay_compensation_report.hpp"
#include "reports/reproduction/reproduction_report.hpp"

namespace dctsync::apps {

RunOutput RunReproduceCommand(const config::ConfigRequest& request, const std::filesystem::path& folder) {
  const auto base = ResolveRequest(request);
  const auto at_scenario = [&](const std::string& scenario) {
    config::ConfigRequest with_scenario = request;
    with_scenario.scenario_name = scenario;
    return ResolveRequest(with_scenario).config;
  };
  const auto rows = sim::RunReproduction(base.config, at_scenario);
  const auto studies = sim::RunDelayCompensation(sim::ChapterFiveScenarios(), at_scenario);
  auto json = reports::ReproductionJson(rows, base.config);
  json["delay_compensation"] = reports::DelayCompensationJson(studies);
  RunOutput output;
  output.files = {{"reproduction.md", reports::ReproductionMarkdown(rows) + reports::DelayCompensationMarkdown(studies)},
                  {"reproduction.html", reports::ReproductionHtml(rows, studies)}};
  output.documents = {{"reproduction.json", std::move(json)}};
  std::size_t failed = 0;
  for (const auto& r : rows) failed += r.pass ? 0 : 1;
  output.messages.push_back("dctsync reproduce: " + std::to_string(rows.size() - failed) + " of " +
                            std::to_string(rows.size()) + " rows pass; wrote " + (folder / "reproduction.md").string());
  output.status = failed == 0 ? kSuccess : kResultFailure;
  return output;
}

}  // namespace dctsync::apps

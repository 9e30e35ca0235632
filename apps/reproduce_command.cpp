// `dctsync reproduce`: every docs/reference.md row, the thesis' figure beside ours.

#include <iostream>
#include <memory>

#include "apps/cli_common.hpp"
#include "reports/io/atomic_file.hpp"
#include "reports/reproduction/delay_compensation_report.hpp"
#include "reports/reproduction/reproduction_report.hpp"

namespace dctsync::apps {

void RegisterReproduceCommand(CLI::App& app, CommandBody& selected) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* command = app.add_subcommand(
      "reproduce", "Run the design analysis and the chapter-5 scenarios; compare with the thesis row by row");
  AddCommonOptions(*command, *options);
  command->callback([options, &selected] {
    selected = [options] {
      const auto base = LoadConfig(*options);
      const auto rows = sim::RunReproduction(
          base.config, [&](const std::string& scenario) { return LoadConfig(*options, scenario).config; });
      const auto studies = sim::RunDelayCompensation(
          sim::ChapterFiveScenarios(), [&](const std::string& scenario) { return LoadConfig(*options, scenario).config; });
      auto json = reports::ReproductionJson(rows, base.config);
      json["delay_compensation"] = reports::DelayCompensationJson(studies);
      const auto folder = OutputFolder(*options, "reproduce");
      reports::WriteOutputs(folder, {{"reproduction.json", json.dump(2) + "\n"},
                                     {"reproduction.md", reports::ReproductionMarkdown(rows) +
                                                             reports::DelayCompensationMarkdown(studies)},
                                     {"reproduction.html", reports::ReproductionHtml(rows, studies)}});
      int failed = 0;
      for (const auto& r : rows) failed += r.pass ? 0 : 1;
      std::cerr << "dctsync reproduce: " << rows.size() - failed << " of " << rows.size() << " rows pass; wrote "
                << (folder / "reproduction.md").string() << "\n";
      return failed == 0 ? kSuccess : kResultFailure;
    };
  });
}

}  // namespace dctsync::apps

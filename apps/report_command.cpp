// `dctsync report`: index.html over whatever result files are in --out DIR.

#include <iostream>
#include <memory>

#include "apps/cli_common.hpp"
#include "reports/html/index_page.hpp"
#include "reports/io/atomic_file.hpp"

namespace dctsync::apps {

void RegisterReportCommand(CLI::App& app, CommandBody& selected) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* command = app.add_subcommand(
      "report", "Write index.html (self-contained, with plots) over the result files in --out DIR");
  AddCommonOptions(*command, *options);
  command->callback([options, &selected] {
    selected = [options] {
      LoadConfig(*options);  // --config/--set are accepted like everywhere and checked, but unused
      const auto folder = OutputFolder(*options, "report");
      const std::string index = reports::html::IndexHtml(folder);
      reports::WriteOutputs(folder, {{"index.html", index}});
      std::cerr << "dctsync report: wrote " << (folder / "index.html").string() << "\n";
      return kSuccess;
    };
  });
}

}  // namespace dctsync::apps

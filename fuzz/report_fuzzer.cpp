// The result files `dctsync report` reads back (IndexHtml, as the command): byte 0 chooses which
// file the rest of the input is; a tune.json may also sit in a run folder below (tune comparison).
// Bad files are an InputError; any other exception or a sanitizer report is a finding.

#include <fstream>
#include <iterator>

#include "fuzz/fuzz_target.hpp"
#include "reports/html/index_page.hpp"
#include "sim/config/input_error.hpp"

DCTSYNC_FUZZ_TARGET(report) {
  using namespace dctsync;
  static const char* const kFiles[] = {"design.json",    "metrics.json", "trace.csv",   "reproduction.json", "tune.json",
                                       "gain_table.json", "summary.json", "results.csv", "run_a/tune.json"};
  if (size == 0) return 0;
  const auto folder = fuzz::ScratchFolder();
  const std::filesystem::path file = folder / kFiles[data[0] % std::size(kFiles)];
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << fuzz::AsText(data + 1, size - 1);
  try {
    reports::html::IndexHtml(folder);
  } catch (const config::InputError&) {
  }
  return 0;
}

// The sweep resume state: sweep_run.json and results.csv of an interrupted run, read with
// --resume semantics (ResultsAppender, as `dctsync sweep --resume`). Property: the folder is
// either refused (InputError) or kept as a prefix of results.csv that ends on a whole case, each
// kept row numbered as the case order puts it.
//
// Input: sweep_run.json, a line "====", then results.csv; without that line the input is
// results.csv and sweep_run.json is the one the sweep itself writes. A results.csv starting with
// '+' gets the run's own header in place of the '+'.

#include <fstream>
#include <iterator>

#include "fuzz/fuzz_target.hpp"
#include "optimize/sweep/results_file.hpp"
#include "optimize/sweep/sweep_case.hpp"

namespace {

using namespace dctsync;
namespace sw = optimize::sweep;

// A two-scenario grid of three cases: the identity a resumed folder must match.
const sw::SweepSetup& Setup() {
  static const sw::SweepSetup setup = [] {
    config::ConfigRequest request;
    request.sets = {R"(sweep={"mode": "grid", "scenarios": ["normal", "cold_positive_slip"], "axes": [{"path": "plant.fork.mass_kg", "values": [0.2, 0.3, 0.4]}]})"};
    return sw::PrepareSweep(request);
  }();
  return setup;
}

void WriteFile(const std::filesystem::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

DCTSYNC_FUZZ_TARGET(sweep_resume) {
  const sw::SweepSetup& setup = Setup();
  const sw::RunIdentity identity = sw::RunIdentity::Of(setup, {});
  std::string header;
  for (const auto& c : identity.columns) header.append(header.empty() ? "" : ",").append(c);
  header += "\n";
  std::string input = fuzz::AsText(data, size), run_file = identity.ToJson(config::WriteJson(setup.base)).dump(2) + "\n";
  if (const auto split = input.find("\n====\n"); split != std::string::npos) {
    run_file = input.substr(0, split + 1);
    input.erase(0, split + 6);
  }
  if (!input.empty() && input.front() == '+') input = header + input.substr(1);
  const auto folder = fuzz::ScratchFolder();
  WriteFile(folder / sw::kRunFile, run_file);
  WriteFile(folder / sw::kResultsFile, input);
  std::size_t kept = 0;
  try {
    const sw::ResultsAppender appender(folder, identity, setup.base, true, WriteFile);
    kept = appender.kept_cases();
  } catch (const config::InputError&) {
    return 0;
  }
  const std::string now = ReadFile(folder / sw::kResultsFile);
  if (kept == 0) {
    fuzz::Require(now == header, "a resume that keeps nothing must start results.csv afresh");
    return 0;
  }
  fuzz::Require(input.compare(0, now.size(), now) == 0, "the kept results.csv is not a prefix of the interrupted one");
  std::size_t rows = 0, at = header.size();
  for (std::size_t nl; (nl = now.find('\n', at)) != std::string::npos; at = nl + 1, ++rows)
    fuzz::Require(now.compare(at, std::to_string(rows / 2).size() + 1, std::to_string(rows / 2) + ",") == 0,
                  "kept row " + std::to_string(rows) + " is not of case " + std::to_string(rows / 2));
  fuzz::Require(at == now.size() && rows == 2 * kept, "the kept rows are not " + std::to_string(kept) + " whole cases");
  return 0;
}

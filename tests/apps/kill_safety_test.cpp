// Kill safety: tune, sweep, reproduce and report killed with SIGKILL at seeded random instants
// (57 kills in all) leave only complete files in their output folder (every JSON parses, every
// CSV, Markdown, HTML and C file ends where its writer ends it; an append-only results.csv may
// end in a torn row, which --resume cuts), and the killed sweep, resumed, writes the bytes of an
// uninterrupted run. Atomic writers' temporaries (NAME.tmp-PID) are not result files and are
// skipped: a kill between their creation and their rename leaves them behind.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/apps/run_dctsync.hpp"

namespace dctsync::testing {
namespace {

namespace fs = std::filesystem;

constexpr std::uint32_t kSeed = 20261224;

bool EndsWith(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

// Checks that every result file in `folder` is complete; returns how many were checked.
int ExpectCompleteFiles(const fs::path& folder, const std::string& context) {
  int checked = 0;
  std::error_code error;
  for (const auto& entry : fs::recursive_directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file() || name.find(".tmp-") != std::string::npos) continue;
    const std::string text = ReadText(entry.path().string());
    const std::string ext = entry.path().extension().string();
    ++checked;
    if (ext == ".json") {
      EXPECT_TRUE(nlohmann::json::accept(text)) << context << ": " << entry.path() << " does not parse";
    } else if (ext == ".html") {
      EXPECT_TRUE(EndsWith(text, "</html>\n")) << context << ": " << entry.path() << " is cut short";
    } else if (name == "results.csv") {  // appended row by row: whole rows of the header's width
      const std::size_t header_end = text.find('\n');
      EXPECT_NE(header_end, std::string::npos) << context << ": results.csv has no header";
      if (header_end == std::string::npos) continue;
      const auto width = std::count(text.begin(), text.begin() + static_cast<long>(header_end), ',');
      std::size_t at = header_end + 1;
      for (std::size_t nl; (nl = text.find('\n', at)) != std::string::npos; at = nl + 1)
        EXPECT_EQ(std::count(text.begin() + static_cast<long>(at), text.begin() + static_cast<long>(nl), ','), width)
            << context << ": a row of results.csv of another width";
    } else {
      EXPECT_TRUE(!text.empty() && text.back() == '\n') << context << ": " << entry.path() << " is cut short";
    }
  }
  return checked;
}

// Runs `arguments` once to completion and returns its wall time.
double TimeOf(const std::vector<std::string>& arguments) {
  const auto start = std::chrono::steady_clock::now();
  const RunResult r = RunDctsync(arguments);
  EXPECT_LE(r.status, 1) << r.err;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Kills `arguments` `kills` times, each at a uniform instant of its uninterrupted wall time,
// checking the folder after each kill; `fresh`: the folder is removed after the timing run.
// Returns how many runs the signal ended.
int KillRepeatedly(const std::vector<std::string>& arguments, const fs::path& folder, int kills, std::mt19937& random,
                   bool fresh = true) {
  const double full_s = TimeOf(arguments);
  if (fresh) fs::remove_all(folder);
  int killed = 0;
  for (int k = 0; k < kills; ++k) {
    const double at_s = std::uniform_real_distribution<double>(0.0, full_s)(random);
    const int pid = StartDctsync(arguments);
    std::this_thread::sleep_for(std::chrono::duration<double>(at_s));
    killed += KillDctsync(pid);
    ExpectCompleteFiles(folder, arguments.front() + " killed at " + std::to_string(at_s) + " s of " + std::to_string(full_s));
  }
  return killed;
}

TEST(KillSafety, KilledCommandsLeaveOnlyCompleteFilesAndTheSweepResumesToTheSameBytes) {
  std::mt19937 random(kSeed);
  const std::string dir = MakeTempFolder("dctsync_kill");
  const std::string sweep_config = dir + "/sweep.json";
  WriteText(sweep_config, R"({"seed": 5, "sweep": {"mode": "monte_carlo", "cases": 40, "analysis": "closed_loop",
    "scenarios": ["normal"], "axes": [{"path": "scenario.truth.factors.cone_friction", "factor_min": 0.8, "factor_max": 1.2}]}})");
  int killed = 0, kills = 0;

  // The sweep: killed 20 times, each run resuming the previous one's folder, then finished.
  const std::vector<std::string> sweep = {"sweep", "--config", sweep_config, "--jobs", "1"};
  auto with_out = [](std::vector<std::string> args, const std::string& out) {
    args.insert(args.end(), {"--out", out});
    return args;
  };
  ASSERT_LE(RunDctsync(with_out(sweep, dir + "/sweep_reference")).status, 1);
  const std::string reference = ReadText(dir + "/sweep_reference/results.csv");
  auto resumed = with_out(sweep, dir + "/sweep_killed");
  resumed.push_back("--resume");
  killed += KillRepeatedly(resumed, dir + "/sweep_killed", 20, random);
  kills += 20;
  const RunResult finish = RunDctsync(resumed);
  ASSERT_LE(finish.status, 1) << finish.err;
  EXPECT_EQ(ReadText(dir + "/sweep_killed/results.csv"), reference);

  // A small tune, reproduce, and report over the tune's folder.
  const std::vector<std::string> tune = {"tune", "--max-evals", "8", "--set", "tune.scenarios=[\"normal\"]",
                                         "--set", "tune.monte_carlo_draws=0", "--set", "tune.ensemble=1",
                                         "--set", "tune.validation_draws=1", "--set", "tune.selection_draws=0",
                                         "--set", "tune.screening_draws=0", "--set", "tune.generation_rounds=0",
                                         "--set", "tune.line_scan_points=0", "--out", dir + "/tune"};
  killed += KillRepeatedly(tune, dir + "/tune", 15, random);
  kills += 15;
  killed += KillRepeatedly({"reproduce", "--out", dir + "/reproduce"}, dir + "/reproduce", 10, random);
  kills += 10;
  ASSERT_LE(RunDctsync(tune).status, 1);
  killed += KillRepeatedly({"report", "--out", dir + "/tune"}, dir + "/tune", 12, random, false);
  kills += 12;
  EXPECT_GE(kills, 50);
  // Most instants fall before the end; a kill after it checks the finished folder instead.
  EXPECT_GE(killed, kills / 2) << killed << " of " << kills << " kills ended a running command";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dctsync::testing

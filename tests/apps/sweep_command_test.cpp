// `dctsync sweep` as a user runs it: the same bytes for any --jobs, shards merged and MPI ranks;
// killed with SIGKILL and resumed, the same bytes again; bad sweeps exit 2 before any case runs.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/apps/run_dctsync.hpp"

namespace dctsync::testing {
namespace {

namespace fs = std::filesystem;

// 1000 Monte Carlo draws of the normal scenario's truth (delay and μ_cone ±30 %), closed loop.
constexpr const char* kMonteCarlo = R"({"seed": 11, "sweep": {"mode": "monte_carlo", "cases": 1000,
  "analysis": "closed_loop", "scenarios": ["normal"],
  "axes": [{"path": "scenario.truth.factors.actuator_delay", "factor_min": 0.7, "factor_max": 1.3},
           {"path": "scenario.truth.factors.cone_friction", "factor_min": 0.7, "factor_max": 1.3}]}})";

struct Study {
  std::string dir, config;
  Study() : dir(MakeTempFolder("sweep_study")), config(dir + "/sweep.json") { WriteText(config, kMonteCarlo); }
  ~Study() { fs::remove_all(dir); }
  RunResult Run(const std::string& out, std::vector<std::string> extra = {}) const {
    std::vector<std::string> args = {"sweep", "--config", config, "--out", dir + "/" + out};
    args.insert(args.end(), extra.begin(), extra.end());
    return RunDctsync(args);
  }
  std::string Results(const std::string& out) const { return ReadText(dir + "/" + out + "/results.csv"); }
};

const Study& MonteCarlo() {
  static const Study study;
  static const bool once = [] {
    const RunResult r = study.Run("jobs1", {"--jobs", "1"});
    EXPECT_LE(r.status, 1) << r.err;
    return true;
  }();
  (void)once;
  return study;
}

std::size_t Lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

TEST(SweepCommand, TheSameBytesForAnyJobsAndForShardsMerged) {
  const Study& s = MonteCarlo();
  const std::string reference = s.Results("jobs1");
  ASSERT_EQ(Lines(reference), 1001u);
  EXPECT_LE(s.Run("jobs2", {"--jobs", "2"}).status, 1);
  EXPECT_EQ(s.Results("jobs2"), reference);
  EXPECT_LE(s.Run("shard0", {"--shard", "0/2"}).status, 1);
  EXPECT_LE(s.Run("shard1", {"--shard", "1/2", "--jobs", "1"}).status, 1);
  EXPECT_NE(s.Results("shard0"), reference);
  const RunResult merged =
      RunDctsync({"sweep", "--merge", s.dir + "/shard1", s.dir + "/shard0", "--out", s.dir + "/merged"});
  EXPECT_LE(merged.status, 1) << merged.err;
  EXPECT_EQ(s.Results("merged"), reference);
  // summary.json counts what results.csv holds and carries the seed; sweep.html is there.
  const auto summary = nlohmann::json::parse(ReadText(s.dir + "/merged/summary.json"));
  EXPECT_EQ(summary["cases"], 1000);
  EXPECT_EQ(summary["seed"], 11);
  EXPECT_EQ(summary["completed"].get<int>() + summary["failed"].get<int>(), 1000);
  const auto& sync = summary["metrics"]["positive.sync_time_s"];
  EXPECT_LE(sync["min"].get<double>(), sync["p05"].get<double>());
  EXPECT_LE(sync["p05"].get<double>(), sync["p50"].get<double>());
  EXPECT_LE(sync["p95"].get<double>(), sync["max"].get<double>());
  EXPECT_TRUE(fs::exists(s.dir + "/merged/sweep.html"));
}

TEST(SweepCommand, MpirunWithThreeRanksGivesTheSameBytes) {
  const char* exe = std::getenv("DCTSYNC_MPI_EXE");
  if (!exe || !fs::exists(exe)) GTEST_SKIP() << "DCTSYNC_MPI_EXE not set (scripts/test.sh builds the MPI variant and sets it)";
  const Study& s = MonteCarlo();
  const std::string command = "mpirun --allow-run-as-root --oversubscribe -np 3 " + std::string(exe) + " sweep --config " +
                              s.config + " --jobs 1 --out " + s.dir + "/mpi > " + s.dir + "/mpi.log 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) <= 1) << ReadText(s.dir + "/mpi.log");
  EXPECT_EQ(s.Results("mpi"), s.Results("jobs1"));
}

// Starts `dctsync sweep` and kills it with SIGKILL once results.csv holds at least `rows` lines.
void KillAfter(const Study& s, const std::string& out, std::size_t rows, bool resume) {
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr)) ::_exit(126);
    std::string exe = DCTSYNC_EXE;
    std::vector<std::string> args = {exe, "sweep", "--config", s.config, "--out", s.dir + "/" + out, "--jobs", "1"};
    if (resume) args.push_back("--resume");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (Lines(s.Results(out)) < rows && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed at " << rows << " rows";
}

TEST(SweepCommand, KilledTwiceAndResumedItWritesTheUninterruptedBytes) {
  const Study& s = MonteCarlo();
  KillAfter(s, "killed", 150, false);
  const std::size_t first = Lines(s.Results("killed"));
  KillAfter(s, "killed", 600, true);  // the resumed run is killed too, later
  const std::size_t second = Lines(s.Results("killed"));
  EXPECT_LT(first, second);
  EXPECT_LT(second, 1001u);
  const RunResult r = s.Run("killed", {"--resume"});
  EXPECT_LE(r.status, 1) << r.err;
  EXPECT_EQ(s.Results("killed"), s.Results("jobs1"));
  // A changed configuration is not resumed onto these results.
  const RunResult changed = s.Run("killed", {"--resume", "--set", "seed=12"});
  EXPECT_EQ(changed.status, 2);
  EXPECT_NE(changed.err.find("--resume of a different run"), std::string::npos) << changed.err;
  EXPECT_EQ(s.Results("killed"), s.Results("jobs1"));
}

TEST(SweepCommand, BadSweepsExitTwoBeforeAnyCaseNamingFieldValueAndRule) {
  const std::string dir = MakeTempFolder("sweep_bad");
  const std::string axis = R"({"path": "plant.hydraulics.delay_s", "values": [0.005, 0.006]})";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--set", R"(sweep.axes=[{"path": "plant.hydrualics.delay_s", "values": [1]}])"}, "did you mean 'plant.hydraulics.delay_s'"},
      {{"--set", R"(sweep.axes=[{"path": "scenario.description", "values": [1]}])"}, "must be a numeric leaf"},
      {{"--set", R"(sweep.axes=[{"path": "plant.fork.mass_kg", "min": 0.5, "max": 0.2, "count": 3}])"},
       "sweep.axes[0].min = 0.5; must be < max (0.2)"},
      {{"--set", R"(sweep.axes=[{"path": "plant.fork.mass_kg", "values": []}])"}, "sweep.axes[0].values: is empty"},
      {{"--set", "sweep.mode=\"monte_carlo\"", "--set", "sweep.cases=0", "--set", "sweep.axes=[" + axis + "]"}, "sweep.cases = 0"},
      {{}, "sweep.axes: no axes"},
      {{"--set", "sweep.axes=[" + axis + "]", "--shard", "2/2"}, "--shard 2/2: shard index 2 is out of range"},
      {{"--set", "sweep.axes=[" + axis + "]", "--shard", "x"}, "--shard x: expected I/N"},
      {{"--set", "sweep.axes=[" + axis + "]", "--set", "sweep.scenarios=[\"nromal\"]"}, "unknown scenario"},
  };
  for (const auto& [args, named] : cases) {
    std::vector<std::string> all = {"sweep", "--out", dir + "/out"};
    all.insert(all.end(), args.begin(), args.end());
    const RunResult r = RunDctsync(all);
    EXPECT_EQ(r.status, 2) << named << "\n" << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/out")) << named;
  }
  // Shards of different configurations are not merged.
  const std::string set = "sweep.axes=[" + axis + "]";
  ASSERT_EQ(RunDctsync({"sweep", "--set", set, "--set", "sweep.analysis=\"margins\"", "--shard", "0/2", "--out", dir + "/a"}).status, 0);
  ASSERT_EQ(RunDctsync({"sweep", "--set", set, "--set", "sweep.analysis=\"margins\"", "--set", "seed=3", "--shard", "1/2",
                        "--out", dir + "/b"}).status, 0);
  const RunResult merge = RunDctsync({"sweep", "--merge", dir + "/a", dir + "/b", "--out", dir + "/m"});
  EXPECT_EQ(merge.status, 2);
  EXPECT_NE(merge.err.find("not a shard of the same sweep"), std::string::npos) << merge.err;
  const RunResult missing = RunDctsync({"sweep", "--merge", dir + "/a", "--out", dir + "/m"});
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("shard 1/2 is missing"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(dir + "/m/results.csv"));
  fs::remove_all(dir);
}

TEST(SweepCommand, FailedCasesAreRowsCountedInTheSummaryAndExitOne) {
  const std::string dir = MakeTempFolder("sweep_failed");
  const RunResult r = RunDctsync({"sweep", "--out", dir, "--set", "sweep.analysis=\"margins\"", "--set",
                                  R"(sweep.axes=[{"path": "scenario.truth.factors.actuator_delay", "values": [1, 5]}])"});
  EXPECT_EQ(r.status, 1) << r.err;
  const auto summary = nlohmann::json::parse(ReadText(dir + "/summary.json"));
  EXPECT_EQ(summary["cases"], 2);
  EXPECT_EQ(summary["failed"], 1);
  EXPECT_EQ(summary["status_counts"]["unstable_loop"], 1);
  EXPECT_NE(ReadText(dir + "/results.csv").find("1,normal,5,unstable_loop,"), std::string::npos);
  // `dctsync report` over the folder shows the same study.
  ASSERT_EQ(RunDctsync({"report", "--out", dir}).status, 0);
  const std::string index = ReadText(dir + "/index.html");
  EXPECT_NE(index.find("Sweep results (results.csv)"), std::string::npos);
  EXPECT_NE(index.find("unstable_loop"), std::string::npos);
  EXPECT_EQ(index.find("not reported"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dctsync::testing

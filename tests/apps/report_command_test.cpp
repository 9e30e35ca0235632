// `dctsync report`: index.html over the result files in --out DIR; bad input exits 2 and writes nothing.

#include <filesystem>
#include <regex>

#include <gtest/gtest.h>

#include "tests/apps/run_dctsync.hpp"

namespace dctsync::testing {
namespace {

namespace fs = std::filesystem;

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The output `name` of a short real `dctsync tune` run (made once: tune.json has too many parts to
// write by hand).
std::string TuneOutput(const std::string& name) {
  static const std::string dir = [] {
    const std::string out = MakeTempFolder("report_tune");
    const RunResult r = RunDctsync({"tune", "--out", out, "--max-evals", "6", "--set", "tune.scenarios=[\"normal\"]",
                                    "--set", "tune.monte_carlo_draws=0", "--set", "tune.line_scan_points=2",
                                    "--set", "tune.validation_draws=4"});
    EXPECT_LE(r.status, 1) << r.err;
    return out;
  }();
  return ReadText(dir + "/" + name);
}

// Small result files in the formats of docs/formats.md (hand-made but for the tune outputs).
void WriteFixtures(const std::string& dir) {
  WriteText(dir + "/metrics.json", R"({"dctsync_version": "0.1.0", "status": "ok", "scenario": "normal",
    "engagements": [{"gear": "positive", "engaged": true, "sync_time_s": 0.081, "peak_sync_force_N": 812.5}],
    "max_pressure_Pa": 1.2e6, "config": {"seed": 1}})");
  WriteText(dir + "/trace.csv",
            "t_s,state,gear_request,fork_position_m,sleeve_position_m,sleeve_velocity_m_per_s,p1_Pa,p2_Pa,"
            "actuator_force_N,sync_force_N,slip_rad_per_s,sync_torque_Nm\n"
            "0,neutral,1,0,0,0,0,0,0,0,300,0\n"
            "0.01,transport,1,0.001,0.0009,0.1,2e5,0,150,0,290,0\n"
            "0.02,sync,1,0.004,0.0039,0.02,5e5,1e5,400,380,150,12\n"
            "0.03,engaged,1,0.008,0.0079,0,6e5,1e5,0,0,0,0\n");
  WriteText(dir + "/reproduction.json", R"({"rows": [
    {"id": "T1", "quantity": "k_max PID", "unit": "-", "thesis": 3.1e4, "ours": 3.135e4, "tolerance": "5 %", "pass": true},
    {"id": "F7", "quantity": "sync time <b>", "unit": "s", "thesis": 0.08, "ours": 0.11, "tolerance": "10 %", "pass": false}],
    "all_pass": false})");
  for (const char* name : {"tune.json", "gain_table.json"}) WriteText(dir + "/" + name, TuneOutput(name));
  WriteText(dir + "/results.csv",
            "case,plant.hydraulics.delay_s,scenario.oil_temperature_C,status,positive.sync_time_s,"
            "positive.sleeve_speed_at_sync_m_per_s\n"
            "0,0.005,20,ok,0.08,0.11\n1,0.007,20,ok,0.09,0.13\n2,0.005,80,failed,,\n3,0.007,80,ok,0.07,0.12\n");
  WriteText(dir + "/summary.json", R"({"cases": 4, "completed": 3, "failed": 1, "seed": 7, "wall_s": 1.25})");
}

TEST(ReportCommand, IndexOverHandMadeResultFiles) {
  const std::string dir = MakeTempFolder("report_fixtures");
  WriteFixtures(dir);
  WriteText(dir + "/notes.txt", "not a result file");
  const RunResult r = RunDctsync({"report", "--out", dir});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string html = ReadText(dir + "/index.html");
  for (const char* heading : {"Simulation metrics (metrics.json)", "Simulation trace (trace.csv)",
                              "Reproduction of the thesis (reproduction.json)", "Tuning (tune.json)",
                              "Gain table (gain_table.json)", "Sweep summary (summary.json)",
                              "Sweep results (results.csv)"})
    EXPECT_NE(html.find(std::string(heading) + "</a>"), std::string::npos) << heading;  // in the contents
  // Trace: positions, velocities, pressures, forces, slips, torques, and two unitless columns.
  for (const char* title : {"Positions", "Velocities", "Pressures", "Forces", "Input-shaft speed and slips",
                            "Torques", "state", "gear_request"})
    EXPECT_NE(html.find(std::string("<title>") + title + "</title>"), std::string::npos) << title;
  EXPECT_NE(html.find(">transport</text>"), std::string::npos);  // state values as category ticks
  // Reproduction: pass/fail colouring, text escaped.
  EXPECT_GE(Count(html, "<td class=\"fail\">no</td>"), 2);  // F7 and all_pass
  EXPECT_GE(Count(html, "<td class=\"pass\">yes</td>"), 1);
  EXPECT_NE(html.find("sync time &lt;b&gt;"), std::string::npos);
  // Sweep: a histogram per metric column and its scatter against every swept column, failed rows apart.
  EXPECT_NE(html.find("<title>positive.sync_time_s</title>"), std::string::npos);
  EXPECT_NE(html.find("<title>positive.sleeve_speed_at_sync_m_per_s</title>"), std::string::npos);
  EXPECT_NE(html.find("<title>positive.sync_time_s against scenario.oil_temperature_C</title>"), std::string::npos);
  EXPECT_NE(html.find("<title>positive.sleeve_speed_at_sync_m_per_s against plant.hydraulics.delay_s</title>"),
            std::string::npos);
  EXPECT_NE(html.find(">failed</text>"), std::string::npos);  // the legend of the failed rows' points
  EXPECT_NE(html.find("<td class=\"fail\">failed</td>"), std::string::npos);
  EXPECT_NE(html.find("f_max (f_max_N)"), std::string::npos);  // the gain table
  EXPECT_NE(html.find("not reported: notes.txt"), std::string::npos);
  // The plots of the other files, and those the tune command put into its own tune.html.
  // 8 of the trace, 2 histograms and 4 scatter plots of the sweep.
  EXPECT_EQ(Count(html, "<svg xmlns"), 14 + Count(TuneOutput("tune.html"), "<svg xmlns"));
  fs::remove_all(dir);
}

TEST(ReportCommand, DesignOutputsThenReport) {
  const std::string dir = MakeTempFolder("report_design");
  ASSERT_EQ(RunDctsync({"design", "--out", dir}).status, 0);
  ASSERT_TRUE(fs::exists(dir + "/design.html"));
  EXPECT_NE(ReadText(dir + "/design.html").find("Root locus of PID (z-plane)"), std::string::npos);
  const RunResult r = RunDctsync({"report", "--out", dir});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string html = ReadText(dir + "/index.html");
  EXPECT_NE(html.find("Design: stability margins (design.json)"), std::string::npos);
  // Bode magnitude and phase, S, T, steps, a root locus and a stabilizing-region plot per loop,
  // and S and T of the PID loop with each transport feedback (measured, smith, kalman).
  EXPECT_EQ(Count(html, "<svg xmlns"), 11);
  EXPECT_NE(html.find("Delay-compensating feedback (Smith, Kalman)"), std::string::npos);
  EXPECT_NE(html.find("Stabilizing (K, K_i) of PID"), std::string::npos);
  EXPECT_EQ(html.find("not reported"), std::string::npos);  // design.md and design.html are companions
  fs::remove_all(dir);
}

TEST(ReportCommand, ContinuousUserPlantRootLocusInTheSPlaneOrANote) {
  const std::string dir = MakeTempFolder("report_user_plant");
  const std::string plant = R"({"design": {"plant": {"num": [24], "den": [1, 6, 11, 6], "input_delay_s": DELAY},
      "domain": "continuous", "controllers": [{"name": "P", "type": "gain", "K": 1.0}]}})";
  WriteText(dir + "/rational.json", std::regex_replace(plant, std::regex("DELAY"), "0.0"));
  WriteText(dir + "/delayed.json", std::regex_replace(plant, std::regex("DELAY"), "0.1"));
  ASSERT_EQ(RunDctsync({"design", "--config", dir + "/rational.json", "--out", dir + "/a"}).status, 0);
  EXPECT_NE(ReadText(dir + "/a/design.html").find("Root locus of P (s-plane)"), std::string::npos);
  ASSERT_EQ(RunDctsync({"design", "--config", dir + "/delayed.json", "--out", dir + "/b"}).status, 0);
  EXPECT_NE(ReadText(dir + "/b/design.html").find("P: no root locus"), std::string::npos);
  fs::remove_all(dir);
}

TEST(ReportCommand, EmptyOrMissingFolderExits2) {
  const std::string dir = MakeTempFolder("report_empty");
  RunResult r = RunDctsync({"report", "--out", dir});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no result files in " + dir), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(dir));
  r = RunDctsync({"report", "--out", dir + "/missing"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no such folder"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/missing"));
  fs::remove_all(dir);
}

// Each broken file is named on stderr, the exit status is 2 and no index.html is written.
TEST(ReportCommand, MalformedFilesExit2NamingTheFileAndWriteNothing) {
  const std::vector<std::pair<std::string, std::string>> broken = {
      {"design.json", "{\"loops\": "},
      {"design.json", "{\"sample_time_s\": 0.003}"},
      {"design.json", "[1, 2]"},
      {"metrics.json", "[1, 2]"},
      {"reproduction.json", "not json"},
      {"trace.csv", "time,x\n0,1\n"},
      {"results.csv", "case,a,status,m\n0,1,ok\n"},
      {"results.csv", "a,b\n1,2\n"},
  };
  for (const auto& [name, content] : broken) {
    const std::string dir = MakeTempFolder("report_bad");
    WriteFixtures(dir);
    WriteText(dir + "/" + name, content);
    const RunResult r = RunDctsync({"report", "--out", dir});
    EXPECT_EQ(r.status, 2) << name << ": " << content;
    EXPECT_NE(r.err.find(dir + "/" + name), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/index.html")) << name;
    fs::remove_all(dir);
  }
}

}  // namespace
}  // namespace dctsync::testing

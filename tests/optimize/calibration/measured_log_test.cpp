// The log reader: column map, units, uneven sampling, missing samples, and every bad log
// rejected with the file, the line, the column and the rule.

#include <gtest/gtest.h>

#include <cmath>

#include "optimize/calibration/measured_log.hpp"
#include "sim/config/input_error.hpp"

namespace dctsync::optimize::calibration {
namespace {

sim::ExperimentParams PositionExperiment() {
  sim::ExperimentParams e;
  e.file = "rig.csv";
  e.fit = {"measured_position_m"};
  e.noise.value[static_cast<std::size_t>(sim::LogSignalIndex("measured_position_m"))] = 1e-5;
  return e;
}

std::string ErrorOf(const std::string& text, const sim::ExperimentParams& e) {
  try {
    ParseMeasuredLog(text, "rig.csv", e, "calibrate.experiments[0]");
  } catch (const config::InputError& error) {
    return error.what();
  }
  return "";
}

void Set(sim::SignalTexts& texts, const char* signal, const std::string& value) {
  texts.value[static_cast<std::size_t>(sim::LogSignalIndex(signal))] = value;
}

TEST(MeasuredLog, ReadsMappedColumnsInTheirUnitsWithUnevenRowsAndMissingSamples) {
  auto e = PositionExperiment();
  Set(e.columns, "t_s", "time");
  Set(e.units, "t_s", "ms");
  Set(e.columns, "measured_position_m", "y1");
  Set(e.units, "measured_position_m", "mm");
  Set(e.columns, "p1_req_Pa", "p1cmd");
  Set(e.units, "p1_req_Pa", "bar");
  Set(e.columns, "p2_req_Pa", "p2cmd");
  Set(e.units, "p2_req_Pa", "kPa");
  Set(e.units, "input_speed_rad_per_s", "rpm");
  const auto log = ParseMeasuredLog(
      "time, y1, p1cmd, p2cmd, input_speed_rad_per_s\n0, 0.5, 2, 100, 60\n1.5, , 2.5, 0, 120\n4, NaN, 0, 50, 0\n", "rig.csv",
      e, "f");
  ASSERT_EQ(log.t_s.size(), 3u);
  EXPECT_DOUBLE_EQ(log.t_s[1], 1.5e-3);
  EXPECT_DOUBLE_EQ(log.t_s[2], 4e-3);
  EXPECT_DOUBLE_EQ(log.Signal("measured_position_m")[0], 0.5e-3);
  EXPECT_TRUE(std::isnan(log.Signal("measured_position_m")[1]));
  EXPECT_TRUE(std::isnan(log.Signal("measured_position_m")[2]));
  EXPECT_DOUBLE_EQ(log.Signal("p1_req_Pa")[1], 2.5e5);
  EXPECT_DOUBLE_EQ(log.Signal("p2_req_Pa")[0], 1e5);
  EXPECT_DOUBLE_EQ(log.Signal("input_speed_rad_per_s")[1], 4.0 * M_PI);
  EXPECT_FALSE(log.Has("p1_Pa"));
}

TEST(MeasuredLog, RejectsAnEmptyFile) {
  EXPECT_EQ(ErrorOf("", PositionExperiment()),
            "rig.csv: line 1: the file is empty; a log needs a header row naming its columns and data rows");
  EXPECT_NE(ErrorOf("t_s,p1_req_Pa,p2_req_Pa,measured_position_m\n", PositionExperiment()).find("has 0 data rows; a log needs at least 2"),
            std::string::npos);
}

TEST(MeasuredLog, RejectsAMissingColumnWithAHint) {
  const std::string error = ErrorOf("t_s,p1_req_Pa,p2_req_Pa,measured_positon_m\n0,0,0,0\n1,0,0,0\n", PositionExperiment());
  EXPECT_NE(error.find("rig.csv: line 1 (header): no column 'measured_position_m' for signal measured_position_m"),
            std::string::npos) << error;
  EXPECT_NE(error.find("did you mean 'measured_positon_m'"), std::string::npos) << error;
}

TEST(MeasuredLog, RejectsAMisnamedMappedColumn) {
  auto e = PositionExperiment();
  Set(e.columns, "measured_position_m", "fork_mm");
  const std::string error = ErrorOf("t_s,p1_req_Pa,p2_req_Pa,fork_m\n0,0,0,0\n1,0,0,0\n", e);
  EXPECT_NE(error.find("no column 'fork_mm' for signal measured_position_m (calibrate.experiments[0].columns.measured_position_m)"),
            std::string::npos) << error;
}

TEST(MeasuredLog, RejectsTimeThatDoesNotIncrease) {
  const std::string error =
      ErrorOf("t_s,p1_req_Pa,p2_req_Pa,measured_position_m\n0,0,0,0\n0.002,0,0,0\n0.002,0,0,0\n", PositionExperiment());
  EXPECT_EQ(error, "rig.csv: line 4, column 1 ('t_s'): t = 0.002 s is not after the previous row's 0.002 s; time must increase strictly");
  EXPECT_NE(ErrorOf("t_s,p1_req_Pa,p2_req_Pa,measured_position_m\n0,0,0,0\n,0,0,0\n", PositionExperiment())
                .find("line 3, column 1 ('t_s'): the time is missing"),
            std::string::npos);
}

// A log is replayed on the plant at every evaluation, at a cost proportional to its span: one
// that spans more than a scenario may last is refused (1e9 ms = 10⁶ s, and 1e308 − (−1e308) = ∞).
TEST(MeasuredLog, RejectsALogLongerThanAScenarioMayLast) {
  auto e = PositionExperiment();
  EXPECT_EQ(ErrorOf("t_s,p1_req_Pa,p2_req_Pa,measured_position_m\n0,0,0,0\n3600,0,0,0\n", e), "");
  Set(e.units, "t_s", "ms");
  EXPECT_EQ(ErrorOf("t_s,p1_req_Pa,p2_req_Pa,measured_position_m\n0,0,0,0\n1,0,0,0\n1e9,0,0,0\n", e),
            "rig.csv: line 4: the log spans 1000000 s; must be <= 3600 s (the limit on a log's duration, as on scenario.duration_s)");
  EXPECT_NE(ErrorOf("t_s,p1_req_Pa,p2_req_Pa,measured_position_m\n-1e308,0,0,0\n1e308,0,0,0\n", PositionExperiment())
                .find("the log spans inf s; must be <= 3600 s"),
            std::string::npos);
}

TEST(MeasuredLog, RejectsAUnitThatDoesNotParse) {
  auto e = PositionExperiment();
  Set(e.units, "measured_position_m", "furlong");
  EXPECT_EQ(ErrorOf("t_s,p1_req_Pa,p2_req_Pa,measured_position_m\n0,0,0,0\n1,0,0,0\n", e),
            "rig.csv: line 1, column 4 ('measured_position_m'): calibrate.experiments[0].units.measured_position_m = "
            "\"furlong\"; the unit does not parse for measured_position_m; expected one of m, mm, um");
}

TEST(MeasuredLog, RejectsACellThatIsNotANumberAndARowOfTheWrongWidth) {
  EXPECT_EQ(ErrorOf("t_s,p1_req_Pa,p2_req_Pa,measured_position_m\n0,0,0,0\n1,0,0,1.2.3\n", PositionExperiment()),
            "rig.csv: line 3, column 4 ('measured_position_m'): '1.2.3' is not a number; a cell must be a number, or "
            "empty or NaN when missing");
  EXPECT_NE(ErrorOf("t_s,p1_req_Pa,p2_req_Pa,measured_position_m\n0,0,0,0\n1,0,0\n", PositionExperiment())
                .find("rig.csv: line 3: has 3 cells but the header has 4 columns"),
            std::string::npos);
}

TEST(MeasuredLog, AnOpenLoopLogNeedsItsPressureRequestsACoastDownDoesNot) {
  EXPECT_NE(ErrorOf("t_s,measured_position_m\n0,0\n1,0\n", PositionExperiment()).find("no column 'p1_req_Pa'"),
            std::string::npos);
  sim::ExperimentParams coast;
  coast.file = "rig.csv";
  coast.kind = sim::ExperimentKind::kCoastDown;
  coast.fit = {"input_speed_rad_per_s"};
  EXPECT_EQ(ErrorOf("t_s,input_speed_rad_per_s\n0,500\n1,400\n", coast), "");
}

}  // namespace
}  // namespace dctsync::optimize::calibration

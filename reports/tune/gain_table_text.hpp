#pragma once
// The tables of one gain_table.json point as text cells, shared by gain_table.md and the HTML report.

#include <string>
#include <vector>

#include "sim/config/config.hpp"

namespace dctsync::reports {

/// A table of text cells: headers and rows of the same width.
struct TextTable {
  std::vector<std::string> headers;
  std::vector<std::vector<std::string>> rows;
};

/// Returns "T_s = 3.125 ms, oil 60 °C" from the sample_time_s and oil_temperature_C of a
/// gain_table.json or tune.json point.
std::string PointHeading(const config::Json& point);

/// Returns the solver status and the objective baseline → tuned with its change in per cent.
std::string ObjectiveLine(const config::Json& point);

/// Returns the transport PID table: state | K [N/m] baseline | tuned | K_i [1/s] … | K_d [s] ….
TextTable PidTable(const config::Json& point);

/// The title of ManualTable.
inline constexpr const char* kManualTableTitle =
    "Manual synchronization controller (appendix B) and the state machine's post-release motion";

/// Returns the table of kControllerParameters: parameter | unit | baseline | tuned | change [%].
TextTable ManualTable(const config::Json& point);

/// Returns the transport loop margins table: state | GM [dB] baseline | tuned | PM [°] baseline | tuned.
TextTable MarginTable(const config::Json& point);

}  // namespace dctsync::reports

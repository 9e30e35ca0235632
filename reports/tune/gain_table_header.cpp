#include "reports/tune/gain_table_header.hpp"

#include <cctype>
#include <cmath>
#include <sstream>

#include "reports/tune/gain_parameters.hpp"
#include "sim/config/format.hpp"

namespace dctsync::reports {
namespace {

// A C double literal that round-trips; non-finite values (an invalid point) become 0.0 with a comment.
std::string CDouble(double v) {
  if (!std::isfinite(v)) return "0.0 /* not finite in the tune result */";
  std::string text = config::ShortestNumber(v);
  if (text.find_first_of(".eE") == std::string::npos) text += ".0";
  return text;
}

std::string UpperCase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

std::string GainTableHeader(const optimize::TuneResult& result, const std::string& dctsync_version) {
  std::ostringstream h;
  h << "/* gain_table.h: tuned controller gains written by dctsync " << dctsync_version << " (`dctsync tune`).\n"
    << " * One block per operating point of the gain schedule. Transport PID per state (thesis eq. 4.8,\n"
    << " * u = K (e + K_i integral(e) + K_d de/dt), the integral entering integral_delay_s after the state\n"
    << " * begins), states in the order of DCTSYNC_TRANSPORT_STATE_*; the seven parameters of the manual\n"
    << " * synchronization controller (appendix B) and the state machine's post-release motion (the\n"
    << " * reference ramp of states +-4 and 10, the +-3 -> +-4 handover offset). SI units, named. */\n"
    << "#ifndef DCTSYNC_GAIN_TABLE_H\n#define DCTSYNC_GAIN_TABLE_H\n\n";
  int index = 0;
  for (const auto& state : kTransportStates)
    h << "#define DCTSYNC_TRANSPORT_STATE_" << UpperCase(state.name) << " " << index++ << " /* thesis state " << state.thesis_state << " */\n";
  h << "#define DCTSYNC_TRANSPORT_STATE_COUNT " << index << "\n\n"
    << "typedef struct {\n"
    << "  double sample_time_s;\n"
    << "  double oil_temperature_C;\n";
  for (const auto& gain : kPidGains) h << "  double transport_" << gain.name << "[DCTSYNC_TRANSPORT_STATE_COUNT];\n";
  for (const auto& parameter : kControllerParameters) h << "  double " << parameter.group << '_' << parameter.name << ";\n";
  h << "} dctsync_gain_point;\n\n"
    << "static const int dctsync_gain_point_count = " << result.points.size() << ";\n\n"
    << "static const dctsync_gain_point dctsync_gain_points[" << result.points.size() << "] = {\n";
  for (std::size_t i = 0; i < result.points.size(); ++i) {
    const auto& p = result.points[i];
    const auto& c = p.tuned_config.controller;
    h << "  /* operating point " << i << ": T_s = " << CDouble(c.sample_time_s) << " s, oil "
      << CDouble(p.tuned_config.scenario.oil_temperature_C) << " degC"
      << (p.tuned_usable ? "" : "; NOT usable: see tune.json") << " */\n"
      << "  {" << CDouble(c.sample_time_s) << ", " << CDouble(p.tuned_config.scenario.oil_temperature_C) << ",\n";
    for (const auto& gain : kPidGains) {
      h << "   {";
      for (std::size_t s = 0; s < std::size(kTransportStates); ++s)
        h << (s ? ", " : "") << CDouble(c.transport.*kTransportStates[s].pid.*gain.value);
      h << "}, /* " << gain.name << " */\n";
    }
    h << "   ";
    for (std::size_t k = 0; k < std::size(kControllerParameters); ++k)
      h << (k ? ", " : "") << CDouble(kControllerParameters[k].of(c));
    h << "}" << (i + 1 < result.points.size() ? "," : "") << "\n";
  }
  h << "};\n\n"
    << "/* Returns operating point i (0 <= i < dctsync_gain_point_count), or 0 when out of range. */\n"
    << "static inline const dctsync_gain_point *dctsync_gain_point_at(int i) {\n"
    << "  return (i >= 0 && i < dctsync_gain_point_count) ? &dctsync_gain_points[i] : 0;\n"
    << "}\n\n#endif /* DCTSYNC_GAIN_TABLE_H */\n";
  return h.str();
}

}  // namespace dctsync::reports

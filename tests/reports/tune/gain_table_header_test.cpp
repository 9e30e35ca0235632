// gain_table.h: compiles alone as C99 with every warning an error, and a C program that includes
// it reads back exactly the tuned gains of every operating point.

#include "reports/tune/gain_table_header.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "reports/tune/gain_parameters.hpp"
#include "tests/reports/tune/tune_result_fixture.hpp"

namespace dctsync::reports {
namespace {

namespace fs = std::filesystem;

fs::path Folder() {
  const fs::path dir = fs::temp_directory_path() / ("dctsync_gain_header_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

void Write(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::string Read(const fs::path& path) {
  std::stringstream s;
  s << std::ifstream(path).rdbuf();
  return s.str();
}

int Shell(const std::string& command) { return std::system((command + " 2>&1").c_str()); }

TEST(GainTableHeader, CompilesAloneAsStrictC99) {
  const fs::path dir = Folder();
  Write(dir / "gain_table.h", GainTableHeader(testing::FixtureResult({{3.125e-3, 60.0}, {5e-3, 10.0}}), "0.1.0"));
  // As the main file (every unused static would warn) and included by a translation unit.
  EXPECT_EQ(Shell("cc -std=c99 -Wall -Wextra -pedantic -Werror -x c -c " + (dir / "gain_table.h").string() + " -o " +
                (dir / "alone.o").string()),
            0);
  Write(dir / "user.c", "#include \"gain_table.h\"\n#include \"gain_table.h\"\nint dctsync_user(void) { return 0; }\n");
  EXPECT_EQ(Shell("cc -std=c99 -Wall -Werror -c " + (dir / "user.c").string() + " -o " + (dir / "user.o").string()), 0);
  fs::remove_all(dir);
}

TEST(GainTableHeader, ACProgramReadsBackTheTunedGainsOfEveryPoint) {
  const auto result = testing::FixtureResult({{3.125e-3, 60.0}, {5e-3, 10.0}});
  const fs::path dir = Folder();
  Write(dir / "gain_table.h", GainTableHeader(result, "0.1.0"));
  std::string program =
      "#include <stdio.h>\n#include \"gain_table.h\"\nint main(void) {\n  int i, s;\n"
      "  for (i = 0; i < dctsync_gain_point_count; ++i) {\n"
      "    const dctsync_gain_point *p = dctsync_gain_point_at(i);\n"
      "    printf(\"%.17g %.17g\\n\", p->sample_time_s, p->oil_temperature_C);\n"
      "    for (s = 0; s < DCTSYNC_TRANSPORT_STATE_COUNT; ++s) {\n";
  for (const auto& gain : kPidGains) program += std::string("      printf(\"%.17g\\n\", p->transport_") + gain.name + "[s]);\n";
  program += "    }\n";
  for (const auto& parameter : kControllerParameters)
    program += std::string("    printf(\"%.17g\\n\", p->") + parameter.group + "_" + parameter.name + ");\n";
  program += "  }\n  return dctsync_gain_point_at(dctsync_gain_point_count) == 0 ? 0 : 1;\n}\n";
  Write(dir / "main.c", program);
  ASSERT_EQ(Shell("cc -std=c99 -Wall -Werror " + (dir / "main.c").string() + " -o " + (dir / "main").string()), 0);
  ASSERT_EQ(Shell((dir / "main").string() + " > " + (dir / "out.txt").string()), 0);
  std::istringstream out(Read(dir / "out.txt"));
  for (const auto& point : result.points) {
    const auto& c = point.tuned_config.controller;
    double v = 0.0;
    out >> v;
    EXPECT_EQ(v, c.sample_time_s);
    out >> v;
    EXPECT_EQ(v, point.tuned_config.scenario.oil_temperature_C);
    for (const auto& state : kTransportStates)
      for (const auto& gain : kPidGains) {
        out >> v;
        EXPECT_EQ(v, c.transport.*state.pid.*gain.value) << state.name << " " << gain.name;
      }
    for (const auto& parameter : kControllerParameters) {
      out >> v;
      EXPECT_EQ(v, parameter.of(c)) << parameter.name;
    }
  }
  EXPECT_TRUE(out.good());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dctsync::reports

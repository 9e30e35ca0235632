// The progress line fits the terminal: cut to the width in characters (UTF-8 kept whole), marked.

#include <gtest/gtest.h>

#include "apps/entry/progress_line.hpp"

namespace dctsync::apps {
namespace {

std::size_t Characters(const std::string& text) {
  std::size_t n = 0;
  for (char c : text) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return n;
}

TEST(FitToColumns, KeepsALineThatFits) {
  EXPECT_EQ(FitToColumns("dctsync tune: point 1/1", 80), "dctsync tune: point 1/1");
  EXPECT_EQ(FitToColumns("exactly10!", 10), "exactly10!");
}

TEST(FitToColumns, CutsALongLineToTheWidthWithAMark) {
  const std::string line(230, 'x');
  for (std::size_t columns : {1u, 2u, 79u, 80u, 132u}) {
    const std::string fitted = FitToColumns(line, columns);
    EXPECT_EQ(Characters(fitted), columns);
    EXPECT_EQ(fitted.substr(fitted.size() - 3), "…");
    EXPECT_EQ(fitted.substr(0, columns - 1), line.substr(0, columns - 1));
  }
  EXPECT_EQ(FitToColumns(line, 0), "");
}

TEST(FitToColumns, NeverSplitsAUtf8Character) {
  const std::string line = "unclean: μ_cone ≥ 0.1 — slip 12 rad/s";  // μ 2 bytes, ≥ and — 3 bytes
  for (std::size_t columns = 1; columns < Characters(line); ++columns) {
    const std::string fitted = FitToColumns(line, columns);
    EXPECT_EQ(Characters(fitted), columns);
    EXPECT_EQ(line.compare(0, fitted.size() - 3, fitted, 0, fitted.size() - 3), 0);  // a prefix, then "…"
  }
}

}  // namespace
}  // namespace dctsync::apps

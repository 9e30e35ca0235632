// Markdown pipe tables: a '|' inside a cell is escaped so the row keeps its columns.

#include "reports/io/markdown.hpp"

#include <gtest/gtest.h>

namespace dctsync::reports {
namespace {

TEST(MarkdownTable, EscapesPipesInsideCells) {
  MarkdownTable t({"a", "b"});
  t.Row({"max |S|", "2"});
  EXPECT_EQ(t.Render(), "| a | b |\n|---|---|\n| max \\|S\\| | 2 |\n");
  EXPECT_THROW(t.Row({"only one"}), std::logic_error);
}

}  // namespace
}  // namespace dctsync::reports

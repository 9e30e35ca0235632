// The HTML page builder: escaping of every text, table shape, contents.

#include "reports/html/html_page.hpp"
#include "reports/html/json_values.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace dctsync::reports::html {
namespace {

TEST(HtmlPage, EscapesEveryText) {
  HtmlPage page("T <&>\"");
  page.Subtitle("sub <b>");
  page.Heading("H <i>");
  page.Paragraph("p & q");
  page.List({"<li>"});
  page.Table({"<th>"}, {{Cell("<td>", "pass")}});
  page.Figure("<svg></svg>", "cap <x>");
  const std::string html = page.Render();
  EXPECT_NE(html.find("<title>T &lt;&amp;&gt;&quot;</title>"), std::string::npos);
  for (const char* raw : {"<b>", "<i>", "p & q", "<li><li>", "<th><th>", "<td><td>", "<x>"})
    EXPECT_EQ(html.find(raw), std::string::npos) << raw;
  EXPECT_NE(html.find("<td class=\"pass\">&lt;td&gt;</td>"), std::string::npos);
  EXPECT_NE(html.find("<figure>\n<svg></svg>"), std::string::npos);  // trusted SVG kept as is
}

TEST(HtmlPage, RejectsRaggedRows) {
  HtmlPage page("t");
  EXPECT_THROW(page.Table({"a", "b"}, {{"1"}}), std::logic_error);
}

TEST(HtmlPage, ContentsLinkEveryTopSection) {
  HtmlPage page("t");
  page.Heading("First");
  page.Heading("Sub", 3);
  page.Heading("Second");
  const std::string html = page.Render();
  EXPECT_NE(html.find("<a href=\"#s1\">First</a>"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"#s2\">Second</a>"), std::string::npos);
  EXPECT_NE(html.find("<h2 id=\"s2\">Second</h2>"), std::string::npos);
  EXPECT_EQ(html.find("href=\"#s3\""), std::string::npos);
  EXPECT_NE(html.find("@media print"), std::string::npos);
}

// An interval in a table cell reads as [lo, hi] with each end formatted like a number cell.
TEST(CellText, FormatsTheEndsOfAnInterval) {
  EXPECT_EQ(CellText(config::Json::array({0, 0.6576197722933469})), "[0, 0.6576]");
  EXPECT_EQ(CellText(config::Json::array({nullptr, true})), "[—, yes]");
  EXPECT_EQ(CellText(config::Json::array()), "[]");
}

}  // namespace
}  // namespace dctsync::reports::html

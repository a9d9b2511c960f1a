// The report's Markdown subset as HTML, and the base64 of its embedded figures.
#include <gtest/gtest.h>

#include <string>

#include "verification/report/markdown_html.hpp"

namespace rocksph {
namespace {

TEST(MarkdownHtml, TheReportsSubset) {
  std::string html = markdown_to_html("# T\n\nsome `x|y` and **b**\n\n| a | b \\| c |\n|---|---|\n| 1 | **FAIL** |\n\n- one\n- two\n", ".");
  EXPECT_NE(html.find("<h1>T</h1>"), std::string::npos) << html;
  EXPECT_NE(html.find("<code>x|y</code>"), std::string::npos) << html;
  EXPECT_NE(html.find("<strong>b</strong>"), std::string::npos) << html;
  EXPECT_NE(html.find("<th>b | c</th>"), std::string::npos) << html;
  EXPECT_NE(html.find("<td class=\"fail\"><strong>FAIL</strong></td>"), std::string::npos) << html;
  EXPECT_NE(html.find("<li>two</li>"), std::string::npos) << html;
  EXPECT_EQ(base64("Man"), "TWFu");
  EXPECT_EQ(base64("Ma"), "TWE=");
  EXPECT_EQ(base64("M"), "TQ==");
}

}  // namespace
}  // namespace rocksph

// The HTML builder of the reports (util/html_report.h): text is escaped, tables keep their rows,
// inlined SVGs lose their XML prolog and get ids of their own, and nothing refers to another file.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "util/error.h"
#include "util/html_report.h"
#include "util/svg_plot.h"

namespace bpm::html {
namespace {

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

plot::Figure Sample() {
  plot::Figure f("Force", "Time (s)", "Force (N)");
  f.AddLine("measured", {0.0, 1.0, 2.0}, {0.0, 3.0, 2.5});
  return f;
}

TEST(HtmlReport, EscapesEveryTextItIsGiven) {
  Document doc("run <&> \"one\"");
  doc.Heading(2, "a<b").Paragraph("x & y").Preformatted("bpmcal --data 'a<&>b.txt'");
  Table t;
  t.header = {"<th>"};
  t.rows = {{"<script>alert(1)</script>"}};
  doc.AddTable(t);
  const std::string html = doc.ToHtml();
  EXPECT_NE(html.find("<title>run &lt;&amp;&gt; &quot;one&quot;</title>"), std::string::npos);
  EXPECT_NE(html.find("<h2>a&lt;b</h2>"), std::string::npos);
  EXPECT_NE(html.find("<p>x &amp; y</p>"), std::string::npos);
  EXPECT_NE(html.find("bpmcal --data &apos;a&lt;&amp;&gt;b.txt&apos;"), std::string::npos);
  EXPECT_NE(html.find("<td>&lt;script&gt;alert(1)&lt;/script&gt;</td>"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
}

TEST(HtmlReport, TableHasOneRowPerEntryPlusItsHeader) {
  Table t;
  t.caption = "Parameters";
  t.header = {"name", "value"};
  t.rows = {{"sn", "1.5e11"}, {"sigma", "2.1e6"}, {"rb", "fixed"}};
  t.row_class = {"", "bad", "fixed"};
  const std::string html = Document("t").AddTable(t).ToHtml();
  EXPECT_EQ(Count(html, "<tr"), 4u);
  EXPECT_NE(html.find("<tr class=\"bad\"><td>sigma</td><td class=\"num\">2.1e6</td></tr>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<caption>Parameters</caption>"), std::string::npos);
}

TEST(HtmlReport, InlinedSvgsDropTheXmlPrologAndGetIdsOfTheirOwn) {
  const std::string svg = Sample().ToSvg();
  ASSERT_NE(svg.find("<?xml"), std::string::npos);
  ASSERT_NE(svg.find("id=\"bpmplot-clip-0\""), std::string::npos);
  const std::string html = Document("t").Svg(svg, "one").Svg(svg, "two").ToHtml();
  EXPECT_EQ(html.find("<?xml"), std::string::npos);
  EXPECT_EQ(Count(html, "<svg"), 2u);
  EXPECT_EQ(Count(html, "id=\"fig1-bpmplot-clip-0\""), 1u);
  EXPECT_EQ(Count(html, "id=\"fig2-bpmplot-clip-0\""), 1u);
  EXPECT_EQ(Count(html, "url(#fig2-bpmplot-clip-0)"), Count(svg, "url(#bpmplot-clip-0)"));
  EXPECT_NE(html.find("<figcaption>two</figcaption>"), std::string::npos);
}

TEST(HtmlReport, RefersToNoOtherFileOrAddress) {
  const std::string html = Document("t").Svg(Sample().ToSvg(), "plot").ToHtml();
  EXPECT_FALSE(std::regex_search(html, std::regex(R"re(\b(src|href)\s*=)re"))) << html;
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_NE(html.find("<style>"), std::string::npos);
}

TEST(HtmlReport, AnSvgThatRefersToAnotherFileIsRefused) {
  const std::string svg =
      "<svg xmlns=\"http://www.w3.org/2000/svg\"><image href=\"photo.png\"/></svg>";
  Document doc("t");
  EXPECT_THROW(doc.Svg(svg, "bad"), Error);
  EXPECT_THROW(doc.Svg("not an svg", "bad"), Error);
}

}  // namespace
}  // namespace bpm::html

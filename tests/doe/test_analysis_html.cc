// report.html of doe analyze (doe/analysis_html.h, written by WriteAnalysis) on the paper's
// Box-Behnken table: the data file's name and the command line escaped, each response's ANOVA
// table row by row with the numbers of anova.md, the model verdict, every contour plot inlined,
// the optimum, and no reference to any other file. Also: the plots come with .png and .pdf.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "doe/analysis.h"
#include "doe/analysis_html.h"
#include "doe/report.h"
#include "util/plot_export.h"
#include "../support/file_text.h"

namespace bpm::doe {
namespace {

namespace fs = std::filesystem;
const std::string kData = BPMCAL_SOURCE_DIR "/experiments_data/";

using bpm::testing::ReadAll;

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The analysis of Y1 and Y2 from a copy of Table 4 in a folder named "doe <&> 'data'", written
// once into that folder's out/; returns the folder.
// The folder holding it is the test's own: ctest runs each test as a process of its own, several
// at a time, and a shared folder would be emptied under another test's feet.
const fs::path& Root() {
  static const fs::path root =
      fs::path(BPMCAL_TEST_TMP) /
      ("analysis_html_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  return root;
}

const fs::path& AnalysisDir() {
  static const fs::path dir = [] {
    fs::remove_all(Root());
    fs::path d = Root() / "doe <&> 'data'";
    fs::create_directories(d);
    fs::copy_file(kData + "table4_box_behnken.csv", d / "table4.csv");
    AnalyzeOptions o;
    o.responses = {"Y1", "Y2"};
    o.coding_file = kData + "table3_factor_coding.csv";
    o.goals = {ParseGoal("Y1:min"), ParseGoal("Y2:max")};
    WriteAnalysis(Analyze((d / "table4.csv").string(), o), d / "out",
                  {"bpmcal", "doe", "analyze", (d / "table4.csv").string()});
    return d;
  }();
  return dir;
}

std::string Html() { return ReadAll(AnalysisDir() / "out" / "report.html"); }

TEST(AnalysisHtml, EscapesTheDataFileNameAndTheCommandLine) {
  const std::string html = Html();
  ASSERT_FALSE(html.empty());
  EXPECT_EQ(html.find("doe <&>"), std::string::npos);
  EXPECT_NE(html.find("Data: " + Root().string() +
                      "/doe &lt;&amp;&gt; &apos;data&apos;/table4.csv, 17 runs."),
            std::string::npos);
  // The command line shell-quoted (util/manifest.h ShellQuoted), then escaped.
  EXPECT_NE(html.find("bpmcal doe analyze &apos;" + Root().string() +
                      "/doe &lt;&amp;&gt; &apos;\\&apos;&apos;data&apos;\\&apos;&apos;/table4.csv"
                      "&apos;</pre>"),
            std::string::npos)
      << html.substr(0, 3000);
}

TEST(AnalysisHtml, HasTheAnovaTableOfEachResponseRowByRow) {
  const std::string html = Html();
  EXPECT_EQ(Count(html, "<caption>ANOVA, full quadratic model"), 2u);
  // Y1's rows as the paper's Table 5 and anova.md have them (Model 47.12, X1*X3 1.092, ...).
  for (const char* row :
       {"<tr><td>Model</td><td class=\"num\">47.12</td><td class=\"num\">9</td>",
        "<tr><td>X1*X3</td><td class=\"num\">1.092</td><td class=\"num\">1</td>",
        "<tr><td>Lack of Fit</td><td class=\"num\">0.2567</td><td class=\"num\">3</td>",
        "<tr><td>Pure Error</td><td class=\"num\">0.1251</td><td class=\"num\">4</td>",
        "<tr><td>Cor Total</td><td class=\"num\">47.5</td><td class=\"num\">16</td>"})
    EXPECT_EQ(Count(html, row), 1u) << row;
  EXPECT_EQ(Count(html, "<tr><td>X1^2</td>"), 4u);  // ANOVA and coefficients, Y1 and Y2
}

TEST(AnalysisHtml, StatesWhetherEachModelIsSignificantAndLacksFit) {
  const std::string html = Html();
  EXPECT_NE(html.find("<p class=\"good\">Y1: the model is significant (model p &lt; 0.0001, "
                      "R² 0.9920); no significant lack of fit (p 0.1778)</p>"),
            std::string::npos)
      << html.substr(0, 3000);
  EXPECT_NE(html.find("<p class=\"good\">Y2: the model is significant"), std::string::npos);
}

TEST(AnalysisHtml, InlinesEveryContourPlotAndShowsTheOptimum) {
  const std::string html = Html();
  EXPECT_EQ(Count(html, "<svg"), 6u);  // Y1 and Y2 over three pairs of factors
  EXPECT_EQ(Count(html, "<figcaption>contour_Y1_X1_X3.svg</figcaption>"), 1u);
  EXPECT_NE(html.find("<caption>Desirability optimum</caption>"), std::string::npos);
}

TEST(AnalysisHtml, RefersToNoOtherFile) {
  const std::string html = Html();
  EXPECT_FALSE(std::regex_search(html, std::regex(R"re(\b(src|href)\s*=)re")));
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
}

TEST(AnalysisHtml, ContourPlotsComeAsPngAndPdfToo) {
  if (!plot::ImageExportAvailable()) GTEST_SKIP() << "built without librsvg/cairo";
  for (const char* ext : {".svg", ".png", ".pdf"})
    EXPECT_TRUE(
        fs::is_regular_file(AnalysisDir() / "out" / (std::string("contour_Y2_X1_X2") + ext)))
        << ext;
}

}  // namespace
}  // namespace bpm::doe

// The plots of doe analyze (doe/surface_plots.h) on the paper's Box-Behnken table with its coding
// table: axes named with the factors' names and units, and the categorical groove section drawn
// one panel per level, never as a continuous axis of a contour map.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "doe/analysis.h"
#include "doe/surface_plots.h"

namespace bpm::doe {
namespace {

namespace fs = std::filesystem;
const std::string kData = BPMCAL_SOURCE_DIR "/experiments_data/";

// Writes the plots of Y1 once; returns the folder.
const fs::path& PlotDir() {
  static const fs::path dir = [] {
    // The test's own folder: ctest runs each test as a process of its own, several at a time.
    const fs::path d =
        fs::path(BPMCAL_TEST_TMP) /
        ("doe_surface_plots_" +
         std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(d);
    fs::create_directories(d);
    AnalyzeOptions o;
    o.responses = {"Y1"};
    o.coding_file = kData + "table3_factor_coding.csv";
    WriteSurfacePlots(Analyze(kData + "table4_box_behnken.csv", o), d);
    return d;
  }();
  return dir;
}

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

long Count(const std::string& text, const std::string& pattern) {
  const std::regex re(pattern);
  return std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator());
}

TEST(SurfacePlots, ContourAxesCarryFactorNamesAndUnits) {
  const std::string svg = Read(PlotDir() / "contour_Y1_X1_X3.svg");
  EXPECT_NE(svg.find(">GW speed (r/min)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">spiral rise angle (\u00b0)</text>"), std::string::npos);
}

TEST(SurfacePlots, ContourOverContinuousFactorsHasOnePanelPerSectionLevel) {
  const std::string svg = Read(PlotDir() / "contour_Y1_X1_X3.svg");
  EXPECT_EQ(Count(svg, "class=\"panel-title\""), 3);
  for (const char* level : {"circular arc", "scoop", "trapezoid"})
    EXPECT_NE(svg.find(std::string(">") + level + "</text>"), std::string::npos) << level;
}

TEST(SurfacePlots, SectionIsNeverAContourAxis) {
  for (const char* pair : {"X1_X2", "X2_X3"}) {
    const std::string svg = Read(PlotDir() / (std::string("contour_Y1_") + pair + ".svg"));
    EXPECT_EQ(Count(svg, "<path fill=\"#"), 0) << pair;  // no filled contour bands
    EXPECT_EQ(Count(svg, "class=\"panel\""), 3) << pair;  // one line panel per level
    for (const char* level : {"circular arc", "scoop", "trapezoid"})
      EXPECT_TRUE(
          std::regex_search(svg, std::regex(std::string("class=\"title\"[^>]*>") + level + "<")))
          << pair << " " << level;
  }
}

}  // namespace
}  // namespace bpm::doe

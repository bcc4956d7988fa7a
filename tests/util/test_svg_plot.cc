// Tests of the SVG plotting utility: tick rule, ranges, and the structure of the SVG it writes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <vector>

#include "util/error.h"
#include "util/svg_plot.h"

namespace bpm::plot {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A minimal XML well-formedness check: every element closed in order, attributes quoted, no
// raw '<' or stray '&' in text. Returns an empty string when fine, else what went wrong.
std::string XmlProblem(const std::string& s) {
  std::vector<std::string> stack;
  std::size_t i = 0;
  while (i < s.size()) {
    if (s[i] == '&') {
      const auto semi = s.find(';', i);
      if (semi == std::string::npos || semi - i > 6) return "stray & at " + std::to_string(i);
      i = semi + 1;
      continue;
    }
    if (s[i] != '<') {
      ++i;
      continue;
    }
    const auto end = s.find('>', i);
    if (end == std::string::npos) return "unterminated tag at " + std::to_string(i);
    std::string tag = s.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.front() == '?') continue;
    if (std::count(tag.begin(), tag.end(), '"') % 2 != 0) return "unbalanced quotes: " + tag;
    if (tag.front() == '/') {
      const std::string name = tag.substr(1);
      if (stack.empty() || stack.back() != name) return "unexpected </" + name + ">";
      stack.pop_back();
      continue;
    }
    if (tag.back() == '/') continue;
    stack.push_back(tag.substr(0, tag.find_first_of(" \n")));
  }
  return stack.empty() ? "" : "unclosed <" + stack.back() + ">";
}

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// Number of "x,y" pairs in each polyline, in document order. (Plain find: std::regex recurses
// per character and would overflow the stack on long point lists.)
std::vector<int> PolylinePointCounts(const std::string& svg) {
  std::vector<int> counts;
  for (auto p = svg.find("<polyline"); p != std::string::npos; p = svg.find("<polyline", p + 1)) {
    const auto begin = svg.find("points=\"", p) + 8;
    std::istringstream pts(svg.substr(begin, svg.find('"', begin) - begin));
    std::string pair;
    int n = 0;
    while (pts >> pair) ++n;
    counts.push_back(n);
  }
  return counts;
}

std::vector<double> Iota(int n) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = i;
  return v;
}

void ExpectTicks(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-12) << i;
}

TEST(NiceTicks, UnitIntervalUsesStepOfTwoTenths) {
  ExpectTicks(NiceTicks(0.0, 1.0), {0.0, 0.2, 0.4, 0.6, 0.8, 1.0});
}

TEST(NiceTicks, ZeroToTenUsesStepOfTwo) { ExpectTicks(NiceTicks(0.0, 10.0), {0, 2, 4, 6, 8, 10}); }

TEST(NiceTicks, ZeroToSevenFitsStepOfOne) {
  ExpectTicks(NiceTicks(0.0, 7.3), {0, 1, 2, 3, 4, 5, 6, 7});
}

TEST(NiceTicks, NegativeRangeStaysOnMultiplesOfStep) {
  ExpectTicks(NiceTicks(-3.0, 7.3), {-2, 0, 2, 4, 6});
}

TEST(NiceTicks, SmallRangeUsesStepOfFiveTenThousandths) {
  ExpectTicks(NiceTicks(0.0012, 0.0087, 5), {0.002, 0.004, 0.006, 0.008});
}

TEST(NiceTicks, StepIsAlwaysOneTwoOrFiveTimesAPowerOfTen) {
  for (double hi : {0.37, 1.9, 13.0, 77.0, 440.0, 9.1e4}) {
    const auto t = NiceTicks(0.0, hi);
    ASSERT_GE(t.size(), 2u) << hi;
    ASSERT_LE(t.size(), 8u) << hi;
    const double step = t[1] - t[0];
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                std::abs(mantissa - 5) < 1e-9)
        << "hi " << hi << " step " << step;
  }
}

TEST(NiceTicks, DegenerateInputs) {
  EXPECT_TRUE(NiceTicks(1.0, 0.0).empty());
  EXPECT_TRUE(NiceTicks(kNaN, 1.0).empty());
  ExpectTicks(NiceTicks(3.0, 3.0), {3.0});
}

TEST(LogTicks, PowersOfTenInsideTheRange) {
  ExpectTicks(LogTicks(0.5, 2000.0), {1, 10, 100, 1000});
}

TEST(LogTicks, TwoDecadesGetOneTwoFiveSubticks) {
  ExpectTicks(LogTicks(0.003, 0.7), {0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5});
}

TEST(LogTicks, LessThanTwoDecadesFallsBackToLinear) {
  ExpectTicks(LogTicks(2.0, 5.0), NiceTicks(2.0, 5.0));
}

TEST(LogTicks, ManyDecadesAreThinned) {
  const auto t = LogTicks(1e-12, 1e12, 8);
  EXPECT_LE(t.size(), 8u);
  EXPECT_NEAR(std::log10(t[1] / t[0]), 4.0, 1e-9);
}

TEST(AutoRange, PadsFivePercentEachSide) {
  const Range r = AutoRange({0.0, 10.0, kNaN}, false);
  EXPECT_DOUBLE_EQ(r.lo, -0.5);
  EXPECT_DOUBLE_EQ(r.hi, 10.5);
}

TEST(AutoRange, SingleValueIsWidened) {
  const Range r = AutoRange({3.0}, false);
  EXPECT_LT(r.lo, 3.0);
  EXPECT_GT(r.hi, 3.0);
}

TEST(AutoRange, NoUsableValueGivesUnitRange) {
  const Range r = AutoRange({kNaN}, false);
  EXPECT_EQ(r.lo, 0.0);
  EXPECT_EQ(r.hi, 1.0);
}

TEST(AutoRange, LogIgnoresNonPositiveAndPadsInDecades) {
  const Range r = AutoRange({-1.0, 0.0, 1.0, 100.0}, true, 0.05);
  EXPECT_NEAR(std::log10(r.lo), -0.1, 1e-12);
  EXPECT_NEAR(std::log10(r.hi), 2.1, 1e-12);
}

TEST(FormatTick, NoFloatingPointNoise) {
  EXPECT_EQ(FormatTick(0.1 + 0.2, 0.1), "0.3");
  EXPECT_EQ(FormatTick(3e-17, 0.2), "0");
  EXPECT_EQ(FormatTick(-2.5, 0.5), "-2.5");
}

TEST(Figure, SvgIsWellFormedAndNamesTheSeries) {
  Figure f("Compression <test> & fit", "Time (s)", "Force (N)");
  f.AddLine("experiment", Iota(11), Iota(11)).AddMarkers("simulation", Iota(5), Iota(5));
  const std::string svg = f.ToSvg();
  EXPECT_EQ(XmlProblem(svg), "");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find(">experiment</text>"), std::string::npos);
  EXPECT_NE(svg.find(">simulation</text>"), std::string::npos);
  EXPECT_NE(svg.find("Compression &lt;test&gt; &amp; fit"), std::string::npos);
  EXPECT_NE(svg.find(">Time (s)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">Force (N)</text>"), std::string::npos);
  EXPECT_EQ(PolylinePointCounts(svg), std::vector<int>{11});
  EXPECT_EQ(Count(svg, "class=\"marker\""), 5);
}

TEST(Figure, DifferentSeriesGetDifferentPaletteColours) {
  Figure f;
  f.AddLine("a", Iota(3), Iota(3)).AddLine("b", Iota(3), Iota(3));
  const std::string svg = f.ToSvg();
  EXPECT_NE(svg.find("stroke=\"" + PaletteColor(0) + "\""), std::string::npos);
  EXPECT_NE(svg.find("stroke=\"" + PaletteColor(1) + "\""), std::string::npos);
  EXPECT_NE(PaletteColor(0), PaletteColor(1));
}

TEST(Figure, TickLabelsForKnownRange) {
  Figure f("", "x (m)", "y (N)");
  f.AddLine("line", {0.0, 10.0}, {0.0, 1.0});
  const std::string svg = f.ToSvg();
  for (const char* t : {"0", "2", "4", "6", "8", "10"})
    EXPECT_TRUE(
        std::regex_search(svg, std::regex(std::string("class=\"xtick\"[^>]*>") + t + "</text>")))
        << t;
  for (const char* t : {"0", "0.2", "0.4", "0.6", "0.8", "1"})
    EXPECT_TRUE(
        std::regex_search(svg, std::regex(std::string("class=\"ytick\"[^>]*>") + t + "</text>")))
        << t;
  EXPECT_EQ(Count(svg, "class=\"xtick\""), 6);
}

TEST(Figure, NaNBreaksTheLineIntoPieces) {
  Figure f;
  f.AddLine("gappy", Iota(5), {0.0, 1.0, kNaN, 3.0, 4.0});
  EXPECT_EQ(PolylinePointCounts(f.ToSvg()), (std::vector<int>{2, 2}));
}

TEST(Figure, IsolatedPointBetweenNaNsIsADot) {
  Figure f;
  f.AddLine("lonely", Iota(3), {kNaN, 1.0, kNaN});
  const std::string svg = f.ToSvg();
  EXPECT_TRUE(PolylinePointCounts(svg).empty());
  EXPECT_EQ(Count(svg, "class=\"dot\""), 1);
}

TEST(Figure, EmptySeriesDrawsNothingButStaysInLegend) {
  Figure f;
  f.AddLine("empty", {}, {}).AddLine("full", Iota(4), Iota(4));
  const std::string svg = f.ToSvg();
  EXPECT_EQ(XmlProblem(svg), "");
  EXPECT_EQ(PolylinePointCounts(svg), std::vector<int>{4});
  EXPECT_NE(svg.find("empty (no data)"), std::string::npos);
}

TEST(Figure, NoDataAtAllSaysSo) {
  Figure f("nothing", "x", "y");
  f.AddLine("nan", {kNaN}, {kNaN});
  const std::string svg = f.ToSvg();
  EXPECT_EQ(XmlProblem(svg), "");
  EXPECT_NE(svg.find(">no data</text>"), std::string::npos);
}

TEST(Figure, LogAxisSkipsNonPositiveValues) {
  Figure f;
  f.SetYLog().AddLine("decay", Iota(5), {100.0, 10.0, 0.0, 0.1, 0.01});
  const std::string svg = f.ToSvg();
  EXPECT_EQ(PolylinePointCounts(svg), (std::vector<int>{2, 2}));
  EXPECT_TRUE(std::regex_search(svg, std::regex("class=\"ytick\"[^>]*>100</text>")));
  EXPECT_TRUE(std::regex_search(svg, std::regex("class=\"ytick\"[^>]*>0.01</text>")));
}

TEST(Figure, LegendMovesToTheCornerWithoutData) {
  Figure f;  // a line from bottom left to top right: the top-left corner is free
  f.AddLine("rising", Iota(20), Iota(20));
  const std::string svg = f.ToSvg();
  const std::regex re("<g class=\"legend\"><rect x=\"([0-9.]+)\" y=\"([0-9.]+)\"");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, re));
  EXPECT_LT(std::stod(m[1].str()), 200.0);  // left part of a 720 px figure
  EXPECT_LT(std::stod(m[2].str()), 100.0);  // top
}

TEST(Figure, FixedRangeIsHonoured) {
  Figure f;
  f.SetXRange(0.0, 1.0).SetYRange(-5.0, 5.0).AddLine("l", {0.0, 100.0}, {0.0, 1.0});
  const std::string svg = f.ToSvg();
  EXPECT_TRUE(std::regex_search(svg, std::regex("class=\"xtick\"[^>]*>0.8</text>")));
  EXPECT_TRUE(std::regex_search(svg, std::regex("class=\"ytick\"[^>]*>-4</text>")));
}

TEST(Figure, BarChartDrawsOneRectPerFiniteValueAndLabelsCategories) {
  Figure f("Broken rate", "", "Rate (%)");
  f.AddBars("run A", {"arc", "scoop", "trapezoid"}, {90.0, 97.0, kNaN});
  f.AddBars("run B", {"arc", "scoop", "trapezoid"}, {85.0, 92.0, 88.0});
  const std::string svg = f.ToSvg();
  EXPECT_EQ(XmlProblem(svg), "");
  EXPECT_EQ(Count(svg, "class=\"bar\""), 5);
  for (const char* c : {">arc</text>", ">scoop</text>", ">trapezoid</text>", ">run A</text>"})
    EXPECT_NE(svg.find(c), std::string::npos) << c;
}

TEST(Figure, MismatchedSeriesLengthsThrow) {
  Figure f;
  EXPECT_THROW(f.AddLine("bad", Iota(3), Iota(4)), Error);
  EXPECT_THROW(f.AddBars("bad", {"a"}, {1.0, 2.0}), Error);
}

TEST(MultiPanel, StacksPanelsWithSeparateClipRegions) {
  Figure fit("Fit", "Time (s)", "Force (N)");
  fit.AddLine("exp", Iota(6), Iota(6));
  Figure res("", "Time (s)", "Residual (N)");
  res.SetSize(720, 200).AddMarkers("residual", Iota(6), {0, 1, -1, 0, 1, -1}).AddHLine(0.0);
  const std::string svg = MultiPanel({fit, res}, "Calibration").ToSvg();
  EXPECT_EQ(XmlProblem(svg), "");
  EXPECT_EQ(Count(svg, "<clipPath"), 2);
  EXPECT_EQ(Count(svg, "class=\"panel\""), 2);
  EXPECT_EQ(Count(svg, "class=\"hline\""), 1);
  EXPECT_NE(svg.find("height=\"670.00\""), std::string::npos);  // 30 title + 440 + 200
  EXPECT_NE(svg.find(">Calibration</text>"), std::string::npos);
}

TEST(Figure, SaveWritesTheFileAndNoTemporary) {
  const std::filesystem::path dir = std::filesystem::path(BPMCAL_TEST_TMP) / "svg_plot_save";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  Figure f;
  f.AddLine("s", Iota(3), Iota(3));
  f.Save(dir / "plot.svg");
  std::ifstream in(dir / "plot.svg");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), f.ToSvg());
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
}


// An empty panel states what is missing instead of inventing an axis such as -1..1.
TEST(Figure, EmptyPanelDrawsItsNoteAndNoTicks) {
  Figure f("Mass flow", "Time (s)", "Mass flow (g/s)");
  f.AddLine("simulation", {}, {}).SetEmptyNote("nothing has landed yet (t = 0.02 s)");
  const std::string svg = f.ToSvg();
  EXPECT_EQ(XmlProblem(svg), "");
  EXPECT_NE(svg.find(">nothing has landed yet (t = 0.02 s)</text>"), std::string::npos);
  EXPECT_EQ(Count(svg, "class=\"xtick\""), 0);
  EXPECT_EQ(Count(svg, "class=\"ytick\""), 0);
  EXPECT_EQ(svg.find(">-1</text>"), std::string::npos);
}

TEST(Figure, EmptyBarChartDrawsItsNoteAndNoCategories) {
  Figure f("Zones", "Zone", "Mass (g)");
  f.SetEmptyNote("no zone has mass");
  f.AddBars("simulation", {"1", "2"}, {kNaN, kNaN});
  const std::string svg = f.ToSvg();
  EXPECT_NE(svg.find(">no zone has mass</text>"), std::string::npos);
  EXPECT_EQ(Count(svg, "class=\"xtick\""), 0);
  EXPECT_EQ(Count(svg, "class=\"ytick\""), 0);
}

// Bars stand on zero: zero bars or positive bars get no tick below zero.
TEST(Figure, BarsOfNonNegativeValuesHaveNoNegativeTicks) {
  for (const std::vector<double>& values :
       {std::vector<double>{0.0, 0.0, 0.0}, std::vector<double>{0.0, 2.0, 5.0}}) {
    Figure f("Zones", "Zone", "Mass (g)");
    f.AddBars("simulation", {"1", "2", "3"}, values);
    const std::string svg = f.ToSvg();
    EXPECT_FALSE(std::regex_search(svg, std::regex("class=\"ytick\"[^>]*>-[0-9.]+</text>")))
        << svg;
    EXPECT_TRUE(std::regex_search(svg, std::regex("class=\"ytick\"[^>]*>0</text>")));
  }
}

}  // namespace
}  // namespace bpm::plot

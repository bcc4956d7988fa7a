// fit.svg (calibration/fit/fit_plot.h): the features the staged fit used are marked on the
// measured curve and the fitted values are listed, with unit and standard error.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "calibration/fit/fit_plot.h"

namespace bpm {
namespace {

// A curve rising 1 N per sample to 10 N at t = 1 s, then dropping to 5 N (the first fracture),
// then rising again to 14 N (compaction, which the bonds do not carry).
ForceCurve FractureCurve() {
  ForceCurve c;
  c.name = "block 1";
  for (int k = 0; k <= 40; ++k) {
    const double f = k <= 10 ? k : k <= 15 ? 10.0 - (k - 10) : 5.0 + 0.36 * (k - 15);
    c.time_s.push_back(0.1 * k);
    c.force_N.push_back(f);
  }
  return c;
}

CalibrationSummary StagedSummary() {
  CalibrationSummary s;
  s.strategy = CalibrationStrategy::kStaged;
  s.measured = {FractureCurve()};
  s.simulated = {FractureCurve()};
  FittedParameter p;
  p.param = BondParam::kCriticalNormal;
  p.value = 1.25e6;
  p.std_error = 3.0e4;
  p.relative_error = 0.024;
  s.parameters = {p};
  return s;
}

TEST(FitSvg, MarksTheFirstFractureAndTheElasticCutOfAStagedFit) {
  const std::string svg = FitSvg(CalibrationOptions{}, StagedSummary());
  EXPECT_NE(svg.find(">first fracture P</text>"), std::string::npos) << svg;
  EXPECT_NE(svg.find(">end of the elastic part (50 % of P)</text>"), std::string::npos);
  // Both marks as labelled vertical lines too (a single curve).
  const std::regex vline("class=\"vline\"");
  EXPECT_EQ(std::distance(std::sregex_iterator(svg.begin(), svg.end(), vline), std::sregex_iterator()),
            2);
  EXPECT_NE(svg.find(">elastic cut</text>"), std::string::npos);
}

TEST(FitSvg, TheFirstFractureMarkSitsAtTheFractureNotTheHighestForce) {
  // The fracture is near t = 1 s, the highest force (compaction) at t = 4 s: the line must be
  // drawn left of the middle of the time axis.
  const std::string svg = FitSvg(CalibrationOptions{}, StagedSummary());
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, std::regex("class=\"vline\" x1=\"([0-9.]+)\"")));
  EXPECT_LT(std::stod(m[1]), 0.5 * 720);
}

TEST(FitSvg, ListsFittedValuesWithUnitAndStandardError) {
  const std::string svg = FitSvg(CalibrationOptions{}, StagedSummary());
  EXPECT_NE(svg.find(">fitted values (standard error):</text>"), std::string::npos);
  EXPECT_NE(svg.find(std::string(">") + Name(BondParam::kCriticalNormal) +
                     " = 1.25e+06 Pa, s.e. 3e+04 (2.4 %)</text>"),
            std::string::npos)
      << svg;
}

TEST(FitSvg, AWholeCurveFitMarksNoStagedFeatures) {
  CalibrationSummary s = StagedSummary();
  s.strategy = CalibrationStrategy::kCurve;
  const std::string svg = FitSvg(CalibrationOptions{}, s);
  EXPECT_EQ(svg.find("first fracture"), std::string::npos);
  EXPECT_EQ(svg.find("elastic"), std::string::npos);
}

}  // namespace
}  // namespace bpm

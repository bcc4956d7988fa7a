// The strength stage's search (calibration/fit/strength_stage.h) on stub equations g_t in place
// of simulations: a root inside the fit's bounds is found, one beyond them is not followed past
// the bound, and the parameter that the bound stopped is reported at it (and so, by calibrate,
// as not determined). The case behind it: a blind block with R_B 3.2 mm fitted with --fit all,
// whose common strength factor ran to 3e-7 (sigma_c = 0.03 Pa, the default bounds 1e4-1e6 Pa).
#include <gtest/gtest.h>

#include <cmath>

#include "calibration/block/block.h"
#include "calibration/fit/calibrate.h"
#include "calibration/fit/strength_stage.h"
#include "calibration/instrument/instrument_reader.h"
#include "paper/defaults.h"

namespace bpm {
namespace {

MeasuredStrength Tests(int n) {
  MeasuredStrength m;
  for (int t = 0; t < n; ++t) {
    TextureTest test;
    test.kind = t == 0 ? TextureTestKind::kUniaxial : TextureTestKind::kPunch;
    m.groups.tests.push_back(test);
    m.noise.push_back(0.01);
  }
  return m;
}

StagedFitResult Stage(const CalibrationOptions& o, std::vector<BondParam> stage2) {
  StagedFitResult r;
  r.fitted = o.start;
  r.stage2 = std::move(stage2);
  return r;
}

CalibrationOptions Table1Start() {
  CalibrationOptions o;
  o.start = paper::Table1Bonds();  // sigma_c 1e5 Pa, tau_c 8e4 Pa
  o.threads = 1;
  return o;
}

// P proportional to sigma_c, matching the measured one at sigma_c = `root` Pa.
StrengthEquation SigmaRoot(double root) {
  return [root](const BondParameters& b, int) { return std::log(b.critical_normal_stress / root); };
}

TEST(StrengthStage, ARootInsideTheBoundsIsFoundAndNothingIsAtABound) {
  const CalibrationOptions o = Table1Start();
  StagedFitResult r = Stage(o, {BondParam::kCriticalNormal});
  RunStrengthStage(o, Tests(1), SigmaRoot(6.0e4), {}, &r);
  EXPECT_NEAR(r.fitted.critical_normal_stress / 6.0e4, 1.0, 0.01);
  ASSERT_EQ(r.strength_at_bound.size(), 1u);
  EXPECT_TRUE(r.strength_at_bound[0].empty()) << r.strength_at_bound[0];
}

TEST(StrengthStage, ACommonFactorStopsAtTheLowerBoundAndSaysSo) {
  const CalibrationOptions o = Table1Start();
  StagedFitResult r = Stage(o, {BondParam::kCriticalNormal});
  RunStrengthStage(o, Tests(1), SigmaRoot(0.03), {}, &r);  // the 3e-7 factor of the blind case
  EXPECT_DOUBLE_EQ(r.fitted.critical_normal_stress,
                   DefaultBounds(BondParam::kCriticalNormal).lower);
  ASSERT_EQ(r.strength_at_bound.size(), 1u);
  EXPECT_NE(r.strength_at_bound[0].find("at its lower bound"), std::string::npos)
      << r.strength_at_bound[0];
}

TEST(StrengthStage, BothStrengthsAsOneFactorStopAtTheTighterBound) {
  CalibrationOptions o = Table1Start();
  for (BondParam p : kAllBondParams) o.bounds.push_back(DefaultBounds(p));
  o.bounds[static_cast<int>(BondParam::kCriticalShear)].lower = 4.0e4;  // factor 0.5 of the start
  StagedFitResult r = Stage(o, {BondParam::kCriticalNormal, BondParam::kCriticalShear});
  RunStrengthStage(o, Tests(1), SigmaRoot(1.0e4), {}, &r);  // asks for factor 0.1
  EXPECT_DOUBLE_EQ(r.fitted.critical_shear_stress, 4.0e4);
  EXPECT_NEAR(r.fitted.critical_normal_stress, 5.0e4, 1e-6);  // the ratio is kept
  ASSERT_EQ(r.strength_at_bound.size(), 2u);
  EXPECT_NE(r.strength_at_bound[1].find("at its lower bound"), std::string::npos);
  EXPECT_NE(r.strength_at_bound[0].find("critical_shear_stress, which is at its lower bound"),
            std::string::npos)
      << r.strength_at_bound[0];
}

TEST(StrengthStage, IndependentFactorsStopAtTheUpperBoundOfTheOneBeyondIt) {
  const CalibrationOptions o = Table1Start();
  StagedFitResult r = Stage(o, {BondParam::kCriticalNormal, BondParam::kCriticalShear});
  // Uniaxial sees sigma_c only, the punch mostly tau_c; their roots: sigma_c 2e5 Pa (inside),
  // tau_c 1e7 Pa (above the upper bound 8e5 Pa).
  const StrengthEquation g = [](const BondParameters& b, int test) {
    const double s = std::log(b.critical_normal_stress / 2.0e5);
    const double t = std::log(b.critical_shear_stress / 1.0e7);
    return test == 0 ? s : 0.3 * s + 0.7 * t;
  };
  RunStrengthStage(o, Tests(2), g, {}, &r);
  ASSERT_TRUE(r.independent_strengths);
  EXPECT_LE(r.fitted.critical_shear_stress,
            DefaultBounds(BondParam::kCriticalShear).upper * (1 + 1e-12));
  EXPECT_GE(r.fitted.critical_normal_stress, DefaultBounds(BondParam::kCriticalNormal).lower);
  ASSERT_EQ(r.strength_at_bound.size(), 2u);
  EXPECT_NE(r.strength_at_bound[1].find("at its upper bound"), std::string::npos)
      << r.strength_at_bound[1];
  EXPECT_TRUE(r.strength_at_bound[0].empty()) << r.strength_at_bound[0];
}

// The smallest real case, through calibrate's report: sigma_c alone on the shipped synthetic curve
// (made at 1e5 Pa) with its bounds narrowed to 4e4-6e4 Pa: the fit stops at 6e4 and says that it
// is at its upper bound, not determined.
TEST(StrengthStage, CalibrateReportsAStrengthAtItsBoundAsNotDetermined) {
  CalibrationOptions o;
  o.fit = {BondParam::kCriticalNormal};
  o.start = paper::Table1Bonds();
  o.start.critical_normal_stress = 5.0e4;
  for (BondParam p : kAllBondParams) o.bounds.push_back(DefaultBounds(p));
  o.bounds[static_cast<int>(BondParam::kCriticalNormal)] = {4.0e4, 6.0e4};
  o.compression.method = CompressionMethod::kAccelerated;
  o.compression.speed_factor = 1200;  // as the shipped curve was made
  o.profiles = false;
  const ForceCurve c = ReadInstrumentFile(std::string(BPMCAL_SOURCE_DIR) +
                                          "/experiments_data/synthetic_table1_taxt.txt")
                           .curves.at(0);
  const Block block =
      LoadBlock(std::string(BPMCAL_SOURCE_DIR) + "/experiments_data/block_seed1.h5");
  const CalibrationSummary s = Calibrate(o, {c}, block);
  ASSERT_EQ(s.parameters.size(), 1u);
  EXPECT_DOUBLE_EQ(s.fitted.critical_normal_stress, 6.0e4) << s.FullReport();
  EXPECT_FALSE(s.parameters[0].determined) << s.FullReport();
  EXPECT_NE(s.parameters[0].reason.find("at its upper bound"), std::string::npos) << s.FullReport();
}

}  // namespace
}  // namespace bpm

// The staged fit's curve features as numbers (calibration/fit/curve_features.h), on a hand-made
// curve whose parts each feature must pick out: the elastic slope only up to half of the first
// fracture (the curve bends before it), the first fracture before the drop, the crushing peak
// of the compaction long after it.
#include <gtest/gtest.h>

#include "calibration/fit/curve_features.h"

namespace bpm {
namespace {

// 10 um per sample; 0.2 N per sample to 3 N (2e4 N/m), softer (0.1 N per sample) to the first
// fracture at 5 N, a drop to 3.5 N, then compaction rising to 20 N.
ForceCurve HandMadeCurve() {
  ForceCurve c;
  std::vector<double> f;
  for (int k = 0; k <= 15; ++k) f.push_back(0.2 * k);
  for (int k = 1; k <= 20; ++k) f.push_back(3.0 + 0.1 * k);
  for (int k = 0; k < 5; ++k) f.push_back(3.5);
  for (int k = 1; k <= 33; ++k) f.push_back(3.5 + 0.5 * k);
  for (std::size_t k = 0; k < f.size(); ++k) {
    c.time_s.push_back(0.1 * static_cast<double>(k));
    c.displacement_m.push_back(1e-5 * static_cast<double>(k));
  }
  c.force_N = f;
  return c;
}

TEST(CurveFeatures, SlopeUpToHalfTheFirstFractureThenFractureThenCrushingPeak) {
  const CurveFeatures f = MeasureCurveFeatures(HandMadeCurve(), 1, 0.1, 0.5);
  ASSERT_TRUE(f.strength.fracture);
  EXPECT_DOUBLE_EQ(f.strength.force, 5.0);
  EXPECT_EQ(f.strength.index, 35u);
  // Samples 0..13 (the first at or above 2.5 N is 2.6 N at k = 13): all on the 2e4 N/m line.
  EXPECT_NEAR(f.elastic_slope, 2.0e4, 1e-6);
  EXPECT_DOUBLE_EQ(f.elastic_end, 1.3);
  EXPECT_DOUBLE_EQ(f.crushing_peak, 3.5 + 0.5 * 33);
}

TEST(CurveFeatures, ElasticFractionMovesTheEndOfTheSlope) {
  // To 90 % of P the fit takes the softer part too: a lower slope.
  const CurveFeatures f = MeasureCurveFeatures(HandMadeCurve(), 1, 0.1, 0.9);
  EXPECT_LT(f.elastic_slope, 1.9e4);
  EXPECT_GT(f.elastic_slope, 1.0e4);
}

TEST(CurveFeatures, SlopeUpToAGivenTimeTakesTheSamplesUpToIt) {
  const ForceCurve c = HandMadeCurve();
  EXPECT_NEAR(ElasticSlopeUpTo(c, 1.3), 2.0e4, 1e-6);
  EXPECT_NEAR(ElasticSlopeUpTo(c, 1.5), 2.0e4, 1e-6);  // k = 15 is still on the line
  EXPECT_LT(ElasticSlopeUpTo(c, 3.5), 1.9e4);          // the softer part after it
  EXPECT_EQ(ElasticSlopeUpTo(c, 0.0), 0.0);            // one sample: no slope
}

TEST(CurveFeatures, WithoutDisplacementTheSlopeIsOnTime) {
  ForceCurve c = HandMadeCurve();
  c.displacement_m.clear();
  EXPECT_NEAR(MeasureCurveFeatures(c, 1, 0.1, 0.5).elastic_slope, 2.0, 1e-9);  // N/s
}

TEST(CurveFeatures, DefaultsAreTheCalibrationOptionsOnes) {
  const ForceCurve c = HandMadeCurve();
  const CurveFeatures d = MeasureDefaultCurveFeatures(c);
  const CurveFeatures e = MeasureCurveFeatures(c, 5, 0.1, 0.5);
  EXPECT_EQ(d.strength.index, e.strength.index);
  EXPECT_DOUBLE_EQ(d.crushing_peak, e.crushing_peak);
  EXPECT_DOUBLE_EQ(d.elastic_slope, e.elastic_slope);
}

}  // namespace
}  // namespace bpm

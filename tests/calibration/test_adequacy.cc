// Model adequacy (calibration/fit/adequacy.h): the noise estimate against known noise, the verdict
// on curves that match, miss over the whole curve, or miss only the peak, and a calibration that
// cannot reach its curve never reporting a parameter as determined.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "calibration/block/block.h"
#include "calibration/compression/compression.h"
#include "calibration/compression/synthetic_curve.h"
#include "calibration/fit/adequacy.h"
#include "calibration/fit/calibrate.h"
#include "paper/defaults.h"

namespace bpm {
namespace {

// Gaussian noise from a fixed 64-bit stream by Box-Muller (the same numbers on every platform).
std::vector<double> Noise(int n, double sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto u = [&] { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; };
  std::vector<double> e;
  for (int k = 0; k < n; ++k)
    e.push_back(sigma * std::sqrt(-2.0 * std::log(u())) * std::cos(2.0 * M_PI * u()));
  return e;
}

ForceCurve Curve(const std::string& name, const std::vector<double>& f) {
  ForceCurve c;
  c.name = name;
  for (std::size_t k = 0; k < f.size(); ++k) c.time_s.push_back(0.01 * k);
  c.force_N = f;
  return c;
}

// A compression-like curve: a rise to 10 N at sample 300, sudden drops (fractures), a tail.
std::vector<double> Shape(int n) {
  std::vector<double> f;
  for (int k = 0; k < n; ++k) {
    double v = k < 300 ? 10.0 * k / 300.0 : 10.0 - 0.01 * (k - 300);
    if (k > 150) v -= 0.5;  // fractures: steps
    if (k > 220) v -= 0.8;
    f.push_back(v);
  }
  return f;
}

TEST(RobustNoise, RecoversTheScatterOfACurveWithFracturesWithin15Percent) {
  std::vector<double> f = Shape(600);
  const std::vector<double> e = Noise(600, 0.05, 3);
  for (std::size_t k = 0; k < f.size(); ++k) f[k] += e[k];
  EXPECT_NEAR(RobustNoise(f), 0.05, 0.15 * 0.05);
  EXPECT_LT(RobustNoise(Shape(600)), 1e-12) << "a piecewise-linear curve has no scatter";
}

TEST(JudgeAdequacy, SaysWhichCurveMissesAndByHowMuch) {
  const std::vector<double> f = Shape(600);
  const ForceCurve m = Curve("block A", f);
  Adequacy same = JudgeAdequacy({m}, {m}, {m});
  EXPECT_TRUE(same.adequate) << same.Verdict();
  EXPECT_DOUBLE_EQ(same.curves[0].rms, 0.0);

  std::vector<double> low = f;
  for (double& v : low) v *= 0.7;  // 30 % low everywhere
  const Adequacy miss = JudgeAdequacy({m}, {m}, {Curve("sim", low)});
  EXPECT_FALSE(miss.adequate);
  EXPECT_NEAR(miss.curves[0].peak, -0.3, 1e-12);
  EXPECT_NE(miss.Verdict().find("INADEQUATE"), std::string::npos);
  EXPECT_NE(miss.Verdict().find("block A"), std::string::npos) << miss.Verdict();

  std::vector<double> spike = f;
  spike[300] *= 1.2;  // only the peak is off: RMS small, the peak 20 % high
  const Adequacy peak = JudgeAdequacy({m}, {m}, {Curve("sim", spike)});
  EXPECT_LT(peak.curves[0].rms, 0.1);
  EXPECT_NEAR(peak.curves[0].peak, 0.2, 1e-9);
  EXPECT_FALSE(peak.adequate);
}

// The elastic part of the Table 1 curve, fitted for S_n from a start four times too stiff with
// the search box pinned near the start: the fit converges (to its bound) with small error bars,
// yet misses the curve. Without the adequacy verdict S_n was reported determined.
TEST(Calibrate, AFitThatMissesTheCurveDeterminesNothing) {
  const Block block =
      LoadBlock(std::string(BPMCAL_SOURCE_DIR) + "/experiments_data/block_seed1.h5");
  CompressionOptions c;
  c.method = CompressionMethod::kAccelerated;
  c.speed_factor = 1200;
  c.max_displacement = 0.3e-3;
  const BondParameters truth = paper::Table1Bonds();
  // No noise; the instrument's 0.1 g rounding only.
  const ForceCurve curve = NoisyCurve(RunCompression(block, truth, c), 0.0, 1, "elastic part");
  CalibrationOptions o;
  o.strategy = CalibrationStrategy::kCurve;
  o.fit = {BondParam::kNormalStiffness};
  o.start = truth;
  o.start.normal_stiffness_per_area *= 4.0;
  o.bounds.resize(kAllBondParams.size());
  for (std::size_t k = 0; k < kAllBondParams.size(); ++k) o.bounds[k] = DefaultBounds(kAllBondParams[k]);
  o.bounds[static_cast<int>(BondParam::kNormalStiffness)] = {3.9 * truth.normal_stiffness_per_area,
                                                            4.1 * truth.normal_stiffness_per_area};
  o.compression = c;
  o.grid_points = 200;  // many points: a small linearised error bar despite the misfit
  o.profiles = false;
  o.max_iterations = 5;
  const CalibrationSummary s = Calibrate(o, {curve}, block);
  ASSERT_EQ(s.parameters.size(), 1u);
  EXPECT_FALSE(s.adequacy.adequate) << s.FullReport();
  EXPECT_GT(s.adequacy.curves[0].rms, 0.15) << s.FullReport();
  EXPECT_FALSE(s.parameters[0].determined) << s.FullReport();
  EXPECT_NE(s.parameters[0].suggestion.find("bond radius"), std::string::npos);
  EXPECT_NE(s.parameters[0].reason.find("does not reproduce"), std::string::npos)
      << s.parameters[0].reason;
  // The linearised error bar alone would have called it determined: small and untied.
  EXPECT_LT(s.parameters[0].relative_error, 0.25) << s.FullReport();
}

}  // namespace
}  // namespace bpm

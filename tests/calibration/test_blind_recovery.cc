// Blind recovery (issue 23, item 5), the suite's fast version of bench/bench_blind_recovery.cc:
// curves made at hidden bonds other than Table 1, whose shear strength is weak against the
// normal one (tau_c / sigma_c = 0.6, Table 1: 0.8) yet still above what fails a uniaxial block
// in shear, with 1 % force noise; S_n held at its hidden value and the curves shorter than the
// bench's, so that it runs in seconds.
#include <gtest/gtest.h>

#include <iostream>

#include "calibration/block/block.h"
#include "calibration/fit/calibrate.h"
#include "paper/defaults.h"
#include "../support/simulated_curves.h"

namespace bpm {
namespace {

using testing::Accelerated;
using testing::Punch;
using testing::ShippedBlock;

BondParameters Hidden() {  // as bench_blind_recovery's
  BondParameters b = paper::Table1Bonds();
  b.normal_stiffness_per_area = 4.5e9;
  b.shear_stiffness_per_area = 3.0e8;
  b.critical_normal_stress = 1.2e5;
  b.critical_shear_stress = 7.2e4;
  return b;
}

// The hidden block's curve of `test`, every sample x (1 + 0.01 N(0, 1)).
ForceCurve NoisyHiddenCurve(const TextureTest& test, double max_displacement, std::uint64_t seed) {
  const ForceCurve f = testing::SimulatedCurve(Hidden(), test, max_displacement, "hidden");
  return testing::WithForceNoise(f, 0.01, seed);
}

// From sigma_c x 2 and tau_c x 0.5 (a start at which even the uniaxial block fails in shear):
// with a punch both strengths come back within 10 % and are reported determined; the uniaxial
// curve alone reports tau_c as not determined.
TEST(BlindRecovery, UniaxialAndPunchRecoverAWeakShearStrengthThatUniaxialAloneLeavesUndetermined) {
  const TextureTest punch = Punch();
  // The first fractures are near 0.55 mm (uniaxial) and 0.75 mm (punch).
  const ForceCurve uni = NoisyHiddenCurve(TextureTest{}, 1.0e-3, 1);
  const ForceCurve pun = NoisyHiddenCurve(punch, 1.2e-3, 2);
  CalibrationOptions o;
  o.start = Hidden();
  o.start.critical_normal_stress *= 2.0;
  o.start.critical_shear_stress *= 0.5;
  o.fit = {BondParam::kCriticalNormal, BondParam::kCriticalShear};
  o.compression = Accelerated();
  o.profiles = false;
  const BondParameters h = Hidden();

  const CalibrationSummary joint = Calibrate(o, {{uni, TextureTest{}}, {pun, punch}}, ShippedBlock());
  EXPECT_NEAR(joint.fitted.critical_normal_stress / h.critical_normal_stress, 1.0, 0.10)
      << joint.FullReport();
  EXPECT_NEAR(joint.fitted.critical_shear_stress / h.critical_shear_stress, 1.0, 0.10)
      << joint.FullReport();
  ASSERT_EQ(joint.parameters.size(), 2u);
  for (const auto& p : joint.parameters) {
    EXPECT_TRUE(p.determined) << joint.FullReport();
    std::cout << Name(p.param) << " / hidden " << p.value / Get(h, p.param) << ", SE "
              << 100 * p.relative_error << " %\n";  // the figures docs/calibration.md quotes
  }

  const CalibrationSummary alone = Calibrate(o, std::vector<TestCurve>{{uni, TextureTest{}}}, ShippedBlock());
  ASSERT_EQ(alone.parameters[1].param, BondParam::kCriticalShear);
  EXPECT_FALSE(alone.parameters[1].determined) << alone.FullReport();
}

}  // namespace
}  // namespace bpm

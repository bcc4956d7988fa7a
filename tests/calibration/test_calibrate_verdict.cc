// What calibrate says about a fit (calibrate.h): the default fit is what the data determine
// (DefaultFit), parameters not fitted are reported as fixed (not as "not determined"), one verdict
// line names what was determined, what not and what was fixed and whether the curve is
// reproduced, and the cost line says which cost is which.
#include <gtest/gtest.h>

#include <string>

#include "calibration/fit/calibrate.h"

namespace bpm {
namespace {

using K = TextureTestKind;

TEST(DefaultFit, IsWhatTheTestsDetermineAndNeverTheBondRadius) {
  using P = BondParam;
  EXPECT_EQ(DefaultFit({K::kUniaxial}), (std::vector<P>{P::kNormalStiffness, P::kCriticalNormal}));
  EXPECT_EQ(DefaultFit({K::kUniaxial, K::kUniaxial}),
            (std::vector<P>{P::kNormalStiffness, P::kCriticalNormal}));
  EXPECT_EQ(DefaultFit({K::kUniaxial, K::kPunch}),
            (std::vector<P>{P::kNormalStiffness, P::kCriticalNormal, P::kCriticalShear}));
  EXPECT_EQ(DefaultFit({K::kUniaxial, K::kPunch, K::kBend}),
            (std::vector<P>{P::kNormalStiffness, P::kShearStiffness, P::kCriticalNormal,
                            P::kCriticalShear}));
}

// S_n determined, sigma_c not, the other three fixed; the one curve reproduced.
CalibrationSummary Summary(bool sigma_determined, bool adequate) {
  CalibrationSummary s;
  FittedParameter sn;
  sn.param = BondParam::kNormalStiffness;
  sn.value = 3e9;
  FittedParameter sig;
  sig.param = BondParam::kCriticalNormal;
  sig.value = 1e5;
  sig.determined = sigma_determined;
  s.parameters = {sn, sig};
  s.fixed = {BondParam::kShearStiffness, BondParam::kCriticalShear, BondParam::kDiskRadius};
  s.strategy = CalibrationStrategy::kStaged;
  s.initial_cost = 2e-7;
  s.final_cost = 1.3e-4;
  CurveAdequacy c;
  c.rms = adequate ? 0.031 : 0.316;
  c.peak = adequate ? -0.02 : -0.68;
  c.reproduced = adequate;
  s.adequacy.curves = {c};
  s.adequacy.adequate = adequate;
  return s;
}

TEST(CalibrationVerdict, NamesTheDeterminedTheUndeterminedAndTheFixedAndTheAdequacy) {
  const std::string v = Summary(false, true).Verdict();
  EXPECT_EQ(v.rfind("verdict: S_n determined; sigma_c NOT determined; S_t, tau_c and R_B fixed", 0),
            0u) << v;
  EXPECT_NE(v.find("the model reproduces the curve (RMS misfit 3.1 % of the peak, peak -2 %"),
            std::string::npos) << v;
  EXPECT_EQ(v.find("NOTHING"), std::string::npos) << v;
  EXPECT_EQ(Summary(true, true).DeterminedCount(), 2);
}

TEST(CalibrationVerdict, ANotReproducedCurveAndNothingDeterminedSaySoLoudly) {
  CalibrationSummary s = Summary(false, false);
  s.parameters[0].determined = false;
  const std::string v = s.Verdict();
  EXPECT_NE(v.find("S_n and sigma_c NOT determined"), std::string::npos) << v;
  EXPECT_NE(v.find("does NOT reproduce the curve (RMS misfit 31.6 %"), std::string::npos) << v;
  EXPECT_NE(v.find("NOTHING DETERMINED"), std::string::npos) << v;
  EXPECT_EQ(s.DeterminedCount(), 0);
}

TEST(CalibrationReport, FixedParametersReadFixedAndTheCostsSayWhichIsWhich) {
  const CalibrationSummary s = Summary(true, true);
  const std::string full = s.FullReport();
  // Each fixed parameter has a row that says so, not "NO" (not determined).
  for (const char* name : {"shear_stiffness_per_area", "critical_shear_stress", "disk_radius"}) {
    const auto at = full.find(std::string(name) + " ");
    ASSERT_NE(at, std::string::npos) << full;
    const std::string row = full.substr(at, full.find('\n', at) - at);
    EXPECT_NE(row.find("fixed (start value, not fitted)"), std::string::npos) << row;
  }
  // The staged fit's whole-curve cost rose from a start at the data's own parameters: the line
  // names both numbers and why, rather than "cost 2e-07 -> 0.00013".
  const std::string brief = s.BriefReport();
  EXPECT_EQ(brief.find(" -> "), std::string::npos) << brief;
  EXPECT_NE(brief.find("2e-07 at the start, 0.00013 at the result"), std::string::npos) << brief;
  EXPECT_NE(brief.find("not this cost"), std::string::npos) << brief;
}

}  // namespace
}  // namespace bpm

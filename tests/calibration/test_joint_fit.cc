// Joint calibration of several texture-analyser tests (calibration/fit/test_curve.h): the --data
// names, one objective whose curves are each simulated with their own test and weigh the same,
// the staged fit's strengths told apart by a punch that uniaxial compression cannot, and the
// information by test.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "calibration/block/block.h"
#include "calibration/fit/calibrate.h"
#include "calibration/fit/calibration_objective.h"
#include "calibration/fit/test_curve.h"
#include "calibration/fit/test_information.h"
#include "paper/defaults.h"
#include "util/error.h"
#include "../support/simulated_curves.h"

namespace bpm {
namespace {

using testing::Accelerated;
using testing::Punch;
using testing::ShippedBlock;
using testing::SimulatedCurve;

TEST(DataArgument, ABareFileIsUniaxialAndAPrefixNamesTheTest) {
  EXPECT_EQ(ParseDataArgument("a/b.txt").kind, TextureTestKind::kUniaxial);
  EXPECT_EQ(ParseDataArgument("a/b.txt").path, "a/b.txt");
  EXPECT_EQ(ParseDataArgument("punch:a/b.txt").kind, TextureTestKind::kPunch);
  EXPECT_EQ(ParseDataArgument("punch:a/b.txt").path, "a/b.txt");
  EXPECT_EQ(ParseDataArgument("bend:c.txt").kind, TextureTestKind::kBend);
  EXPECT_EQ(ParseDataArgument("uniaxial:c.txt").kind, TextureTestKind::kUniaxial);
  // A colon after a path character is part of the file name.
  EXPECT_EQ(ParseDataArgument("./punch:c.txt").path, "./punch:c.txt");
  EXPECT_EQ(ParseDataArgument("./punch:c.txt").kind, TextureTestKind::kUniaxial);
}

TEST(DataArgument, AnUnknownTestNameIsAnInputErrorNamingTheKnownOnes) {
  try {
    ParseDataArgument("twist:c.txt");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 2);
    EXPECT_NE(std::string(e.what()).find("unknown test 'twist'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("punch:FILE"), std::string::npos) << e.what();
  }
}

// A uniaxial and a punch curve made at Table 1: at Table 1 the objective reproduces both (the
// same block, bonds and dynamics), which it can only if each is simulated as its own test: at
// 0.6 mm past the trigger the probe carries twice the platen's force (it starts lower, at the
// highest granule under it).
TEST(JointObjective, EachCurveIsSimulatedWithItsOwnTest) {
  const BondParameters t1 = paper::Table1Bonds();
  CalibrationOptions o;
  o.start = t1;
  o.fit = {BondParam::kNormalStiffness};
  o.compression = Accelerated();
  const std::vector<TestCurve> curves = {
      {SimulatedCurve(t1, TextureTest{}, 0.6e-3), TextureTest{}},
      {SimulatedCurve(t1, Punch(), 0.6e-3), Punch()}};
  CurveObjective obj(o, curves, ShippedBlock());
  ASSERT_EQ(obj.tests().size(), 2u);
  Eigen::VectorXd r;
  ASSERT_TRUE(obj.Residuals(Eigen::VectorXd::Zero(1), &r));
  EXPECT_LT(r.cwiseAbs().maxCoeff(), 0.02 / std::sqrt(60.0)) << r.transpose();
  const auto sim = obj.SimulatedCurves(Eigen::VectorXd::Zero(1));
  EXPECT_GT(sim[1].force_N.back(), 1.5 * sim[0].force_N.back());
}

// Each curve's residuals are normalised by its own peak and sample count: a curve that lies 10 %
// of its own peak above the model everywhere adds the same cost whether it is the short punch
// or the long uniaxial curve of several times the force, so no curve dominates by its length or
// its force.
TEST(JointObjective, EveryCurveWeighsTheSameWhateverItsPeakAndLength) {
  const BondParameters t1 = paper::Table1Bonds();
  CalibrationOptions o;
  o.start = t1;
  o.fit = {BondParam::kNormalStiffness};
  o.compression = Accelerated();
  o.post_peak_weight = 1.0;
  ForceCurve uni = SimulatedCurve(t1, TextureTest{}, 1.6e-3);
  ForceCurve punch = SimulatedCurve(t1, Punch(), 0.5e-3);
  const double uni_peak = *std::max_element(uni.force_N.begin(), uni.force_N.end());
  const double punch_peak = *std::max_element(punch.force_N.begin(), punch.force_N.end());
  ASSERT_GT(uni_peak, 3.0 * punch_peak);
  ASSERT_GT(uni.time_s.back(), 3.0 * punch.time_s.back());
  for (double& f : uni.force_N) f += 0.1 * uni_peak;
  for (double& f : punch.force_N) f += 0.1 * punch_peak;
  CurveObjective obj(o, {{uni, TextureTest{}}, {punch, Punch()}}, ShippedBlock());
  Eigen::VectorXd r;
  ASSERT_TRUE(obj.Residuals(Eigen::VectorXd::Zero(1), &r));
  const int split = obj.first_row(1);
  const double cost_uni = r.head(split).squaredNorm(), cost_punch = r.tail(r.size() - split).squaredNorm();
  EXPECT_NEAR(cost_uni / cost_punch, 1.0, 1e-3) << cost_uni << " " << cost_punch;
}

// Uniaxial and punch curves made at Table 1 (noise-free, shorter than the shipped ones), S_n
// held at Table 1: from
// sigma_c x 0.5 and tau_c x 2 the staged fit gives each strength its own factor and both come
// back within 5 %, determined; the information by test says that neither test alone determines
// tau_c (one first fracture, two strengths). That the uniaxial curve alone then reports tau_c as
// not determined: BlindRecovery.* (test_blind_recovery.cc).
TEST(JointStagedFit, APunchTellsTheStrengthsApartThatUniaxialCompressionCannot) {
  const BondParameters t1 = paper::Table1Bonds();
  CalibrationOptions o;
  o.start = t1;
  o.start.critical_normal_stress *= 0.5;
  o.start.critical_shear_stress *= 2.0;
  o.fit = {BondParam::kCriticalNormal, BondParam::kCriticalShear};
  o.compression = Accelerated();
  o.profiles = false;
  // Shorter curves than shipped keep the test fast: the first fractures are at 0.54 and 0.72 mm.
  const ForceCurve uni = SimulatedCurve(t1, TextureTest{}, 1.0e-3);
  const ForceCurve punch = SimulatedCurve(t1, Punch(), 1.2e-3);
  const CalibrationSummary joint = Calibrate(o, {{uni, TextureTest{}}, {punch, Punch()}}, ShippedBlock());
  ASSERT_EQ(joint.parameters.size(), 2u);
  EXPECT_NEAR(joint.fitted.critical_normal_stress / t1.critical_normal_stress, 1.0, 0.05)
      << joint.FullReport();
  EXPECT_NEAR(joint.fitted.critical_shear_stress / t1.critical_shear_stress, 1.0, 0.05)
      << joint.FullReport();
  for (const auto& p : joint.parameters) EXPECT_TRUE(p.determined) << joint.FullReport();
  // The information by test: uniaxial, punch, all; neither test alone determines both.
  ASSERT_EQ(joint.information.size(), 3u);
  EXPECT_FALSE(joint.information[0].determined[1]) << joint.FullReport();
  EXPECT_TRUE(joint.information[2].determined[0] && joint.information[2].determined[1])
      << joint.FullReport();
}

TEST(TestInformation, AParameterNoRowSeesIsNotDeterminedAndAddingARowThatSeesItDeterminesIt) {
  Eigen::MatrixXd first = Eigen::MatrixXd::Zero(2, 2), second = Eigen::MatrixXd::Zero(2, 2);
  first(0, 0) = 1e4;  // sd 1 % for parameter 0, nothing on parameter 1
  second(1, 1) = 1e2;  // sd 10 % for parameter 1
  const auto info = InformationByTest({"uniaxial", "punch"}, {first, second});
  ASSERT_EQ(info.size(), 3u);
  EXPECT_TRUE(info[0].determined[0]);
  EXPECT_FALSE(info[0].determined[1]);
  EXPECT_TRUE(std::isinf(info[0].relative_error[1]));
  EXPECT_NEAR(info[2].relative_error[1], 0.1, 1e-12);
  EXPECT_TRUE(info[2].determined[1]);
  const auto lines = WhatEachTestAdds({BondParam::kCriticalNormal, BondParam::kCriticalShear}, info);
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines[0].find("adding punch to uniaxial determines: critical_shear_stress"), std::string::npos)
      << lines[0];
}

}  // namespace
}  // namespace bpm

// Calibration: recovery of a known bond parameter from a synthetic curve made by the same model
// (the Ceres example-style test: generate from known truth, recover it), and bad input rejected
// before any simulation.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "calibration/block/block.h"
#include "calibration/compression/synthetic_curve.h"
#include "calibration/fit/calibrate.h"
#include "paper/defaults.h"
#include "util/error.h"

namespace bpm {
namespace {

const Block& ShippedBlock() {
  static const Block b = LoadBlock(std::string(BPMCAL_SOURCE_DIR) + "/experiments_data/block_seed1.h5");
  return b;
}

CompressionOptions FastCompression(double max_displacement) {
  CompressionOptions c;
  c.method = CompressionMethod::kAccelerated;
  c.speed_factor = 1200;
  c.max_displacement = max_displacement;
  return c;
}

ForceCurve TruthCurve(const BondParameters& truth, double max_displacement, int* broken) {
  const CompressionResult r = RunCompression(ShippedBlock(), truth, FastCompression(max_displacement));
  *broken = r.bonds_broken;
  ForceCurve c;
  c.name = "truth";
  c.time_s = r.time_s;
  c.displacement_m = r.displacement_m;
  c.force_N = r.force_N;
  return c;
}

// The elastic part of the curve (0.3 mm: no bond fails there for S_n up to 2x Table 1) is a smooth function of
// S_n, so Levenberg-Marquardt must find Table 1 again from a factor-2 start. (Past the first
// failures the objective is rough: docs/calibration.md.)
TEST(Calibrate, RecoversNormalStiffnessFromTheElasticPartStartingOffByTwoEitherWay) {
  const BondParameters truth = paper::Table1Bonds();
  int broken = -1;
  const ForceCurve curve = TruthCurve(truth, 0.3e-3, &broken);
  ASSERT_EQ(broken, 0) << "the test's premise: no bond fails in the fitted part";
  for (double factor : {2.0, 0.5}) {
    SCOPED_TRACE(factor);
    CalibrationOptions o;
    o.strategy = CalibrationStrategy::kCurve;  // the whole-curve Levenberg-Marquardt path
    o.fit = {BondParam::kNormalStiffness};
    o.start = truth;
    o.start.normal_stiffness_per_area *= factor;
    o.compression = FastCompression(0.3e-3);
    o.grid_points = 30;
    o.profiles = false;
    o.max_iterations = 15;
    const CalibrationSummary s = Calibrate(o, {curve}, ShippedBlock());
    ASSERT_EQ(s.parameters.size(), 1u);
    EXPECT_NEAR(s.parameters[0].value / truth.normal_stiffness_per_area, 1.0, 0.05) << s.FullReport();
    EXPECT_LT(s.final_cost, 0.01 * s.initial_cost);
    EXPECT_TRUE(s.parameters[0].determined) << s.FullReport();
    EXPECT_TRUE(s.adequacy.adequate) << s.FullReport();
    EXPECT_GT(s.parameters[0].std_error, 0.0);
  }
}

TEST(CalibrationOptions, StartOutsideBoundsIsRejectedBeforeAnySimulation) {
  CalibrationOptions o;
  o.start = paper::Table1Bonds();
  o.start.critical_normal_stress = 1e9;  // far above the default upper bound 1e6 Pa
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("critical_normal_stress"), std::string::npos) << why;
  EXPECT_NE(why.find("outside its bounds"), std::string::npos) << why;
  try {
    Calibrate(o, std::vector<ForceCurve>{}, ShippedBlock());
    FAIL() << "expected an input error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kInput);
  }
}

TEST(Calibrate, CurveWithoutPeakIsRejected) {
  CalibrationOptions o;
  o.start = paper::Table1Bonds();
  ForceCurve flat;
  flat.name = "flat";
  for (int k = 0; k < 20; ++k) {
    flat.time_s.push_back(0.1 * k);
    flat.force_N.push_back(0.0);
  }
  try {
    Calibrate(o, {flat}, ShippedBlock());
    FAIL() << "expected an input error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kInput);
  }
}

TEST(CalibrateCli, UnknownParameterNameExitsWithTwoAndWritesNothing) {
  const std::string out = std::string(BPMCAL_TEST_TMP) + "/calibrate_cli_unknown";
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(BPMCAL_BINARY) + " calibrate --data " + BPMCAL_SOURCE_DIR +
                          "/experiments_data/synthetic_table1_taxt.txt --fit sn,banana --out " +
                          out + " > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CalibrateCli, MissingDataFileExitsWithTwo) {
  const std::string out = std::string(BPMCAL_TEST_TMP) + "/calibrate_cli_missing";
  const std::string cmd = std::string(BPMCAL_BINARY) + " calibrate --data /nonexistent/file.txt --out " +
                          out + " > /dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace bpm

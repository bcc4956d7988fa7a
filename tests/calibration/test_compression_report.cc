// Run folders of `bpmcal compress` read back (for --reference): the curve and summary round-trip,
// and a damaged curve is bad input naming the file, line and field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bond_model/error.h"
#include "bond_model/paper_defaults.h"
#include "calibration/block.h"
#include "calibration/compression_report.h"

namespace bpm {
namespace {

CompressionResult Curve() {
  CompressionResult r;
  r.method = "explicit";
  r.displacement_m = {0.0, 1e-5, 2e-5, 3e-5};
  r.force_N = {0.05, 1.0, 2.5, 2.0};
  for (double d : r.displacement_m) r.time_s.push_back(d / (5e-3 / 60.0));
  r.peak_force = 2.5;
  r.displacement_at_peak = 2e-5;
  r.wall_time = 12.5;
  r.steps = 1234;
  return r;
}

TEST(CompressionRun, ReadsBackTheCurveAndSummaryItWrote) {
  Block block;
  block.positions = {Vec3(0, 0, 1e-3)};
  block.radii = {1e-3};
  const std::string dir = std::string(BPMCAL_TEST_TMP) + "/compression_run_roundtrip";
  const CompressionResult a = Curve();
  WriteCompressionOutputs(dir, block, paper::Table1Bonds(), CompressionOptions{}, a, std::nullopt);
  const CompressionResult b = ReadCompressionRun(dir);
  ASSERT_EQ(b.force_N.size(), a.force_N.size());
  for (std::size_t k = 0; k < a.force_N.size(); ++k) {
    EXPECT_DOUBLE_EQ(b.force_N[k], a.force_N[k]);
    EXPECT_NEAR(b.displacement_m[k], a.displacement_m[k], 1e-15);
  }
  EXPECT_DOUBLE_EQ(b.peak_force, 2.5);
  EXPECT_NEAR(b.displacement_at_peak, 2e-5, 1e-15);
  EXPECT_EQ(b.method, "explicit");
  EXPECT_DOUBLE_EQ(b.wall_time, 12.5);
  EXPECT_EQ(b.steps, 1234);
  const CurveDifference same = CompareCurves(a, b);
  EXPECT_LT(same.rms_before_peak, 1e-12);
}

TEST(CompressionRun, DamagedCurveIsBadInputNamingLineAndField) {
  const std::string dir = std::string(BPMCAL_TEST_TMP) + "/compression_run_damaged";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/force_time.csv") << "time_s,displacement_mm,force_N\n0,0,0.1\n0.1,0.01,abc\n";
  std::ofstream(dir + "/summary.json") << "{\"method\": \"explicit\"}\n";
  try {
    ReadCompressionRun(dir);
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("force_time.csv"), std::string::npos) << what;
    EXPECT_NE(what.find("force_time.csv:3"), std::string::npos) << what;
    EXPECT_NE(what.find("force_N"), std::string::npos) << what;
    EXPECT_EQ(e.category(), ErrorCategory::kInput);
  }
}

}  // namespace
}  // namespace bpm

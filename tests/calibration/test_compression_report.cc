// Run folders of `bpmcal compress` read back (for --reference): the curve and summary round-trip,
// and a damaged curve is bad input naming the file, line and field.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "calibration/block/block.h"
#include "calibration/compression/compression_report.h"
#include "paper/defaults.h"
#include "util/error.h"
#include "util/plot_export.h"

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

TEST(CompressionRun, WritesForceAgainstDisplacementInMillimetresBesideForceAgainstTime) {
  Block block;
  block.positions = {Vec3(0, 0, 1e-3)};
  block.radii = {1e-3};
  const std::filesystem::path dir =
      std::filesystem::path(BPMCAL_TEST_TMP) / "compression_run_force_distance";
  std::filesystem::remove_all(dir);
  WriteCompressionOutputs(dir.string(), block, paper::Table1Bonds(), CompressionOptions{}, Curve(),
                          std::nullopt);
  std::vector<std::string> plots = {"force_time.svg", "force_distance.svg"};
  if (plot::ImageExportAvailable())
    plots.insert(plots.end(),
                 {"force_time.png", "force_time.pdf", "force_distance.png", "force_distance.pdf"});
  for (const auto& f : plots) EXPECT_TRUE(std::filesystem::is_regular_file(dir / f)) << f;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".partial") << e.path();
  std::ifstream in(dir / "force_distance.svg");
  const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(svg.find(">Displacement (mm)</text>"), std::string::npos) << svg;
  EXPECT_NE(svg.find(">Force (N)</text>"), std::string::npos);
  // The curve ends at 0.03 mm (3e-5 m): the axis is in mm, so a tick reads 0.03, not 3e-05.
  EXPECT_NE(svg.find(">0.03</text>"), std::string::npos) << svg;
  EXPECT_EQ(svg.find("e-05<"), std::string::npos);
}

// A brittle curve: rises linearly (1 N per 0.01 mm) to a first fracture of 10 N at 0.1 mm, drops
// to 5 N, then crushes up to 30 N. `other` is the same curve with the force x 1.1 everywhere.
CompressionResult Brittle(double scale) {
  CompressionResult r;
  r.method = "explicit";
  for (int k = 0; k <= 40; ++k) {
    const double d = k * 1e-5;  // m
    double f = k <= 10 ? k * 1.0 : k <= 15 ? 5.0 : 5.0 + (k - 15);
    f *= scale;
    r.displacement_m.push_back(d);
    r.time_s.push_back(d / (5e-3 / 60.0));
    r.force_N.push_back(f);
    if (f > r.peak_force) {
      r.peak_force = f;
      r.displacement_at_peak = d;
    }
  }
  return r;
}

TEST(CompressionRun, ReferenceComparisonReportsTheFirstFractureBesideTheFullCurvePeak) {
  const std::string dir = std::string(BPMCAL_TEST_TMP) + "/compression_run_fracture";
  std::filesystem::create_directories(dir);
  const CompressionResult ref = Brittle(1.0), other = Brittle(1.1);
  const std::string line = WriteReferenceComparison(dir, "ref", ref, other);
  std::ifstream in(dir + "/comparison.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_NEAR(j["peak_ratio"].get<double>(), 1.1, 1e-12);  // the crushing peak, 30 N at 0.4 mm
  const auto& ff = j["first_fracture"];
  ASSERT_TRUE(ff["reference_found"].get<bool>());
  ASSERT_TRUE(ff["found"].get<bool>());
  // The centred 5-sample moving average peaks at sample 8 ((6+7+8+9+10)/5 = 8 N; sample 9:
  // (7+8+9+10+5)/5 = 7.8 N) and falls to 5 N: the first fracture is 8 N at 0.08 mm, not the
  // 30 N crushing peak at 0.4 mm.
  EXPECT_NEAR(ff["reference_force_N"].get<double>(), 8.0, 1e-12);
  EXPECT_NEAR(ff["reference_displacement_mm"].get<double>(), 0.08, 1e-12);
  EXPECT_NEAR(ff["force_N"].get<double>(), 8.8, 1e-12);
  EXPECT_NEAR(ff["force_ratio"].get<double>(), 1.1, 1e-12);
  // RMS of 0.1 k N over samples 0..8, over 8 N: 0.1 sqrt(204 / 9) / 8.
  EXPECT_NEAR(ff["rms_difference_before_of_fracture"].get<double>(), 0.1 * std::sqrt(204.0 / 9.0) / 8.0, 1e-12);
  EXPECT_NE(line.find("first fracture"), std::string::npos) << line;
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

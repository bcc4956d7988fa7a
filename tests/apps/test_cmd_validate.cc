// bpmcal validate: a calibrated.toml or report.json beside Table 1; parameters that were not
// fitted read "fixed", a misspelt key or a null error bar is handled, not a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using bpm::testing::FreshDir;
using bpm::testing::RunBpmcal;

const char* kCalibrated =
    "[bonds]\nnormal_stiffness_per_area = 3.1e9\nshear_stiffness_per_area = 2e8\n"
    "critical_normal_stress = 1.02e5\ncritical_shear_stress = 8e4\ndisk_radius = 2.5e-3\n"
    "[calibration]\nnormal_stiffness_per_area_std_error = 1e7\n"
    "critical_normal_stress_std_error = 500\n";

TEST(ValidateCli, ShowsFittedParametersWithTheirErrorAndTheOthersAsFixed) {
  const fs::path dir = FreshDir("validate_", "fixed");
  std::ofstream(dir / "calibrated.toml") << kCalibrated;
  std::string out;
  ASSERT_EQ(RunBpmcal("validate " + (dir / "calibrated.toml").string(), dir, &out), 0) << out;
  EXPECT_NE(out.find("+3.33 %"), std::string::npos) << out;  // S_n 3.1e9 against 3e9
  EXPECT_NE(out.find("fixed"), std::string::npos) << out;
  EXPECT_EQ(out.find("nan"), std::string::npos) << out;
}

TEST(ValidateCli, MisspeltKeyIsBadInput) {
  const fs::path dir = FreshDir("validate_", "misspelt");
  std::string text = kCalibrated;
  text.replace(text.find("disk_radius"), 11, "disk_raduis");
  std::ofstream(dir / "calibrated.toml") << text;
  std::string out;
  EXPECT_EQ(RunBpmcal("validate " + (dir / "calibrated.toml").string(), dir, &out), 2) << out;
  EXPECT_NE(out.find("disk_raduis"), std::string::npos) << out;
}

TEST(ValidateCli, ReportWithANullErrorBarIsRead) {
  const fs::path dir = FreshDir("validate_", "null_error");
  std::ofstream(dir / "report.json")
      << R"({"bonds": {"normal_stiffness_per_area": 3e9, "shear_stiffness_per_area": 2e8,
            "critical_normal_stress": 1e5, "critical_shear_stress": 8e4, "disk_radius": 2.5e-3},
            "parameters": [{"name": "normal_stiffness_per_area", "std_error": null}]})";
  std::string out;
  EXPECT_EQ(RunBpmcal("validate " + (dir / "report.json").string(), dir, &out), 0) << out;
  EXPECT_NE(out.find("fixed"), std::string::npos) << out;
}

TEST(ValidateCli, AFittedParameterWithoutAnErrorBarSaysSoAndIsNotCalledFixed) {
  const fs::path dir = FreshDir("validate_", "null_fitted");
  std::ofstream(dir / "report.json")
      << R"({"bonds": {"normal_stiffness_per_area": 3e9, "shear_stiffness_per_area": 2e8,
            "critical_normal_stress": 1e5, "critical_shear_stress": 8e4, "disk_radius": 2.5e-3},
            "parameters": [{"name": "normal_stiffness_per_area", "std_error": 3e7, "determined": true},
                           {"name": "disk_radius", "std_error": null, "determined": false}],
            "fixed": ["shear_stiffness_per_area", "critical_normal_stress", "critical_shear_stress"]})";
  std::string out;
  ASSERT_EQ(RunBpmcal("validate " + (dir / "report.json").string(), dir, &out), 0) << out;
  const std::string rb = out.substr(out.find("disk_radius"));
  EXPECT_NE(rb.find("fitted, NOT determined (no error bar: not estimable)"), std::string::npos) << out;
  EXPECT_EQ(rb.substr(0, rb.find('\n')).find("fixed"), std::string::npos) << out;
  EXPECT_NE(out.find("fitted, determined"), std::string::npos) << out;
  EXPECT_EQ(out.find("nan"), std::string::npos) << out;
}

TEST(ValidateCli, AnInfiniteErrorInCalibratedTomlIsAFittedParameterWithoutAnErrorBar) {
  const fs::path dir = FreshDir("validate_", "inf_error");
  std::string text = kCalibrated;
  text += "disk_radius_std_error = inf\nfixed = [\"shear_stiffness_per_area\", "
          "\"critical_shear_stress\"]\nnot_determined = [\"disk_radius\"]\n";
  std::ofstream(dir / "calibrated.toml") << text;
  std::string out;
  ASSERT_EQ(RunBpmcal("validate " + (dir / "calibrated.toml").string(), dir, &out), 0) << out;
  EXPECT_NE(out.find("fitted, NOT determined (no error bar"), std::string::npos) << out;
  EXPECT_EQ(out.find("nan"), std::string::npos) << out;
}

TEST(ValidateCli, AnUnknownCalibrationKeyIsBadInputNamingFileKeyAndWhatWasExpected) {
  const fs::path dir = FreshDir("validate_", "unknown_key");
  std::string text = kCalibrated;
  text.replace(text.find("critical_normal_stress_std_error"), 32, "critical_normal_stres_std_error");
  std::ofstream(dir / "calibrated.toml") << text;
  std::string out;
  EXPECT_EQ(RunBpmcal("validate " + (dir / "calibrated.toml").string(), dir, &out), 2) << out;
  EXPECT_NE(out.find("calibrated.toml:9: [calibration] critical_normal_stres_std_error: unknown key "
                     "(expected one of "),
            std::string::npos) << out;
  EXPECT_NE(out.find("critical_normal_stress_std_error"), std::string::npos) << out;
}

TEST(ValidateCli, AnUnknownTableIsBadInput) {
  const fs::path dir = FreshDir("validate_", "unknown_table");
  std::string text = kCalibrated;
  text.replace(text.find("[calibration]"), 13, "[calibraton]");
  std::ofstream(dir / "calibrated.toml") << text;
  std::string out;
  EXPECT_EQ(RunBpmcal("validate " + (dir / "calibrated.toml").string(), dir, &out), 2) << out;
  EXPECT_NE(out.find("calibraton: unknown top-level key or table (expected [bonds] and [calibration])"),
            std::string::npos) << out;
}

TEST(ValidateCli, AReportWithAWrongTypeOrAMisspeltNameIsBadInputNotAJsonError) {
  const fs::path dir = FreshDir("validate_", "report_types");
  const std::string bonds =
      R"({"bonds": {"normal_stiffness_per_area": 3e9, "shear_stiffness_per_area": 2e8,
          "critical_normal_stress": 1e5, "critical_shear_stress": 8e4, "disk_radius": 2.5e-3},)";
  std::ofstream(dir / "a.json") << bonds
                                << R"("parameters": [{"name": "disk_radius", "std_error": "1e-5"}]})";
  std::ofstream(dir / "b.json") << bonds
                                << R"("parameters": [{"name": "disk_raduis", "std_error": 1e-5}]})";
  std::string out;
  EXPECT_EQ(RunBpmcal("validate " + (dir / "a.json").string(), dir, &out), 2) << out;
  EXPECT_NE(out.find("a.json: parameters[0].std_error: expected a number or null, got \"1e-5\""),
            std::string::npos) << out;
  EXPECT_EQ(out.find("type_error"), std::string::npos) << out;
  EXPECT_EQ(RunBpmcal("validate " + (dir / "b.json").string(), dir, &out), 2) << out;
  EXPECT_NE(out.find("b.json: parameters[0].name: unknown bond parameter 'disk_raduis' (expected "
                     "one of normal_stiffness_per_area"),
            std::string::npos) << out;
}

}  // namespace

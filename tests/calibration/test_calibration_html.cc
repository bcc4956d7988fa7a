// report.html of a calibration (calibration/fit/calibration_html.h, written by
// WriteCalibrationOutputs): the command line and file names escaped, one parameter row per bond
// parameter with value, standard error and verdict (the parameters not fitted as "fixed"), the
// adequacy verdict, fit.svg inlined, and no reference to any other file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "calibration/fit/calibration_html.h"
#include "calibration/fit/calibration_report.h"
#include "paper/defaults.h"
#include "../support/file_text.h"

namespace bpm {
namespace {

namespace fs = std::filesystem;

ForceCurve Curve(double scale) {
  ForceCurve c;
  c.name = "block <1>";
  for (int k = 0; k <= 40; ++k) {
    const double f = k <= 10 ? k : k <= 15 ? 10.0 - (k - 10) : 5.0 + 0.36 * (k - 15);
    c.time_s.push_back(0.1 * k);
    c.force_N.push_back(scale * f);
  }
  return c;
}

// sn fitted and determined, sigma fitted and not determined, the other three fixed; the curve
// is missed by 20 %.
CalibrationSummary Summary() {
  CalibrationSummary s;
  s.fitted = paper::Table1Bonds();
  s.measured = {Curve(1.0)};
  s.simulated = {Curve(1.2)};
  s.tests = {TextureTest{}};
  FittedParameter sn;
  sn.param = BondParam::kNormalStiffness;
  sn.value = Get(s.fitted, sn.param);
  sn.start = 2 * sn.value;
  sn.std_error = 0.02 * sn.value;
  sn.relative_error = 0.02;
  FittedParameter sigma;
  sigma.param = BondParam::kCriticalNormal;
  sigma.value = Get(s.fitted, sigma.param);
  sigma.std_error = 3 * sigma.value;
  sigma.relative_error = 3.0;
  sigma.determined = false;
  sigma.reason = "the cost is flat in it";
  s.parameters = {sn, sigma};
  CurveAdequacy a;
  a.name = "block <1>";
  a.peak_N = 10.0;
  a.simulated_peak_N = 12.0;
  a.rms = 0.2;
  a.peak = 0.2;
  s.adequacy.curves = {a};
  s.adequacy.adequate = false;
  return s;
}

using bpm::testing::ReadAll;

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

const std::vector<std::string> kCommandLine = {"bpmcal",         "calibrate", "--data",
                                               "runs/a<&>b.txt", "--out",     "cal"};

TEST(CalibrationHtml, WriteCalibrationOutputsWritesReportHtmlBesideReportJson) {
  const fs::path dir = fs::path(BPMCAL_TEST_TMP) / "calibration_html_folder";
  fs::remove_all(dir);
  WriteCalibrationOutputs(dir.string(), CalibrationOptions{}, Summary(), {"runs/a<&>b.txt"},
                          {"runs/a<&>b.txt"}, kCommandLine);
  ASSERT_TRUE(fs::is_regular_file(dir / "report.json"));
  ASSERT_TRUE(fs::is_regular_file(dir / "report.html"));
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  const std::string html = ReadAll(dir / "report.html");
  EXPECT_NE(html.find("bpmcal calibrate --data &apos;runs/a&lt;&amp;&gt;b.txt&apos; --out cal"),
            std::string::npos)
      << html;
  EXPECT_EQ(html.find("a<&>b"), std::string::npos);
  EXPECT_EQ(html.find("block <1>"), std::string::npos);
  EXPECT_NE(html.find("<svg"), std::string::npos);  // fit.svg inlined
}

TEST(CalibrationHtml, ListsEveryParameterWithItsErrorAndVerdictAndTheFixedOnesAsFixed) {
  const std::string html = CalibrationHtml(Summary(), {kCommandLine, {}, {}, ""});
  for (const char* name : {"normal_stiffness_per_area", "shear_stiffness_per_area",
                           "critical_normal_stress", "critical_shear_stress", "disk_radius"})
    EXPECT_EQ(Count(html, "<td>" + std::string(name) + "</td>"), 1u) << name;
  EXPECT_EQ(Count(html, "<tr class=\"fixed\">"), 3u) << html;
  EXPECT_EQ(Count(html, "<td>fixed</td>"), 3u);
  EXPECT_EQ(Count(html, "<td>determined</td>"), 1u);
  EXPECT_NE(html.find("<td>NOT determined: the cost is flat in it</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"num\">2.00 %</td>"), std::string::npos);  // sn's error
  EXPECT_NE(html.find("1 of 2 fitted parameter(s) determined by the data; 3 fixed."),
            std::string::npos);
}

TEST(CalibrationHtml, StatesTheAdequacyVerdict) {
  const CalibrationSummary s = Summary();
  const std::string html = CalibrationHtml(s, {kCommandLine, {}, {}, ""});
  const std::string verdict = s.adequacy.Verdict();
  ASSERT_EQ(verdict.rfind("INADEQUATE", 0), 0u);
  EXPECT_NE(html.find("<p class=\"bad\">INADEQUATE: the fitted set does not reproduce curve "
                      "&apos;block &lt;1&gt;&apos;"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<td>NO</td>"), std::string::npos);  // the curve is not reproduced
}

TEST(CalibrationHtml, RefersToNoOtherFile) {
  const fs::path dir = fs::path(BPMCAL_TEST_TMP) / "calibration_html_self_contained";
  fs::remove_all(dir);
  WriteCalibrationOutputs(dir.string(), CalibrationOptions{}, Summary(), {"a.txt"}, {"a.txt"},
                          kCommandLine);
  const std::string html = ReadAll(dir / "report.html");
  EXPECT_FALSE(std::regex_search(html, std::regex(R"re(\b(src|href)\s*=)re")));
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
}

}  // namespace
}  // namespace bpm

// bpmcal calibrate as a user first runs it (docs/calibration.md, "The default fit"): without
// --fit it fits what the data determine (S_n and sigma_c from a uniaxial curve) and reports the
// other three as fixed, in the console, report.json and calibrated.toml, which validate then reads;
// it shows progress with the time left and ends with one verdict line; a fit that determines
// nothing exits 1 and says so; a blow-up names the setting to change. The curve is the shipped
// synthetic one cut at 0.7 mm (past its first fracture at 0.54 mm), so each fit takes seconds.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "../support/cli_runner.h"
#include "../support/file_text.h"
#include "../support/short_curve.h"

namespace {

namespace fs = std::filesystem;
using bpm::testing::FreshDir;
using bpm::testing::ReadAll;
using bpm::testing::RunBpmcal;

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

fs::path ShortCurve(const fs::path& dir) {
  return bpm::testing::WriteShortShippedCurve(dir / "short_taxt.txt");
}

std::string Args(const fs::path& dir, const std::string& extra) {
  return "calibrate --data " + ShortCurve(dir).string() + " --block " + BPMCAL_SOURCE_DIR +
         "/experiments_data/block_seed1.h5 --no-profiles --max-iterations 3 " + extra +
         " --out " + (dir / "cal").string();
}

std::string LastLine(const std::string& text) {
  const auto end = text.find_last_not_of('\n');
  const auto begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1, end - begin);
}

TEST(CalibrateDefaults, FitsWhatTheDataDetermineReportsTheRestFixedAndEndsWithAVerdict) {
  const fs::path dir = FreshDir("calibrate_defaults_", "auto");
  std::string out;
  // Progress lines are on unless BPMCAL_QUIET is set (ctest runs with it set).
  ASSERT_EQ(RunBpmcal("env -u BPMCAL_QUIET ", Args(dir, ""), dir, &out), 0) << out;
  EXPECT_NE(out.find("fitting 2 parameter(s)"), std::string::npos) << out;
  EXPECT_EQ(Count(out, "fixed (start value, not fitted)"), 3) << out;
  EXPECT_EQ(LastLine(out).rfind("verdict: S_n and sigma_c determined; S_t, tau_c and R_B fixed "
                                "at the start value; the model reproduces the curve", 0),
            0u) << out;
  // Progress with the share done and the time left.
  EXPECT_NE(out.find("calibrate:  "), std::string::npos) << out;
  EXPECT_NE(out.find(" left)"), std::string::npos) << out;
  const nlohmann::json j = nlohmann::json::parse(ReadAll(dir / "cal" / "report.json"));
  EXPECT_EQ(j["fixed"], nlohmann::json({"shear_stiffness_per_area", "critical_shear_stress",
                                        "disk_radius"}));
  EXPECT_EQ(j["verdict"].get<std::string>(), LastLine(out));
  EXPECT_NE(ReadAll(dir / "cal" / "calibrated.toml")
                .find("fixed = [\"shear_stiffness_per_area\", \"critical_shear_stress\", "
                      "\"disk_radius\"]"),
            std::string::npos);
  // validate reads both files: the fitted two with their errors, the other three fixed.
  for (const char* file : {"calibrated.toml", "report.json"}) {
    std::string v;
    ASSERT_EQ(RunBpmcal("validate " + (dir / "cal" / file).string(), dir, &v), 0) << v;
    EXPECT_EQ(Count(v, "fixed (not fitted)"), 3) << file << "\n" << v;
    EXPECT_EQ(Count(v, "fitted, determined"), 2) << file << "\n" << v;
    EXPECT_EQ(v.find("nan"), std::string::npos) << file << "\n" << v;
  }
}

TEST(CalibrateDefaults, AFitThatDeterminesNothingExitsOneAndSaysSo) {
  const fs::path dir = FreshDir("calibrate_defaults_", "nothing");
  std::string out;
  // sigma_c held at twice the curve's: the fitted S_t cannot reproduce the curve.
  EXPECT_EQ(RunBpmcal(Args(dir, "--fit st --start-scale sigma=2"), dir, &out), 1) << out;
  EXPECT_NE(out.find("NOTHING DETERMINED"), std::string::npos) << out;
  EXPECT_NE(out.find("error: calibrate: the fit determined no parameter"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(dir / "cal" / "report.json"));  // kept for inspection
}

TEST(CalibrateDefaults, ABlowUpNamesTheSettingToChange) {
  const fs::path dir = FreshDir("calibrate_defaults_", "blow_up");
  std::ofstream(dir / "dt.toml") << "[compression]\ndt = 4e-5\n";
  std::string out;
  EXPECT_EQ(RunBpmcal(Args(dir, "--strategy curve --fit sn --config " +
                                    (dir / "dt.toml").string()),
                      dir, &out),
            1) << out;
  EXPECT_NE(out.find("lower dt in the [compression] table of the --config file (now 4e-05 s"),
            std::string::npos) << out;
}

}  // namespace

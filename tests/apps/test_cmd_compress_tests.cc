// bpmcal compress --test punch|bend through the executable: the run folder holds the files the
// uniaxial test writes, summary.json says which test with its sizes in mm, and the curve is the
// tool's from the trigger on.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/cli_runner.h"

namespace {

namespace fs = std::filesystem;

const std::string kBlock = std::string(BPMCAL_SOURCE_DIR) + "/experiments_data/block_seed1.h5";

nlohmann::json RunTest(const std::string& name, const std::string& test_args, fs::path* run) {
  const fs::path dir = bpm::testing::FreshDir("cmd_compress_", name);
  *run = dir / "run";
  std::string out;
  const int code = bpm::testing::RunBpmcal(
      "BPMCAL_QUIET=1 ",
      "compress --block " + kBlock + " " + test_args +
          " --max-displacement 0.1 --threads 1 --out " + run->string(),
      dir, &out);
  EXPECT_EQ(code, 0) << out;
  std::ifstream in(*run / "summary.json");
  if (!in) {
    ADD_FAILURE() << "no summary.json\n" << out;
    return {};
  }
  return nlohmann::json::parse(in);
}

void ExpectTheUniaxialRunsFiles(const fs::path& run) {
  for (const char* f : {"force_time.csv", "force_time.svg", "force_distance.svg", "summary.json",
                        "run.h5", "manifest.json"})
    EXPECT_TRUE(fs::is_regular_file(run / f)) << f;
  std::ifstream csv(run / "force_time.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "time_s,displacement_mm,force_N");
}

TEST(CompressTests, PunchWritesTheUniaxialRunsFilesAndNamesItsProbe) {
  fs::path run;
  const nlohmann::json s = RunTest("punch", "--test punch --probe-diameter 3", &run);
  ExpectTheUniaxialRunsFiles(run);
  EXPECT_EQ(s.at("test").at("kind"), "punch") << s.dump(2);
  EXPECT_DOUBLE_EQ(s.at("test").at("probe_diameter_mm").get<double>(), 3.0);
  EXPECT_GT(s.at("peak_force_N").get<double>(), s.at("trigger_force_N").get<double>());
}

TEST(CompressTests, BendWritesTheUniaxialRunsFilesAndNamesItsSpan) {
  fs::path run;
  const nlohmann::json s = RunTest("bend", "--test bend --span 10", &run);
  ExpectTheUniaxialRunsFiles(run);
  EXPECT_EQ(s.at("test").at("kind"), "bend") << s.dump(2);
  EXPECT_DOUBLE_EQ(s.at("test").at("span_mm").get<double>(), 10.0);
  EXPECT_GT(s.at("peak_force_N").get<double>(), s.at("trigger_force_N").get<double>());
}

TEST(CompressTests, UniaxialIsTheDefaultTest) {
  fs::path run;
  const nlohmann::json s = RunTest("uniaxial", "", &run);
  EXPECT_EQ(s.at("test").at("kind"), "uniaxial") << s.dump(2);
  EXPECT_FALSE(s.at("test").contains("probe_diameter_mm"));
}

}  // namespace

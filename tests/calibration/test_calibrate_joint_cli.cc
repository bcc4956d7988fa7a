// bpmcal calibrate with curves of two tests through the command line: the report names each
// curve's test and fixture, and under `mpirun -n 2` the joint fit is the one process's.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/cli_runner.h"
#include "../support/file_text.h"

namespace {

namespace fs = std::filesystem;
using bpm::testing::FreshDir;
using bpm::testing::ReadAll;
using bpm::testing::RunBpmcal;

// The shipped SYNTHETIC uniaxial and punch curves; sigma_c alone (a common factor from both
// tests' first fractures) keeps the run to a few seconds.
std::string JointArgs(const fs::path& out) {
  const std::string d = std::string(BPMCAL_SOURCE_DIR) + "/experiments_data/";
  return "calibrate --data " + d + "synthetic_table1_taxt.txt --data punch:" + d +
         "synthetic_table1_punch_taxt.txt --probe-diameter 4 --block " + d +
         "block_seed1.h5 --fit sigma --start-scale sigma=0.7 --no-profiles --threads 1 --out " +
         out.string();
}

TEST(CalibrateCli, AJointFitRecordsEachCurvesTestAndFixtureAndTheInformationByTest) {
  const fs::path dir = FreshDir("calibrate_joint_", "report");
  std::string log;
  ASSERT_EQ(RunBpmcal(JointArgs(dir / "out"), dir, &log), 0) << log;
  const nlohmann::json j = nlohmann::json::parse(ReadAll(dir / "out" / "report.json"));
  ASSERT_EQ(j["curves"].size(), 2u) << j.dump(2);
  EXPECT_EQ(j["curves"][0]["test"], "uniaxial");
  EXPECT_EQ(j["curves"][1]["test"], "punch");
  EXPECT_DOUBLE_EQ(j["curves"][1]["probe_diameter_m"].get<double>(), 4e-3);
  EXPECT_NE(j["curves"][1]["file"].get<std::string>().find("punch_taxt"), std::string::npos);
  ASSERT_EQ(j["information_by_test"].size(), 3u) << j.dump(2);
  EXPECT_EQ(j["information_by_test"][1]["test"], "punch (probe 4 mm)");
  EXPECT_EQ(j["information_by_test"][2]["test"], "all tests");
  EXPECT_NE(log.find("[punch (probe 4 mm)]"), std::string::npos) << log;
  EXPECT_NEAR(j["bonds"]["critical_normal_stress"].get<double>(), 1e5, 3e3) << log;
}

TEST(CalibrateCli, AJointFitUnderTwoMpiRanksGivesTheOneProcessAnswer) {
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  const fs::path dir = FreshDir("calibrate_joint_", "mpi");
  std::string log;
  ASSERT_EQ(RunBpmcal("", JointArgs(dir / "one"), dir, &log), 0) << log;
  ASSERT_EQ(RunBpmcal(bpm::testing::kTwoMpiRanks, JointArgs(dir / "two"), dir, &log), 0) << log;
  EXPECT_NE(log.find("on 2 MPI ranks"), std::string::npos) << log;
  const std::string one = ReadAll(dir / "one" / "calibrated.toml");
  ASSERT_FALSE(one.empty());
  EXPECT_EQ(one, ReadAll(dir / "two" / "calibrated.toml"));
}

}  // namespace

// bpmcal calibrate through the command line: under `mpirun -n 2` the batches of simulations are
// spread over the two ranks and the fit is the one process's, to the last digit.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../support/cli_runner.h"
#include "../support/file_text.h"

namespace {

namespace fs = std::filesystem;
using bpm::testing::FreshDir;
using bpm::testing::ReadAll;
using bpm::testing::RunBpmcal;

std::string Args(const fs::path& out) {
  const std::string src = BPMCAL_SOURCE_DIR;
  return "calibrate --data " + src + "/experiments_data/synthetic_table1_taxt.txt --block " + src +
         "/experiments_data/block_seed1.h5 --fit sn,sigma --start-scale sn=2,sigma=0.5 "
         "--no-profiles --threads 1 --out " + out.string();
}

TEST(CalibrateCli, TwoMpiRanksGiveTheSameFitAsOneProcess) {
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  const fs::path dir = FreshDir("calibrate_cli_", "mpi");
  std::string log;
  ASSERT_EQ(RunBpmcal("", Args(dir / "one"), dir, &log), 0) << log;
  ASSERT_EQ(RunBpmcal(bpm::testing::kTwoMpiRanks,
                      Args(dir / "two"), dir, &log),
            0)
      << log;
  EXPECT_NE(log.find("on 2 MPI ranks"), std::string::npos) << log;
  // calibrated.toml holds the values, their standard errors, cost and evaluation count.
  const std::string one = ReadAll(dir / "one" / "calibrated.toml");
  ASSERT_FALSE(one.empty());
  EXPECT_EQ(one, ReadAll(dir / "two" / "calibrated.toml"));
  EXPECT_NE(one.find("normal_stiffness_per_area ="), std::string::npos) << one;
}

}  // namespace

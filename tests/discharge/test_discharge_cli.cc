// bpmcal discharge on the command line: bad input exits with code 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <string>

namespace {

int RunDischargeCli(const std::string& args) {
  const std::string src = BPMCAL_SOURCE_DIR;
  const std::string cmd = std::string("BPMCAL_QUIET=1 ") + BPMCAL_BINARY + " discharge --bonds " +
                          src + "/experiments_data/table1_bond_parameters.toml --block " + src +
                          "/experiments_data/block_seed1.h5 --out " + BPMCAL_TEST_TMP +
                          "/discharge_cli " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(DischargeCli, UnknownSectionIsBadInput) { EXPECT_EQ(RunDischargeCli("--section hexagon"), 2); }
TEST(DischargeCli, ZeroBlocksIsBadInput) { EXPECT_EQ(RunDischargeCli("--blocks 0"), 2); }
TEST(DischargeCli, ShortRunSucceeds) {
  EXPECT_EQ(RunDischargeCli("--blocks 1 --duration 0.002 --no-frames"), 0);
}

}  // namespace

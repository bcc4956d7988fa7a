// bpmcal discharge --config: the file's options are applied, the command line wins over them,
// and bpmcal discharge needs --bonds/--block/--out from one of the two.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using bpm::testing::FreshDir;
using bpm::testing::RunBpmcal;

const std::string kSrc = BPMCAL_SOURCE_DIR;
const std::string kBonds = kSrc + "/experiments_data/table1_bond_parameters.toml";
const std::string kBlock = kSrc + "/experiments_data/block_seed1.h5";

TEST(DischargeConfig, FileOptionsApplyAndCommandLineWins) {
  const fs::path dir = FreshDir("discharge_config_", "applies");
  // blocks and no-frames only in the file; dt in both (the command line's 2e-6 must win:
  // 10 steps in 2e-5 s, not 20); duration on the command line so a run that ignored the file
  // would still be short.
  std::ofstream(dir / "run.toml") << "blocks = 1\ndt = 1e-6\nno-frames = true\n"
                                  << "bonds = \"" << kBonds << "\"\n";
  std::string out;
  ASSERT_EQ(RunBpmcal("BPMCAL_QUIET=1 ", "discharge --config " + (dir / "run.toml").string() +
                                             " --block " + kBlock + " --dt 2e-6 --duration 2e-5 --out " +
                                             (dir / "run").string(),
                      dir, &out),
            0)
      << out;
  std::ifstream in(dir / "run" / "metrics.json");
  const nlohmann::json m = nlohmann::json::parse(in);
  EXPECT_EQ(m["steps"].get<long long>(), 10);
  EXPECT_EQ(m["spheres"].get<int>(), 182);  // one block of the shipped file, not the default 20
  EXPECT_FALSE(fs::exists(dir / "run" / "run.h5"));  // no-frames = true
}

TEST(DischargeConfig, MissingBlockIsBadInputNamingTheOption) {
  const fs::path dir = FreshDir("discharge_config_", "missing_block");
  std::string out;
  EXPECT_EQ(RunBpmcal("discharge --bonds " + kBonds + " --out " + (dir / "run").string(), dir, &out),
            2);
  EXPECT_NE(out.find("--block is required"), std::string::npos) << out;
}

TEST(DischargeConfig, BadValueInFileNamesFileLineAndKey) {
  const fs::path dir = FreshDir("discharge_config_", "bad_value");
  std::ofstream(dir / "run.toml") << "# comment\nblocks = many\n";
  std::string out;
  EXPECT_EQ(RunBpmcal("discharge --config " + (dir / "run.toml").string() + " --bonds " + kBonds +
                          " --block " + kBlock + " --out " + (dir / "run").string(),
                      dir, &out),
            2);
  EXPECT_NE(out.find("run.toml:2: blocks: invalid value"), std::string::npos) << out;
}

}  // namespace

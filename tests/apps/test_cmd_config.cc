// --config means one thing in every subcommand that takes it (discharge, compress, calibrate): a
// TOML file of the subcommand's long options, at the top or under a table named for it; compress
// and calibrate also read their [compression] / [calibration] tables from the same file.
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
const std::string kBlock = kSrc + "/experiments_data/block_seed1.h5";

TEST(ConfigFile, CompressTakesItsLongOptionsAndItsCompressionTableFromOneFile) {
  const fs::path dir = FreshDir("config_", "compress");
  // Long options at the top and under [compress], the platen speed in [compression].
  std::ofstream(dir / "c.toml") << "block = \"" << kBlock << "\"\nout = \"" << (dir / "run").string()
                                << "\"\n[compress]\nmax-displacement = 0.05\n"
                                << "[compression]\nspeed_factor = 900\n";
  std::string out;
  ASSERT_EQ(RunBpmcal("BPMCAL_QUIET=1 ", "compress --config " + (dir / "c.toml").string(), dir, &out), 0)
      << out;
  std::ifstream in(dir / "run" / "summary.json");
  ASSERT_TRUE(in) << out;
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s.at("speed_factor").get<double>(), 900.0) << s.dump(2);  // from [compression]
  // The run stops at the [compress] table's 0.05 mm: the last displacement of the curve.
  std::ifstream csv(dir / "run" / "force_time.csv");
  std::string line, last;
  while (std::getline(csv, line))
    if (!line.empty()) last = line;
  const double d_mm = std::stod(last.substr(last.find(',') + 1));
  EXPECT_NEAR(d_mm, 0.05, 0.01) << last;
}

TEST(ConfigFile, UnknownKeyIsBadInputNamingFileLineAndKeyBeforeAnySimulation) {
  for (const char* cmd : {"compress", "calibrate"}) {
    SCOPED_TRACE(cmd);
    const fs::path dir = FreshDir("config_", std::string("unknown_") + cmd);
    std::ofstream(dir / "c.toml") << "# a typo\nspeeed-factor = 10\n";
    std::string out;
    const std::string data = std::string(cmd) == "calibrate"
                                 ? " --data " + kSrc + "/experiments_data/synthetic_table1_taxt.txt"
                                 : "";
    EXPECT_EQ(RunBpmcal(std::string(cmd) + " --config " + (dir / "c.toml").string() + data +
                            " --block " + kBlock + " --out " + (dir / "run").string(),
                        dir, &out),
              2);
    EXPECT_NE(out.find("c.toml:2: speeed-factor: unknown option of bpmcal " + std::string(cmd)),
              std::string::npos)
        << out;
    EXPECT_FALSE(fs::exists(dir / "run"));
  }
}

TEST(ConfigFile, UnknownTableNamesTheTablesTheSubcommandReads) {
  const fs::path dir = FreshDir("config_", "unknown_table");
  std::ofstream(dir / "c.toml") << "[compresion]\nspeed_factor = 10\n";
  std::string out;
  EXPECT_EQ(RunBpmcal("compress --config " + (dir / "c.toml").string() + " --block " + kBlock +
                          " --out " + (dir / "run").string(),
                      dir, &out),
            2);
  EXPECT_NE(out.find("[compression]"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "run"));
}

}  // namespace

// The recipes of docs/python.md run: examples/python/recipes.py reads the run.h5 of small
// simulate, compress and discharge runs with h5py and pandas (frame positions with their units,
// the force-time curve and its plot, the discharge metrics) and asserts what it reads; the page's
// copy of the script is the script. Skipped only where h5py is missing (scripts/setup installs
// python3-h5py and python3-pandas).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "../support/cli_runner.h"
#include "../support/kill_resume.h"

namespace {

namespace fs = std::filesystem;

const std::string kSource = BPMCAL_SOURCE_DIR;
const std::string kBlock = kSource + "/experiments_data/block_seed1.h5";

int Shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The first python3 that imports h5py: Debian's own before one earlier on PATH (a pyenv or venv
// python does not see Debian's python3-h5py); empty when none does.
std::string PythonWithH5py() {
  for (const char* python : {"/usr/bin/python3", "python3"})
    if (Shell(std::string(python) + " -c 'import h5py' > /dev/null 2>&1") == 0) return python;
  return "";
}

TEST(PythonRecipes, PageCopyIsTheScript) {
  const std::string script = bpm::testing::ReadAll(kSource + "/examples/python/recipes.py");
  const std::string page = bpm::testing::ReadAll(kSource + "/docs/python.md");
  ASSERT_FALSE(script.empty());
  EXPECT_NE(page.find("```python\n" + script + "```\n"), std::string::npos)
      << "docs/python.md must hold examples/python/recipes.py verbatim in a ```python block";
}

TEST(PythonRecipes, RunOnRunsOfTheThreeCommands) {
  const std::string python = PythonWithH5py();
  if (python.empty())
    GTEST_SKIP() << "python3-h5py is not installed (scripts/setup installs it): the recipes of "
                    "docs/python.md were not run";
  const fs::path dir = bpm::testing::FreshDir("python_recipes", "");
  std::string log;
  ASSERT_EQ(bpm::testing::RunBpmcal("BPMCAL_QUIET=1 ",
                                    "simulate " + kSource +
                                        "/examples/02_bonded_pair/scene.toml --out " +
                                        (dir / "simulate").string(),
                                    dir, &log),
            0)
      << log;
  ASSERT_EQ(bpm::testing::RunBpmcal("BPMCAL_QUIET=1 ",
                                    "compress --block " + kBlock +
                                        " --max-displacement 0.1 --threads 1 --out " +
                                        (dir / "compress").string(),
                                    dir, &log),
            0)
      << log;
  ASSERT_EQ(bpm::testing::RunBpmcal(
                "BPMCAL_QUIET=1 ",
                "discharge --bonds " + kSource + "/experiments_data/table1_bond_parameters.toml " +
                    "--block " + kBlock + " --blocks 1 --duration 0.002 --threads 1 --out " +
                    (dir / "discharge").string(),
                dir, &log),
            0)
      << log;
  const std::string cmd = python + " " + kSource + "/examples/python/recipes.py " +
                          (dir / "simulate").string() + " " + (dir / "compress").string() + " " +
                          (dir / "discharge").string() + " " + (dir / "plots").string() + " > " +
                          (dir / "python.txt").string() + " 2>&1";
  EXPECT_EQ(Shell(cmd), 0) << bpm::testing::ReadAll(dir / "python.txt");
  const fs::path png = dir / "plots" / "force_time.png";
  ASSERT_TRUE(fs::exists(png)) << bpm::testing::ReadAll(dir / "python.txt");
  EXPECT_GT(fs::file_size(png), 1000u);
}

}  // namespace

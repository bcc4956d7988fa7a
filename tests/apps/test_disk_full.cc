// A write that fails (a full disk) ends a run with exit code 1 and a message naming the file, not
// with a crash, and leaves no output under its final name: only the run's .partial files (and
// manifest.json, written complete at the start). The failure is injected with a file-size limit
// (RLIMIT_FSIZE, SIGXFSZ ignored), under which the kernel refuses a write past the limit as it
// refuses one on a full disk; each case's limit is below the size the file it targets reaches
// and above every file written before it. HDF5 1.10 cannot close a file whose writes failed, and
// its clean-up at exit then crashed the process (exit 139): bond_model/io/hdf5_file.h.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../support/cli_runner.h"
#include "../support/kill_resume.h"

namespace {

namespace fs = std::filesystem;

const std::string kSource = BPMCAL_SOURCE_DIR;
const std::string kBlock = kSource + "/experiments_data/block_seed1.h5";

// Runs `bpmcal args` in `dir` with no file allowed past `limit_bytes`; returns the exit code, or
// 128 + the signal that ended it (as a shell reports it: a segmentation fault is 139).
int RunWithFileSizeLimit(const std::string& args, const fs::path& dir, rlim_t limit_bytes,
                         std::string* log) {
  const std::string cmd = "cd '" + dir.string() + "' && exec " + std::string(BPMCAL_BINARY) +
                          " " + args + " > log.txt 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    signal(SIGXFSZ, SIG_IGN);  // a write past the limit then fails with EFBIG, as on ENOSPC
    const rlimit limit{limit_bytes, limit_bytes};
    setrlimit(RLIMIT_FSIZE, &limit);
    setenv("BPMCAL_QUIET", "1", 1);
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  *log = bpm::testing::ReadAll(dir / "log.txt");
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The files under `run` (recursively) whose name is neither manifest.json nor ends in .partial,
// nor lies in a folder whose name does.
std::vector<std::string> FinalNamedFiles(const fs::path& run) {
  std::vector<std::string> out;
  if (!fs::exists(run)) return out;
  for (auto it = fs::recursive_directory_iterator(run); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string name = it->path().filename().string();
    const bool partial = name.size() > 8 && name.compare(name.size() - 8, 8, ".partial") == 0;
    if (it->is_directory()) {
      if (partial) it.disable_recursion_pending();
      continue;
    }
    if (!partial && name != "manifest.json")
      out.push_back(fs::relative(it->path(), run).string());
  }
  return out;
}

void ExpectAFailedWriteOf(const std::string& file, int code, const std::string& log,
                          const fs::path& run) {
  EXPECT_EQ(code, 1) << log;
  EXPECT_NE(log.find("cannot write"), std::string::npos) << log;
  EXPECT_NE(log.find(file), std::string::npos) << log;
  EXPECT_EQ(FinalNamedFiles(run), std::vector<std::string>{}) << log;
}

TEST(DiskFull, SimulateEndsWithTheErrorWhenRunH5CannotBeWritten) {
  const fs::path dir = bpm::testing::FreshDir("disk_full_", "simulate");
  std::string log;
  // The bonded pair writes 11 frames: run.h5 reaches 72 kB, each CSV stays under 2 kB.
  const int code = RunWithFileSizeLimit(
      "simulate " + kSource + "/examples/02_bonded_pair/scene.toml --out run", dir, 16384, &log);
  ExpectAFailedWriteOf("run.h5.partial", code, log, dir / "run");
  EXPECT_TRUE(fs::exists(dir / "run" / "run.h5.partial"));
}

TEST(DiskFull, CompressEndsWithTheErrorAndLeavesOnlyPartialFiles) {
  const fs::path dir = bpm::testing::FreshDir("disk_full_", "compress");
  std::string log;
  // run.h5 holds the block (44 kB); force_time.csv and summary.json, written before it, have
  // 0.5 and 1.2 kB.
  const int code = RunWithFileSizeLimit("compress --block " + kBlock +
                                            " --max-displacement 0.1 --threads 1 --out run",
                                        dir, 16384, &log);
  ExpectAFailedWriteOf("run.h5.partial", code, log, dir / "run");
  EXPECT_TRUE(fs::exists(dir / "run" / "summary.json.partial")) << log;
  EXPECT_FALSE(fs::exists(dir / "run" / "manifest.json"));
}

TEST(DiskFull, DischargeEndsWithTheErrorWhenRunH5CannotBeWritten) {
  const fs::path dir = bpm::testing::FreshDir("disk_full_", "discharge");
  std::string log;
  // run.h5 reaches 620 kB (frame 0 holds the discharger's wall meshes), walls.csv 1 kB; no
  // snapshots.
  const int code = RunWithFileSizeLimit(
      "discharge --bonds " + kSource + "/experiments_data/table1_bond_parameters.toml --block " +
          kBlock + " --blocks 1 --duration 0.002 --snapshots 0 --threads 1 --out run",
      dir, 65536, &log);
  ExpectAFailedWriteOf("run.h5.partial", code, log, dir / "run");
}

TEST(DiskFull, ACheckpointThatCannotBeWrittenEndsTheRunAndStaysPartial) {
  const fs::path dir = bpm::testing::FreshDir("disk_full_", "checkpoint");
  std::string log;
  // The first checkpoint comes at step 10, before the second frame: run.h5 then has 15 kB
  // (one frame), while state.h5, a dataset per key, has 43 kB.
  const int code = RunWithFileSizeLimit("simulate " + kSource +
                                            "/examples/02_bonded_pair/scene.toml --out run "
                                            "--checkpoint-every 10",
                                        dir, 24576, &log);
  ExpectAFailedWriteOf("state.h5", code, log, dir / "run");
  EXPECT_FALSE(fs::exists(dir / "run" / "checkpoint" / "latest"));
}

TEST(DiskFull, BlockEndsWithTheErrorAndLeavesNoBlockFile) {
  const fs::path dir = bpm::testing::FreshDir("disk_full_", "block");
  std::string log;
  // 40 granules settle in about 2 s; their block file has 5 kB. Before the explicit close, the
  // run renamed a truncated file to b.h5 and then crashed (exit 139).
  const int code =
      RunWithFileSizeLimit("block --seed 1 --count 40 --threads 1 --out b.h5", dir, 4096, &log);
  EXPECT_EQ(code, 1) << log;
  EXPECT_NE(log.find("cannot write"), std::string::npos) << log;
  EXPECT_NE(log.find("b.h5"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir / "b.h5")) << log;
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().rfind("b.h5", 0), std::string::npos)
        << "left behind: " << e.path() << "\n" << log;
}

}  // namespace

// Test support: run the bpmcal executable in a fresh scratch folder and capture what it prints.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace bpm::testing {

// BPMCAL_TEST_TMP/<prefix><name>, emptied and created.
inline std::filesystem::path FreshDir(const std::string& prefix, const std::string& name) {
  std::filesystem::path dir = std::filesystem::path(BPMCAL_TEST_TMP) / (prefix + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Runs `prefix bpmcal args` (prefix: environment or a launcher such as mpirun); stdout and stderr
// go to *output. Returns the exit code, -1 if it did not exit normally.
inline int RunBpmcal(const std::string& prefix, const std::string& args,
                     const std::filesystem::path& dir, std::string* output) {
  const std::filesystem::path log = dir / "log.txt";
  const std::string cmd =
      prefix + std::string(BPMCAL_BINARY) + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(log);
  output->assign(std::istreambuf_iterator<char>(in), {});
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The launcher prefix for two local MPI ranks (root allowed, as in CI). Leak detection is off for
// the ranks under the sanitizer build: OpenMPI's own plugins leak at exit (scripts/lsan.supp
// cannot name their frames); every other sanitizer check stays on.
inline const std::string kTwoMpiRanks =
    "ASAN_OPTIONS=\"$ASAN_OPTIONS:detect_leaks=0\" OMPI_ALLOW_RUN_AS_ROOT=1 "
    "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -n 2 ";

inline int RunBpmcal(const std::string& args, const std::filesystem::path& dir, std::string* output) {
  return RunBpmcal("", args, dir, output);
}

}  // namespace bpm::testing

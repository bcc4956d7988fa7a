// Test support for checkpoint/restart: run bpmcal in a folder, SIGKILL it at a random moment
// after its first checkpoint exists, and compare two run folders file by file, byte for byte
// (with a named list of JSON fields that may legitimately differ: wall-clock times, creation
// times).
#pragma once

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "file_text.h"

namespace bpm::testing {

// Starts `bpmcal args` in `dir` (stdout/stderr to dir/log_<tag>.txt); returns its pid.
inline pid_t StartBpmcal(const std::string& args, const std::filesystem::path& dir,
                         const std::string& tag) {
  const std::string cmd = "cd '" + dir.string() + "' && exec " + std::string(BPMCAL_BINARY) +
                          " " + args + " > log_" + tag + ".txt 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Waits for pid; returns the exit code, or -signal when it was killed.
inline int Wait(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFSIGNALED(status)) return -WTERMSIG(status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1000;
}

// Runs to the end; returns exit code and the wall time in seconds.
inline int RunToEnd(const std::string& args, const std::filesystem::path& dir,
                    const std::string& tag, double* seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = Wait(StartBpmcal(args, dir, tag));
  *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rc;
}

// Starts the run, waits until `latest` (the first checkpoint) exists, waits a random time in
// [0, max_delay_s) and sends SIGKILL. Returns true when the kill landed (the process was still
// running); false when it had finished first. `rng` decides the delay (print its seed).
inline bool RunAndKill(const std::string& args, const std::filesystem::path& dir,
                       const std::filesystem::path& latest, double max_delay_s,
                       std::mt19937_64* rng, double* delay_s) {
  const pid_t pid = StartBpmcal(args, dir, "killed");
  int status = 0;
  for (;;) {
    if (std::filesystem::exists(latest)) break;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  *delay_s = std::uniform_real_distribution<double>(0.0, max_delay_s)(*rng);
  std::this_thread::sleep_for(std::chrono::duration<double>(*delay_s));
  kill(pid, SIGKILL);
  return Wait(pid) == -SIGKILL;
}

// JSON text with the given keys removed (pretty-printed again); "a/b" names key b of object a.
inline std::string JsonWithout(const std::string& text, const std::set<std::string>& keys) {
  nlohmann::json j = nlohmann::json::parse(text);
  for (const std::string& k : keys) {
    const std::size_t slash = k.find('/');
    if (slash == std::string::npos) {
      j.erase(k);
    } else if (j.contains(k.substr(0, slash))) {
      j[k.substr(0, slash)].erase(k.substr(slash + 1));
    }
  }
  return j.dump(2);
}

// Every file of `ref` (recursively, but not under the folders in `skip_dirs`) exists in `other`
// with the same bytes, and `other` has no other files. JSON files named in `json_skip` are
// compared without the listed keys.
inline void ExpectSameFolder(
    const std::filesystem::path& ref, const std::filesystem::path& other,
    const std::set<std::string>& skip_dirs,
    const std::vector<std::pair<std::string, std::set<std::string>>>& json_skip) {
  namespace fs = std::filesystem;
  auto list = [&](const fs::path& root) {
    std::set<std::string> files;
    for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
         ++it) {
      const std::string rel = fs::relative(it->path(), root).string();
      if (it->is_directory() && skip_dirs.count(rel)) {
        it.disable_recursion_pending();
        continue;
      }
      if (it->is_regular_file()) files.insert(rel);
    }
    return files;
  };
  const std::set<std::string> a = list(ref), b = list(other);
  EXPECT_EQ(a, b) << "the two folders hold different files";
  EXPECT_FALSE(a.empty());
  for (const std::string& f : a) {
    if (!b.count(f)) continue;
    const std::string x = ReadAll(ref / f), y = ReadAll(other / f);
    bool json = false;
    for (const auto& [name, keys] : json_skip) {
      if (name == f) {
        json = true;
        EXPECT_EQ(JsonWithout(x, keys), JsonWithout(y, keys)) << f << " differs";
      }
    }
    if (!json) {
      EXPECT_TRUE(x == y) << f << " differs (" << x.size() << " vs " << y.size() << " bytes)";
    }
  }
}

}  // namespace bpm::testing

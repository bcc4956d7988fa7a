// bpmcal: calibrate bonded-particle models of agglomerated fertilizer and simulate spiral
// grooved-wheel discharge. Subcommands are registered from cmd_*.cc (see command.h).
#include <algorithm>
#include <iostream>

#include "bond_model/io/hdf5_exit.h"
#include "command.h"
#include "wait_policy.h"
#include "util/error.h"
#include "util/version.h"

namespace bpmcal {
std::vector<CommandEntry>& CommandRegistry() {
  static std::vector<CommandEntry> registry;
  return registry;
}
namespace {
std::vector<std::string>& CommandLineStorage() {
  static std::vector<std::string> args;
  return args;
}
}  // namespace
const std::vector<std::string>& CommandLine() { return CommandLineStorage(); }
void SetCommandLine(int argc, char** argv) {
  std::vector<std::string>& args = CommandLineStorage();
  args.assign({"bpmcal"});
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
}
std::vector<std::string> RecordedCommandLine() {
  const std::vector<std::string>& all = CommandLine();
  std::vector<std::string> kept;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i] == "--resume") {
      ++i;  // and its folder
      continue;
    }
    if (all[i].rfind("--resume=", 0) != 0) kept.push_back(all[i]);
  }
  return kept;
}
}  // namespace bpmcal

int main(int argc, char** argv) {
  bpmcal::PreferYieldingOmpWait(argv);  // may run this program again, before any OpenMP work
  bpmcal::SetCommandLine(argc, argv);
  CLI::App app{
      "bpmcal: bonded-particle model calibration for agglomerated fertilizer and spiral "
      "grooved-wheel discharge simulation.\n"
      "Exit codes: 0 ok, 2 bad input, 1 failure."};
  app.set_version_flag("--version", std::string("bpmcal ") + bpm::kVersion + " (" +
                                        bpm::kGitHash + ")");
  app.require_subcommand(1);
  auto& registry = bpmcal::CommandRegistry();
  std::stable_sort(registry.begin(), registry.end(),
                   [](const auto& a, const auto& b) { return a.order < b.order; });
  for (const auto& entry : registry) entry.add(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const bpm::Error& e) {
    std::cerr << "bpmcal: error: " << e.what() << "\n";
    return bpm::EndProcess(e.exit_code());
  } catch (const std::exception& e) {
    std::cerr << "bpmcal: error: " << e.what() << "\n";
    return bpm::EndProcess(1);
  }
  // A write failure whose error was handled still leaves HDF5 unable to shut down cleanly.
  return bpm::EndProcess(0);
}

// Options of a subcommand from a TOML/INI file (`bpmcal discharge|compress|calibrate --config
// FILE`): one `key = value` per long option name, without the dashes, at the top of the file or
// under a table named for the subcommand. CLI11 2.1's own set_config ignores a
// subcommand's file silently (found by tests/data/broken/config/discharge_*.toml), so the
// subcommand reads it here, in its callback: options given on the command line win, an unknown
// key or a value the option refuses is a kInput error naming the file, the line and the key.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace bpmcal {

// `domain_tables`: tables of the file that the subcommand reads itself (compress's
// [compression], say); they are skipped here. Any other table but [<subcommand>] is an error.
void ApplyConfigFile(CLI::App* sub, const std::string& path,
                     const std::vector<std::string>& domain_tables = {});

// The keys ApplyConfigFile reads: the subcommand's long option names without the dashes, and its
// own table's name (for a domain reader that must let them pass).
std::vector<std::string> ConfigKeysOf(const CLI::App* sub);

}  // namespace bpmcal

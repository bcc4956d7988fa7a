// Options of a subcommand from a TOML/INI file (`bpmcal discharge --config FILE`): one
// `key = value` per long option name, without the dashes. CLI11 2.1's own set_config ignores a
// subcommand's file silently (found by tests/data/broken/config/discharge_*.toml), so the
// subcommand reads it here, in its callback: options given on the command line win, an unknown
// key or a value the option refuses is a kInput error naming the file, the line and the key.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace bpmcal {

void ApplyConfigFile(CLI::App* sub, const std::string& path);

}  // namespace bpmcal

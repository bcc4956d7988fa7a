#include "config_file.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "util/error.h"

namespace bpmcal {
namespace {

// Line of `key =` in the file (1-based), 0 when not found: for messages only.
int LineOfKey(const std::string& text, const std::string& key) {
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    const auto b = line.find_first_not_of(" \t");
    if (b == std::string::npos || line.compare(b, key.size(), key) != 0) continue;
    const auto after = line.find_first_not_of(" \t", b + key.size());
    if (after != std::string::npos && (line[after] == '=' || line[after] == ':')) return n;
  }
  return 0;
}

}  // namespace

std::vector<std::string> ConfigKeysOf(const CLI::App* sub) {
  std::vector<std::string> keys = {sub->get_name()};
  for (const CLI::Option* opt : sub->get_options()) {
    const std::string name = opt->get_single_name();
    if (!name.empty() && name != "help" && name != "config") keys.push_back(name);
  }
  return keys;
}

void ApplyConfigFile(CLI::App* sub, const std::string& path,
                     const std::vector<std::string>& domain_tables) {
  std::ifstream in(path);
  if (!in) bpm::ThrowInput(path + ": cannot open config file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::istringstream parse(text);
  std::vector<CLI::ConfigItem> items;
  try {
    items = CLI::ConfigTOML().from_config(parse);
  } catch (const CLI::Error& e) {
    bpm::ThrowInputAt(path, 0, "", std::string("cannot read the config file: ") + e.what());
  }
  for (const CLI::ConfigItem& item : items) {
    if (item.name == "++" || item.name == "--") continue;  // section markers
    const int line = LineOfKey(text, item.name);
    if (!item.parents.empty() && std::find(domain_tables.begin(), domain_tables.end(),
                                           item.parents[0]) != domain_tables.end())
      continue;  // the subcommand's own reader takes this table
    if (!item.parents.empty() && !(item.parents.size() == 1 && item.parents[0] == sub->get_name())) {
      std::string tables = "[" + sub->get_name() + "]";
      for (const std::string& t : domain_tables) tables += ", [" + t + "]";
      bpm::ThrowInputAt(path, line, item.fullname(),
                        "unknown section (options go at the top or under [" + sub->get_name() +
                            "]; tables this subcommand reads: " + tables + ")");
    }
    CLI::Option* opt = sub->get_option_no_throw("--" + item.name);
    if (!opt || item.name == "config" || item.name == "help")
      bpm::ThrowInputAt(path, line, item.name,
                        "unknown option of bpmcal " + sub->get_name() +
                            " (keys are the long option names without --; see --help)");
    if (opt->count() > 0) continue;  // given on the command line: that wins
    try {
      opt->add_result(item.inputs);
      opt->run_callback();
    } catch (const CLI::Error& e) {
      bpm::ThrowInputAt(path, line, item.name, std::string("invalid value: ") + e.what());
    }
  }
}

}  // namespace bpmcal

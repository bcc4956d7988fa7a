#include "bond_model/manifest.h"

#include <ctime>

#include "bond_model/error.h"
#include "bond_model/sha256.h"
#include "bond_model/version.h"

namespace bpm {
namespace {

std::string UtcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace

void Manifest::AddInput(const std::filesystem::path& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) ThrowIo("cannot read the size of input " + path.string() + ": " + ec.message());
  inputs.push_back({path.string(), size, Sha256File(path)});
}

void Manifest::SetCommandLine(int argc, const char* const* argv) {
  command_line.assign(argv, argv + argc);
}

nlohmann::json ManifestToJson(const Manifest& m) {
  nlohmann::json inputs = nlohmann::json::array();
  for (const ManifestInput& in : m.inputs)
    inputs.push_back({{"path", in.path}, {"size_bytes", in.size}, {"sha256", in.sha256}});
  return {{"bpmcal_version", kVersion},     {"git_hash", kGitHash}, {"created_utc", UtcNow()},
          {"command_line", m.command_line}, {"inputs", inputs},     {"seed", m.seed},
          {"threads", m.threads},           {"dt_s", m.dt},         {"units", kUnitsNote},
          {"parameters", m.parameters}};
}

}  // namespace bpm

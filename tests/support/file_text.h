// Test support: the whole content of a file as a string (bytes as they are, no newline
// conversion); "" when it cannot be opened, so a missing output shows as a failed comparison.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace bpm::testing {

inline std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace bpm::testing

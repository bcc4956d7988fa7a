// Test support for the calibrate command-line tests: the shipped synthetic TA.XT curve cut short,
// so that a real calibration of it takes seconds.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace bpm::testing {

// Writes the header of experiments_data/synthetic_table1_taxt.txt and its samples up to 0.7 mm
// of travel (past the first fracture) to `path`; returns `path`.
inline std::filesystem::path WriteShortShippedCurve(const std::filesystem::path& path) {
  std::ifstream in(std::string(BPMCAL_SOURCE_DIR) + "/experiments_data/synthetic_table1_taxt.txt");
  std::ofstream out(path);
  bool data = false;
  for (std::string line; std::getline(in, line);) {
    if (data) {
      std::istringstream cells(line);
      double force = 0, mm = 0;
      if (cells >> force >> mm && mm > 0.7) break;
    }
    out << line << "\n";
    data = data || line.rfind("Force (g)", 0) == 0;
  }
  return path;
}

}  // namespace bpm::testing

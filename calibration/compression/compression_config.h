// Compression configs: a `[compression]` table in TOML, millimetres and mm/min at this edge as a
// texture-analyser user sets them (converted to SI here). Keys (all optional):
//   method = "explicit" | "accelerated" | "quasistatic"
//                                            speed_mm_per_min = 5.0     speed_factor = 200
//   density_scale = 1.0                      platen = "steel" | "pla"   trigger_force_g = 5.0
//   max_displacement_mm = 2.0                drop_fraction = 0.0        sample_displacement_mm = 0.005
//   dt = 2e-6 (s)                            threads = 0                gravity = true
#pragma once

#include <string>
#include <vector>

#include <toml++/toml.h>

#include "calibration/compression/compression.h"

namespace bpm {

// Platen speed multiplier of the accelerated method when none is given: 5 mm/min x 1200 =
// 0.1 m/s. The rate check (docs/compression.md) measured the difference against half that speed.
inline constexpr double kDefaultSpeedFactor = 1200.0;

// The tables a compression config may hold; any other top-level key or table is an error unless
// the caller names it in `also_known` (bpmcal compress/calibrate pass their long option names and
// their own table, which apps/bpmcal/config_file.h reads).
inline const std::vector<std::string> kCompressionConfigTables = {"compression", "bonds",
                                                                  "calibration", "block"};

CompressionOptions ReadCompressionConfig(const std::string& path,
                                         const std::vector<std::string>& also_known = {});
// The same from a parsed file (`path` names it in messages).
CompressionOptions ParseCompressionConfig(const toml::table& root, const std::string& path,
                                          const std::vector<std::string>& also_known = {});

}  // namespace bpm

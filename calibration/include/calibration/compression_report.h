// The run folder of a compression test: force_time.csv (time_s,displacement_mm,force_N),
// summary.json, run.h5 (curve, block, bonds) and force_time.svg. Written atomically, file by file.
#pragma once

#include <optional>
#include <string>

#include "calibration/compression.h"

namespace bpm {

void WriteCompressionOutputs(const std::string& dir, const Block& block, const BondParameters& bonds,
                             const CompressionOptions& options, const CompressionResult& result,
                             const std::optional<CompressionResult>& half_speed);

// A few lines for the terminal.
std::string CompressionBrief(const CompressionResult& r,
                             const std::optional<CompressionResult>& half_speed);

}  // namespace bpm

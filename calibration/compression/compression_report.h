// The run folder of a compression test: force_time.csv (time_s,displacement_mm,force_N),
// summary.json, run.h5 (the common layout of docs/output.md: the block as frame 0, the curve as
// /timeseries, its bonds, the figures under /compression), force_time.svg (force against time)
// and force_distance.svg (force against platen displacement in mm), each plot with its .png and
// .pdf (util/plot_export.h). Written as .partial files, renamed when all are complete.
#pragma once

#include <optional>
#include <string>

#include "calibration/compression/compression.h"

namespace bpm {

void WriteCompressionOutputs(const std::string& dir, const Block& block, const BondParameters& bonds,
                             const CompressionOptions& options, const CompressionResult& result,
                             const std::optional<CompressionResult>& half_speed);

// Reads back the curve and summary of a run folder written by WriteCompressionOutputs (peak,
// method and wall time from the curve and summary.json). Bad or missing files: kInput.
CompressionResult ReadCompressionRun(const std::string& dir);

// Compares `r` with a reference run (CompareCurves, peak ratio, wall-time ratio reference / r),
// writes `dir`/comparison.json and returns a line for the terminal.
std::string WriteReferenceComparison(const std::string& dir, const std::string& reference_dir,
                                     const CompressionResult& reference, const CompressionResult& r);

// A few lines for the terminal.
std::string CompressionBrief(const CompressionResult& r,
                             const std::optional<CompressionResult>& half_speed);

}  // namespace bpm

// Checkpoint/restart of a compression run (bpmcal compress --checkpoint-every / --resume): the
// run's own accumulators (the force-time samples, the peak, the trigger state) next to the
// engine state, and the fingerprint that ties a checkpoint to its block, bond law and options.
#pragma once

#include <string>

#include "bond_model/io/checkpoint.h"
#include "calibration/compression/compression.h"
#include "util/run_key.h"

namespace bpm {

// What RunCompression carries from one step to the next besides the engine.
struct CompressionLoopState {
  double travel_at_trigger = -1.0;  // m; < 0 until the trigger force is reached
  double last_report = 0.0;         // m, displacement of the last progress report
};

// SHA-256 over the block (positions, radii, bonds), the bond law and the options that change the
// numbers (not the thread count: results do not depend on it).
std::string CompressionRunKey(const Block& block, const BondParameters& bonds,
                              const CompressionOptions& options);
// The same key with its fields by name (RunKey::fields), which a checkpoint stores so that a
// refused resume names the inputs that differ; CompressionRunKey is its Digest().
RunKey CompressionRunKeyFields(const Block& block, const BondParameters& bonds,
                               const CompressionOptions& options);

void SaveCompressionState(const CompressionResult& r, const CompressionLoopState& loop,
                          CheckpointData* c);
void RestoreCompressionState(const CheckpointData& c, CompressionResult* r,
                             CompressionLoopState* loop);

}  // namespace bpm

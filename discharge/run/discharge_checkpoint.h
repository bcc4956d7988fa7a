// Checkpoint/restart of a discharge run (bpmcal discharge --checkpoint-every / --resume): what
// RunDischarge accumulates besides the engine and the run folder (the ground bookkeeping, the
// flow series, the torque sums), and the fingerprint that ties a checkpoint to its inputs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bond_model/io/checkpoint.h"
#include "discharge/run/discharge_run.h"
#include "util/run_key.h"

namespace bpm {

struct DischargeLoopState {
  std::vector<std::uint8_t> state;  // per sphere, a FeedSphereState (feed_factory.h)
  double torque_sum = 0.0, interval_torque = 0.0, last_landed = 0.0, last_t = 0.0;
  long long interval_steps = 0;
  double next_sample = 0.0;
  std::vector<double> brush_peak_angle;  // rad, per compliant brush segment, largest |theta| yet
};

// SHA-256 over the block file, the bond law and every option that changes the numbers (not the
// thread count, the out folder or the command line).
std::string DischargeRunKey(const DischargeOptions& options);
// The same key before hashing: its fields by name.
RunKey DischargeRunKeyFields(const DischargeOptions& options);

void SaveDischargeState(const DischargeSummary& s, const DischargeLoopState& loop,
                        CheckpointData* c);
void RestoreDischargeState(const CheckpointData& c, DischargeSummary* s, DischargeLoopState* loop);

}  // namespace bpm

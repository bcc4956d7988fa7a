// The loop of every long run (bpmcal simulate, compress, discharge): step the engine, save a
// checkpoint every N steps, resume from the latest one, report progress with the time left.
// What differs between runs (their accumulators, their writer, when they stop) enters as hooks,
// so checkpointing and resuming are written once.
//
//   RunLoop loop(&sim, {RunKey("compress")...Digest(), checkpoint_options, total_steps}, hooks);
//   loop.Start();  // resumes (run key checked, state and hooks.restore) or calls hooks.begin
//   ...            // set-up that needs the resumed state
//   loop.Run();    // steps until total_steps or hooks.after_step returns false
//
// A checkpoint holds the state between two steps: it is taken when the step count is a
// multiple of every_steps (never at the step it resumed from), before the next step.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "bond_model/io/checkpoint.h"
#include "bond_model/step/simulation.h"
#include "bond_model/step/thread_governor.h"

namespace bpm {

struct RunLoopOptions {
  std::string run_key;         // identity of the run's inputs (util/run_key.h)
  CheckpointOptions checkpoint;  // every N steps into dir; resume from resume_dir
  long long total_steps = -1;  // the step count at which the run ends; < 0: after_step decides
  double progress_every_s = 1.0;  // wall seconds between progress reports
  // The run key's fields (RunKey::fields().dump()), stored beside it: a refused resume names the
  // inputs that differ. Empty: only the digest is kept.
  std::string run_key_fields = "";
  // Adapt the team size to the machine's load (thread_governor.h), from the engine's thread
  // count down; BPMCAL_ADAPTIVE_THREADS=0 in the environment keeps the count fixed.
  bool adapt_threads = true;
  ThreadGovernorOptions governor{};  // max_threads is taken from the engine
};

struct RunLoopProgress {
  long long steps = 0;          // engine steps done (all of them, resumed ones included)
  long long total_steps = -1;   // as in RunLoopOptions
  double steps_per_second = 0;  // over this process's steps
  double seconds_left = -1;     // estimate; < 0 when total_steps is unknown
  int threads = 1;              // the team size the governor keeps
};

struct RunLoopHooks {
  std::function<void()> begin;     // a fresh start: write headers, first frames
  std::function<bool()> after_step;  // after each step; false: stop now
  // The run's own state into / out of a checkpoint; `dir` is the checkpoint's folder, for files
  // besides state.h5 (a writer's partial outputs).
  std::function<void(CheckpointData*, const std::filesystem::path& dir)> save;
  std::function<void(const CheckpointData&, const std::filesystem::path& dir)> restore;
  std::function<void(const RunLoopProgress&)> progress;  // at most every progress_every_s
};

class RunLoop {
 public:
  RunLoop(Simulation* sim, RunLoopOptions options, RunLoopHooks hooks);
  // Resuming: reads the latest checkpoint, refuses (kInput) one with another run key, restores
  // the engine, then hooks.restore. Otherwise clears the checkpoint folder (when checkpointing)
  // and calls hooks.begin. Returns true when it resumed.
  bool Start();
  // Steps until total_steps or until after_step returns false.
  void Run();
  long long resumed_step() const { return resumed_step_; }  // -1 when started afresh
  const ThreadGovernor& governor() const { return governor_; }

 private:
  void SaveCheckpoint();
  void MaybeReport();
  void Govern();
  Simulation* sim_;
  RunLoopOptions options_;
  RunLoopHooks hooks_;
  CheckpointFolder folder_;
  ThreadGovernor governor_;
  long long resumed_step_ = -1;
  long long first_step_ = 0;  // step count when Run began
  double started_ = 0, last_report_ = 0;  // wall seconds
};

}  // namespace bpm

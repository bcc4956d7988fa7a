#include "bond_model/step/run_loop.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace bpm {
namespace {

double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

ThreadGovernorOptions GovernorFor(const Simulation& sim, const RunLoopOptions& o) {
  ThreadGovernorOptions g = o.governor;
  const char* env = std::getenv("BPMCAL_ADAPTIVE_THREADS");
  // Inside a caller's parallel loop (the calibration steps its runs so) the team is the caller's.
  const bool off = !o.adapt_threads || (env && std::strcmp(env, "0") == 0) || omp_in_parallel();
  g.max_threads = off ? 1 : sim.options().threads > 0 ? sim.options().threads : omp_get_max_threads();
  return g;
}

}  // namespace

RunLoop::RunLoop(Simulation* sim, RunLoopOptions options, RunLoopHooks hooks)
    : sim_(sim), options_(std::move(options)), hooks_(std::move(hooks)),
      folder_(options_.checkpoint.dir), governor_(GovernorFor(*sim_, options_)) {}

bool RunLoop::Start() {
  const CheckpointOptions& ck = options_.checkpoint;
  if (!ck.resuming()) {
    if (ck.enabled()) folder_.Clear();
    if (hooks_.begin) hooks_.begin();
    return false;
  }
  const std::filesystem::path from = CheckpointFolder(ck.resume_dir).Latest();
  const CheckpointData c = CheckpointData::Read(from / "state.h5");
  CheckRunKey(c, options_.run_key, options_.run_key_fields);
  sim_->RestoreCheckpoint(c);
  if (hooks_.restore) hooks_.restore(c, from);
  resumed_step_ = sim_->step_count();
  return true;
}

void RunLoop::SaveCheckpoint() {
  CheckpointData c;
  c.PutString("run.key", options_.run_key);
  if (!options_.run_key_fields.empty()) c.PutString("run.key_fields", options_.run_key_fields);
  sim_->SaveCheckpoint(&c);
  const std::filesystem::path dir = folder_.Begin(sim_->step_count());
  if (hooks_.save) hooks_.save(&c, dir);
  c.Write(dir / "state.h5");
  folder_.Commit();
}

void RunLoop::MaybeReport() {
  const double now = WallSeconds();
  if (now - last_report_ < options_.progress_every_s) return;
  last_report_ = now;
  RunLoopProgress p;
  p.steps = sim_->step_count();
  p.total_steps = options_.total_steps;
  p.threads = governor_.kept();
  p.steps_per_second = (p.steps - first_step_) / std::max(now - started_, 1e-9);
  if (p.total_steps >= 0)
    p.seconds_left = (p.total_steps - p.steps) / std::max(p.steps_per_second, 1e-9);
  hooks_.progress(p);
}

// Every 32 steps: the governor's clock, and the team size it asks for. A change of the kept
// count is said on stderr (a run that slows down tells why).
void RunLoop::Govern() {
  const int kept = governor_.kept();
  const bool changed = governor_.Tick(sim_->step_count(), WallSeconds());
  // Every time, not only on a change: the engine's Prepare (bonds formed mid-run) sets its own.
  if (governor_.max_threads() > 1) omp_set_num_threads(governor_.threads());
  if (changed && governor_.kept() != kept && !std::getenv("BPMCAL_QUIET"))
    std::fprintf(stderr, "threads: now %d, not %d (%s: other programs are using the cores)\n",
                 governor_.kept(), kept, governor_.last_change().c_str());
}

void RunLoop::Run() {
  const long long every = options_.checkpoint.every_steps;
  first_step_ = sim_->step_count();
  started_ = last_report_ = WallSeconds();
  while (options_.total_steps < 0 || sim_->step_count() < options_.total_steps) {
    const long long n = sim_->step_count();
    if (every > 0 && n > 0 && n % every == 0 && n != resumed_step_) SaveCheckpoint();
    sim_->Step();
    if (hooks_.after_step && !hooks_.after_step()) break;
    // The clock is read every 256 steps only: a step can take a microsecond.
    if (hooks_.progress && (sim_->step_count() & 255) == 0) MaybeReport();
    if ((sim_->step_count() & 31) == 0) Govern();
  }
}

}  // namespace bpm

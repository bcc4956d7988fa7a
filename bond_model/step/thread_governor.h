// How many threads a long run uses from one moment to the next. On a machine where other
// programs take cores, a run on all its threads can be several times slower than on fewer:
// every thread waits at each phase's end for the slowest, and a descheduled one holds up the
// team (docs/benchmarks.md, "Measuring on a loaded machine"). The governor times the run in
// windows of wall time, now and then tries the next count down or up for one window, and keeps
// whichever stepped faster. A step's results do not depend on the team size (thread_split.h),
// so this moves the speed only, never a bit of the results.
//
//   ThreadGovernor g({.max_threads = 2});
//   sim.SetThreads(g.threads());
//   each step: if (g.Tick(steps_done, WallSeconds())) sim.SetThreads(g.threads());
//
// A failed trial doubles the wait before the next (up to max_wait_windows), so an idle machine
// pays one slow window in many; a kept one starts the waits again.
#pragma once

#include <string>

namespace bpm {

struct ThreadGovernorOptions {
  int max_threads = 1;          // the user's --threads; 1: the governor never changes anything
  double window_s = 0.5;        // wall seconds per measuring window
  long long min_window_steps = 32;  // a window is at least this many steps
  int first_wait_windows = 8;   // windows on the kept count before the first trial
  int max_wait_windows = 120;   // the longest wait between trials (a minute at 0.5 s)
  double min_gain = 0.05;       // a trial count is kept when it steps this much faster
  // Steps after a change of team size before its window opens: the particles' split over the
  // new team settles (ThreadSplit rebalances every 16 steps) and the caches warm.
  long long settle_steps = 64;
};

class ThreadGovernor {
 public:
  explicit ThreadGovernor(ThreadGovernorOptions options);

  int threads() const { return current_; }  // the team size for the next steps
  int kept() const { return kept_; }         // the count that stepped fastest so far
  int max_threads() const { return o_.max_threads; }
  // Called after a step with the run's step count and the wall clock (s). Returns true when the
  // team size changed (a trial begins or ends, or a trial count is kept).
  bool Tick(long long steps, double now_s);
  // What the last change of kept() measured, e.g. "1 thread steps at 1377/s, 2 at 727/s".
  const std::string& last_change() const { return why_; }
  int trials() const { return trials_; }

 private:
  bool EndWindow(double rate);
  int Neighbour() const;

  ThreadGovernorOptions o_;
  int kept_;              // the count that stepped fastest so far
  int current_;           // kept_, or the trial count during a trial window
  bool trying_down_ = true;  // the next trial goes below kept_ (else above)
  double kept_rate_ = 0;  // steps/s of kept_'s last window
  int wait_;              // windows left on kept_ before the next trial
  int wait_length_;       // the current wait between trials
  long long window_steps0_ = -1;  // < 0: the next Tick opens a window
  double window_t0_ = 0;
  long long settle_until_ = 0;  // no window opens before this step count (after a change)
  int trials_ = 0;
  std::string why_;
};

}  // namespace bpm

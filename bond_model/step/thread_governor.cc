#include "bond_model/step/thread_governor.h"

#include <algorithm>
#include <cstdio>

namespace bpm {

ThreadGovernor::ThreadGovernor(ThreadGovernorOptions options)
    : o_(options), kept_(std::max(1, options.max_threads)), current_(kept_),
      wait_(options.first_wait_windows), wait_length_(options.first_wait_windows) {}

// The count a trial tries: half or double the kept one, within [1, max_threads], alternating
// down and up where both exist.
int ThreadGovernor::Neighbour() const {
  const int down = std::max(1, kept_ / 2), up = std::min(o_.max_threads, 2 * kept_);
  if (down == kept_) return up;
  if (up == kept_) return down;
  return trying_down_ ? down : up;
}

bool ThreadGovernor::Tick(long long steps, double now_s) {
  if (o_.max_threads <= 1) return false;
  if (window_steps0_ < 0) {
    if (steps < settle_until_) return false;
    window_steps0_ = steps;
    window_t0_ = now_s;
    return false;
  }
  const long long n = steps - window_steps0_;
  const double dt = now_s - window_t0_;
  if (n < o_.min_window_steps || dt < o_.window_s) return false;
  window_steps0_ = steps;
  window_t0_ = now_s;
  if (!EndWindow(n / dt)) return false;
  window_steps0_ = -1;
  settle_until_ = steps + o_.settle_steps;
  return true;
}

bool ThreadGovernor::EndWindow(double rate) {
  const int before = current_;
  if (current_ != kept_) {  // a trial window ended
    char buf[160];
    if (rate > kept_rate_ * (1.0 + o_.min_gain)) {
      std::snprintf(buf, sizeof buf, "%d thread%s step at %.0f/s, %d at %.0f/s", current_,
                    current_ == 1 ? "" : "s", rate, kept_, kept_rate_);
      why_ = buf;
      kept_ = current_;
      kept_rate_ = rate;
      wait_length_ = o_.first_wait_windows;
    } else {
      wait_length_ = std::min(2 * wait_length_, o_.max_wait_windows);
      current_ = kept_;
    }
    trying_down_ = !trying_down_;
    wait_ = wait_length_;
  } else {
    kept_rate_ = rate;
    if (--wait_ <= 0) {
      current_ = Neighbour();
      ++trials_;
    }
  }
  return current_ != before;
}

}  // namespace bpm

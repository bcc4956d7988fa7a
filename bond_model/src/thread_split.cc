#include "bond_model/thread_split.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "bond_model/error.h"

namespace bpm {

std::vector<int> BalancedBounds(const std::vector<int>& bounds, const std::vector<double>& busy,
                                double damping) {
  const int threads = static_cast<int>(bounds.size()) - 1;
  if (threads < 2 || static_cast<int>(busy.size()) != threads) return bounds;
  double total = 0.0;
  for (double b : busy) total += std::max(b, 0.0);
  if (!(total > 0.0) || !std::isfinite(total)) return bounds;
  std::vector<int> out = bounds;
  // The work as a function of the particle index: piecewise linear, range t adding busy[t]
  // evenly over [bounds[t], bounds[t + 1]). Bound k goes where it reaches k / threads of the total.
  int t = 0;
  double before = 0.0;  // work of the ranges below t
  for (int k = 1; k < threads; ++k) {
    const double target = total * k / threads;
    while (t < threads - 1 && before + std::max(busy[t], 0.0) < target) {
      before += std::max(busy[t], 0.0);
      ++t;
    }
    const double b = std::max(busy[t], 0.0);
    const double len = bounds[t + 1] - bounds[t];
    const double frac = b > 0.0 ? std::clamp((target - before) / b, 0.0, 1.0) : 0.0;
    const double ideal = bounds[t] + frac * len;
    const double moved = bounds[k] + damping * (ideal - bounds[k]);
    out[k] = static_cast<int>(std::lround(moved));
  }
  for (int k = 1; k < threads; ++k) out[k] = std::clamp(out[k], out[k - 1], bounds[threads]);
  return out;
}

void ThreadSplit::Reset(int threads, int n) {
  threads = std::max(threads, 1);
  bounds_.resize(threads + 1);
  for (int t = 0; t <= threads; ++t)
    bounds_[t] = static_cast<int>(static_cast<long long>(n) * t / threads);
  busy_.assign(threads, Slot{});
  total_.assign(threads, 0.0);
  since_ = 0;
  steps_ = 0;
}

void ThreadSplit::Fix(std::vector<int> bounds) {
  if (bounds.size() < 2 || bounds.front() != 0)
    ThrowInput("thread split: bounds must start at 0 and name at least one thread");
  for (std::size_t k = 1; k < bounds.size(); ++k)
    if (bounds[k] < bounds[k - 1])
      ThrowInput("thread split: bounds must not decrease (bound " + std::to_string(k) + ")");
  const int threads = static_cast<int>(bounds.size()) - 1;
  bounds_ = std::move(bounds);
  busy_.assign(threads, Slot{});
  total_.assign(threads, 0.0);
  since_ = 0;
  steps_ = 0;
  adaptive_ = false;
}

bool ThreadSplit::EndStep() {
  ++steps_;
  if (++since_ < kStepsPerRebalance) return false;
  since_ = 0;
  const int n = threads();
  std::vector<double> busy(n);
  double mean = 0.0;
  for (int t = 0; t < n; ++t) {
    busy[t] = busy_[t].seconds;
    total_[t] += busy[t];
    busy_[t].seconds = 0.0;
    mean += busy[t] / n;
  }
  if (!adaptive_ || n < 2 || !(mean > 0.0)) return false;
  double worst = 0.0;
  for (double b : busy) worst = std::max(worst, std::abs(b - mean));
  if (worst < kTolerance * mean) return false;
  std::vector<int> next = BalancedBounds(bounds_, busy, kDamping);
  if (next == bounds_) return false;
  bounds_ = std::move(next);
  return true;
}

}  // namespace bpm

// Progress lines on stderr for long work: fraction, message, elapsed and estimated time left.
// Prints at most a few times per second; silent when BPMCAL_QUIET is set.
#pragma once

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace bpmcal {

class Progress {
 public:
  explicit Progress(std::string what)
      : what_(std::move(what)), start_(std::chrono::steady_clock::now()),
        quiet_(std::getenv("BPMCAL_QUIET") != nullptr) {}

  void Update(double fraction, const std::string& message) {
    const auto now = std::chrono::steady_clock::now();
    if (quiet_ || std::chrono::duration<double>(now - last_).count() < 0.5) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double left = fraction > 1e-6 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    std::fprintf(stderr, "%s: %5.1f %% %s (elapsed %.0f s, about %.0f s left)\n", what_.c_str(),
                 100.0 * fraction, message.c_str(), elapsed, left);
  }
  void Done() {
    if (quiet_) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "%s: done in %.1f s\n", what_.c_str(), elapsed);
  }

 private:
  std::string what_;
  std::chrono::steady_clock::time_point start_, last_{};
  bool quiet_;
};

}  // namespace bpmcal

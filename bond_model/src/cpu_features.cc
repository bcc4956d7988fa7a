#include "cpu_features.h"

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace bpm {
namespace {

std::atomic<int> g_forced_scalar{-1};  // -1: not asked yet

bool ScalarAsked() {
  int forced = g_forced_scalar.load(std::memory_order_relaxed);
  if (forced < 0) {
    const char* env = std::getenv("BPMCAL_SCALAR");
    forced = env != nullptr && std::strcmp(env, "1") == 0 ? 1 : 0;
    int expected = -1;
    g_forced_scalar.compare_exchange_strong(expected, forced);
    forced = g_forced_scalar.load(std::memory_order_relaxed);
  }
  return forced == 1;
}

}  // namespace

bool CpuHasAvx2() {
#if defined(__x86_64__)
  static const bool have = __builtin_cpu_supports("avx2");
  return have;
#else
  return false;
#endif
}

bool UseAvx2Passes() { return CpuHasAvx2() && !ScalarAsked(); }

void SetScalarPassesForTesting(bool scalar) { g_forced_scalar.store(scalar ? 1 : 0); }

}  // namespace bpm

#include "cpu_features.h"

namespace bpm {

bool CpuHasAvx2() {
#if defined(__x86_64__)
  static const bool have = __builtin_cpu_supports("avx2");
  return have;
#else
  return false;
#endif
}

}  // namespace bpm

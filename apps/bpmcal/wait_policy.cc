#include "wait_policy.h"

#include <unistd.h>

#include <cstdlib>

namespace bpmcal {

void PreferYieldingOmpWait(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT") ||
      std::getenv("BPMCAL_OMP_DEFAULTS"))
    return;
  if (setenv("GOMP_SPINCOUNT", kGompSpinCount, 1) != 0) return;
  execv("/proc/self/exe", argv);
  unsetenv("GOMP_SPINCOUNT");  // exec failed: say nothing, run with the defaults
}

}  // namespace bpmcal

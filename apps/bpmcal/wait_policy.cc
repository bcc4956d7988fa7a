#include "wait_policy.h"

#include <unistd.h>

#include <climits>
#include <cstdlib>

namespace bpmcal {

void PreferYieldingOmpWait(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT") ||
      std::getenv("BPMCAL_OMP_DEFAULTS"))
    return;
  // The program's own file, by its real name (exec'ing /proc/self/exe itself would rename the
  // process "exe" in ps and top).
  char self[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return;
  self[n] = '\0';
  if (setenv("GOMP_SPINCOUNT", kGompSpinCount, 1) != 0) return;
  execv(self, argv);
  unsetenv("GOMP_SPINCOUNT");  // exec failed: say nothing, run with the defaults
}

}  // namespace bpmcal

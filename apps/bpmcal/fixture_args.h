// The texture analyser's fixture sizes on the command line (--probe-diameter, --span), in mm as
// the fixtures are sold: compress and calibrate check them the same way.
#pragma once

#include <cstdio>
#include <string>

#include "util/error.h"

namespace bpmcal {

// Throws bpm::Error kInput when `mm` is not positive, or is below a twentieth of a granule (a
// size in metres typed where mm are expected).
inline void CheckFixtureSizeMm(const char* option, double mm) {
  char m[200];
  if (!(mm > 0.0)) {
    std::snprintf(m, sizeof m, "%s: must be > 0 mm, got %g", option, mm);
    bpm::ThrowInput(m);
  }
  if (mm < 0.1) {
    std::snprintf(m, sizeof m,
                  "%s %g mm is less than 5 %% of a granule; the option is in mm: metres typed as "
                  "mm?",
                  option, mm);
    bpm::ThrowInput(m);
  }
}

}  // namespace bpmcal

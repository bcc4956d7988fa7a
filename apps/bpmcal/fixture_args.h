// The texture analyser's fixture sizes on the command line (--probe-diameter, --span), in mm as
// the fixtures are sold: compress and calibrate declare, check and convert them the same way.
//
//   FixtureArgs f;                       // in the command's argument struct
//   f.AddOptions(sub, "Punch", "Bend");  // where the options belong in --help
//   f.Check(sub, has_punch, has_bend, [](const std::string& test) { return "..."; });
//   f.ApplyTo(&texture_test);            // its kind set: SI from here on
#pragma once

#include <CLI/CLI.hpp>
#include <cstdio>
#include <functional>
#include <string>

#include "calibration/compression/texture_test.h"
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

// --probe-diameter and --span as typed, and what is done with them.
struct FixtureArgs {
  double probe_diameter_mm = 4.0;  // mm, the punch's probe (the TA.XT P/4)
  double span_mm = 12.0;           // mm, between the bend's two support lines

  // Declares both options on `sub`; each help text starts with `punch_label` or `bend_label`
  // ("Punch", "Punch data").
  void AddOptions(CLI::App* sub, const std::string& punch_label, const std::string& bend_label) {
    sub->add_option("--probe-diameter", probe_diameter_mm,
                    punch_label + ": the probe's diameter (mm; default 4, the TA.XT P/4)");
    sub->add_option("--span", span_mm,
                    bend_label + ": distance between the two support lines (mm; default 12)");
  }

  // Checks each option that was given (on the command line or by --config), before anything is
  // read: it must go with a test of its kind (`has_punch`, `has_bend`), else kInput
  // "<option> applies to " + misplaced("punch" or "bend"); its size by CheckFixtureSizeMm.
  void Check(const CLI::App* sub, bool has_punch, bool has_bend,
             const std::function<std::string(const std::string& test)>& misplaced) const {
    auto check = [&](const char* option, double mm, bool applies, const char* test) {
      if (sub->get_option(option)->count() == 0) return;
      if (!applies) bpm::ThrowInput(std::string(option) + " applies to " + misplaced(test));
      CheckFixtureSizeMm(option, mm);
    };
    check("--probe-diameter", probe_diameter_mm, has_punch, "punch");
    check("--span", span_mm, has_bend, "bend");
  }

  // The size of `test`'s kind (already set) in metres onto it: the probe's diameter of a punch,
  // the span of a bend; a uniaxial test has neither.
  void ApplyTo(bpm::TextureTest* test) const {
    if (test->kind == bpm::TextureTestKind::kPunch) test->probe_diameter = probe_diameter_mm * 1e-3;
    if (test->kind == bpm::TextureTestKind::kBend) test->span = span_mm * 1e-3;
  }
};

}  // namespace bpmcal

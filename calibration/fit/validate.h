// `bpmcal validate FILE`: a calibration's values beside the paper's Table 1, from the
// calibrated.toml or the report.json that `bpmcal calibrate` wrote (calibration_report.h).
//
// Each parameter's row: Table 1, the calibrated value, the relative difference, and either its
// standard error with |difference| / error and whether the data determined it, or "fixed" when
// the calibration did not fit it (held at its start value: no error bar, and nothing to judge).
// A fitted parameter without an error bar (null in report.json: not estimable) says so.
//
// Strict, as every reader of user files here: an unknown or misspelt key ([bonds], the
// [calibration] table, report.json's "bonds", "parameters" and "fixed"), a value of the wrong
// type, a missing parameter are input errors (exit 2) naming the file, the key and what was
// expected.
#pragma once

#include <string>

namespace bpm {

std::string ValidateCalibration(const std::string& path);

}  // namespace bpm

// The run folder of a calibration: calibrated.toml ([bonds] as compress/discharge read it, plus
// a [calibration] table of metadata), report.json (values, standard errors, correlation, cost,
// iterations, evaluations, wall time, identifiability; each curve's test and fixture sizes, and
// the information by test), fit.svg (measured vs fitted, residuals; and fit.png, fit.pdf) and
// report.html (calibration_html.h: all of it on one self-contained page, with the command line).
#pragma once

#include <string>

#include "calibration/fit/calibrate.h"

namespace bpm {

void WriteCalibrationOutputs(const std::string& dir, const CalibrationOptions& options,
                             const CalibrationSummary& summary,
                             const std::vector<std::string>& data_files,
                             const std::vector<std::string>& curve_files = {},
                             const std::vector<std::string>& command_line = {});

}  // namespace bpm

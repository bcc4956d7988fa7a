// fit.svg of a calibration run folder: measured against fitted force above the residuals, with
// what the fit used in view. A staged fit (staged_fit.h) takes the strengths from each measured
// curve's strength feature P (its first fracture, or its highest force when it never drops) and
// the stiffnesses from the curve up to elastic_fraction x P: both points are marked on every
// measured curve, found by the staged fit's own definitions on the plotted (triggered) curve.
// The fitted values are listed in the plot: name, value, unit, standard error.
#pragma once

#include <string>

#include "calibration/fit/calibrate.h"

namespace bpm {

std::string FitSvg(const CalibrationOptions& options, const CalibrationSummary& summary);

}  // namespace bpm

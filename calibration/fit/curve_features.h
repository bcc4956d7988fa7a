// The features of one force curve that the staged fit reads (staged_fit.h), as numbers of their
// own: the elastic slope (what the elastic stage fits: the curve up to `elastic_fraction` of the
// strength feature P), the strength feature P itself (the first fracture, FindStrengthFeature),
// and the crushing peak (the highest smoothed force of the whole curve, SmoothedPeak). The
// sensitivity table of docs/calibration.md (bench/bench_sensitivity.cc) is measured on these.
#pragma once

#include "calibration/fit/staged_fit.h"
#include "calibration/instrument/force_curve.h"

namespace bpm {

struct CurveFeatures {
  // N/m: least-squares slope of force on displacement (on time in N/s when the curve has no
  // displacement) over the samples from the first up to the first at or above
  // elastic_fraction x P: the part of the curve the elastic stage fits (CutAtFraction there).
  double elastic_slope = 0.0;
  double elastic_end = 0.0;    // s: the time of the last sample of that part
  StrengthFeature strength;    // P: the smoothed first fracture (or highest force)
  double crushing_peak = 0.0;  // N: the maximum of the centred moving average over the curve
};

// `curve` starts at the trigger (ApplyTrigger, or a RunCompression result); `window` and `drop`
// as CalibrationOptions' peak_window and fracture_drop.
CurveFeatures MeasureCurveFeatures(const ForceCurve& curve, int window, double drop,
                                   double elastic_fraction);
// The least-squares slope of force on displacement (on time without it) over the samples at
// times up to `end_time`: the elastic slope of a simulated curve on a measured curve's elastic
// part (the elastic stage compares the simulation with the measurement there, wherever the
// simulation's own P lies). 0 with fewer than 2 samples.
double ElasticSlopeUpTo(const ForceCurve& curve, double end_time);
// The same with CalibrationOptions' defaults (5 samples, 10 %, 50 %).
CurveFeatures MeasureDefaultCurveFeatures(const ForceCurve& curve);

}  // namespace bpm

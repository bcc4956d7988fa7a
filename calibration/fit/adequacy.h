// Model adequacy: does the fitted parameter set reproduce each measured curve? A fit can converge,
// with small error bars, to a set that misses the curve (the wrong parameters free, a bond radius
// held at the wrong value); its error bars then describe a model that is not the data's. So each
// calibration judges the fitted curves against the measured ones, over the whole curve, and a
// parameter is never called determined by a fit that misses.
//
// Per curve, on the fit's grid (calibrate.h), unweighted:
//   rms        sqrt(mean (F_sim - F_meas)^2) / P, P the measured peak force
//   peak       (max F_sim - P) / P
//   post_peak  the rms over the grid times after the measured peak (NaN when there are none)
//   noise      the measured curve's own scatter, sigma = 1.4826 MAD(d2F) / sqrt(6) over the raw
//              samples (d2F the second differences: for white noise var(d2F) = 6 sigma^2; the
//              median absolute deviation ignores the few large second differences where bonds
//              break), as a fraction of P
// A curve is reproduced when rms <= limits.rms and |peak| <= limits.peak.
#pragma once

#include <string>
#include <vector>

#include "calibration/instrument/force_curve.h"

namespace bpm {

struct AdequacyLimits {
  double rms = 0.10;   // of the measured peak
  double peak = 0.10;  // relative error of the peak force
};

struct CurveAdequacy {
  std::string name;
  double peak_N = 0.0, simulated_peak_N = 0.0;  // N
  double rms = 0.0, peak = 0.0, post_peak = 0.0, noise = 0.0;  // fractions (see above)
  bool reproduced = false;
};

struct Adequacy {
  std::vector<CurveAdequacy> curves;
  bool adequate = false;  // every curve reproduced
  AdequacyLimits limits;
  std::string Verdict() const;  // one line: adequate, or which curve misses and by how much
};

// sigma of the noise of a sampled force (N), from the second differences (above); 0 for fewer
// than 3 samples.
double RobustNoise(const std::vector<double>& force_N);

// `grid_measured[k]` and `simulated[k]` share their times (the fit's grid); `raw[k]` is the
// measured curve after the trigger, for the noise.
Adequacy JudgeAdequacy(const std::vector<ForceCurve>& raw,
                       const std::vector<ForceCurve>& grid_measured,
                       const std::vector<ForceCurve>& simulated, const AdequacyLimits& limits = {});

}  // namespace bpm

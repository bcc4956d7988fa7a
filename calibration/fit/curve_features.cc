#include "calibration/fit/curve_features.h"

#include <algorithm>
#include <cmath>

#include "calibration/fit/calibrate.h"

namespace bpm {

CurveFeatures MeasureCurveFeatures(const ForceCurve& c, int window, double drop,
                                   double elastic_fraction) {
  CurveFeatures out;
  window = std::max(1, window);
  out.strength = FindStrengthFeature(c.force_N, window, drop);
  out.crushing_peak = SmoothedPeak(c.force_N, window);
  // The elastic part: as the elastic stage cuts it, up to and including the first sample at or
  // above elastic_fraction x P.
  std::size_t n = 0;
  while (n < c.force_N.size()) {
    ++n;
    if (c.force_N[n - 1] >= elastic_fraction * out.strength.force) break;
  }
  if (n == 0) return out;
  out.elastic_end = c.time_s[n - 1];
  out.elastic_slope = ElasticSlopeUpTo(c, out.elastic_end);
  return out;
}

double ElasticSlopeUpTo(const ForceCurve& c, double end_time) {
  const std::vector<double>& x = c.displacement_m.empty() ? c.time_s : c.displacement_m;
  std::size_t n = 0;
  while (n < c.time_s.size() && c.time_s[n] <= end_time) ++n;
  if (n < 2) return 0.0;
  double mx = 0.0, my = 0.0;
  for (std::size_t k = 0; k < n; ++k) mx += x[k], my += c.force_N[k];
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    sxx += (x[k] - mx) * (x[k] - mx), sxy += (x[k] - mx) * (c.force_N[k] - my);
  return sxx > 0.0 ? sxy / sxx : 0.0;
}

CurveFeatures MeasureDefaultCurveFeatures(const ForceCurve& c) {
  const CalibrationOptions d;
  return MeasureCurveFeatures(c, d.peak_window, d.fracture_drop, d.elastic_fraction);
}

}  // namespace bpm

#include "calibration/fit/adequacy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "util/error.h"

namespace bpm {
namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + m, v.end());
  const double hi = v[m];
  if (v.size() % 2 == 1) return hi;
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + m));
}

}  // namespace

double RobustNoise(const std::vector<double>& f) {
  if (f.size() < 3) return 0.0;
  std::vector<double> d2;
  for (std::size_t i = 1; i + 1 < f.size(); ++i) d2.push_back(f[i + 1] - 2.0 * f[i] + f[i - 1]);
  const double med = Median(d2);
  for (double& x : d2) x = std::abs(x - med);
  return 1.4826 * Median(d2) / std::sqrt(6.0);
}

Adequacy JudgeAdequacy(const std::vector<ForceCurve>& raw,
                       const std::vector<ForceCurve>& grid_measured,
                       const std::vector<ForceCurve>& simulated, const AdequacyLimits& limits) {
  if (grid_measured.size() != simulated.size() || raw.size() != simulated.size())
    ThrowInput("adequacy: measured and simulated curves differ in number");
  Adequacy a;
  a.limits = limits;
  a.adequate = true;
  for (std::size_t c = 0; c < simulated.size(); ++c) {
    const ForceCurve& m = grid_measured[c];
    const ForceCurve& s = simulated[c];
    if (m.force_N.size() != s.force_N.size() || m.force_N.empty())
      ThrowInput("adequacy: curve '" + m.name + "' and its simulation differ in length");
    CurveAdequacy q;
    q.name = m.name;
    const auto peak_it = std::max_element(m.force_N.begin(), m.force_N.end());
    const std::size_t peak_index = peak_it - m.force_N.begin();
    q.peak_N = *peak_it;
    q.simulated_peak_N = *std::max_element(s.force_N.begin(), s.force_N.end());
    double sum = 0.0, post = 0.0;
    int n_post = 0;
    for (std::size_t k = 0; k < m.force_N.size(); ++k) {
      const double e = s.force_N[k] - m.force_N[k];
      sum += e * e;
      if (k > peak_index) {
        post += e * e;
        ++n_post;
      }
    }
    const double p = q.peak_N > 0.0 ? q.peak_N : 1.0;
    q.rms = std::sqrt(sum / m.force_N.size()) / p;
    q.post_peak = n_post > 0 ? std::sqrt(post / n_post) / p
                             : std::numeric_limits<double>::quiet_NaN();
    q.peak = (q.simulated_peak_N - q.peak_N) / p;
    q.noise = RobustNoise(raw[c].force_N) / p;
    q.reproduced = q.rms <= limits.rms && std::abs(q.peak) <= limits.peak;
    a.adequate = a.adequate && q.reproduced;
    a.curves.push_back(q);
  }
  return a;
}

std::string Adequacy::Verdict() const {
  char line[400];
  if (adequate) {
    double worst = 0.0;
    for (const CurveAdequacy& c : curves) worst = std::max(worst, c.rms);
    std::snprintf(line, sizeof line,
                  "adequate: the fitted set reproduces every curve (RMS misfit at most %.1f %% of "
                  "the peak, limit %.0f %%; peak within %.0f %%)",
                  100 * worst, 100 * limits.rms, 100 * limits.peak);
    return line;
  }
  std::string out = "INADEQUATE: the fitted set does not reproduce";
  for (const CurveAdequacy& c : curves) {
    if (c.reproduced) continue;
    const double times_noise = c.noise > 0.0 ? c.rms / c.noise : std::numeric_limits<double>::infinity();
    std::snprintf(line, sizeof line,
                  " curve '%s' (RMS misfit %.1f %% of its %.3g N peak, %.0fx its noise; "
                  "simulated peak %+.1f %%; limits %.0f %% and %.0f %%)",
                  c.name.c_str(), 100 * c.rms, c.peak_N, times_noise, 100 * c.peak,
                  100 * limits.rms, 100 * limits.peak);
    out += line;
  }
  return out;
}

}  // namespace bpm

#include "discharge/run/steady_state.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace bpm {

MserCut MserTruncation(const std::vector<double>& x, int batch) {
  MserCut cut;
  const int k = batch > 0 ? static_cast<int>(x.size()) / batch : 0;
  if (k < 4) return cut;
  std::vector<double> b(k, 0.0);
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < batch; ++j) b[i] += x[i * batch + j];
    b[i] /= batch;
  }
  // Suffix sums give the mean and the squared deviations of b[d..k) for every d in one pass.
  double sum = 0.0, sum2 = 0.0, best = std::numeric_limits<double>::infinity();
  int best_d = 0;
  for (int d = k - 1; d >= 0; --d) {
    sum += b[d];
    sum2 += b[d] * b[d];
    const int n = k - d;
    if (n < 2) continue;
    const double dev = std::max(0.0, sum2 - sum * sum / n);
    const double se = dev / (static_cast<double>(n) * n);
    if (se <= best) {  // ties go to the smaller cut
      best = se;
      best_d = d;
    }
  }
  cut.settled = best_d <= k / 2;
  cut.start = best_d * batch;
  double m = 0.0;
  for (std::size_t i = cut.start; i < x.size(); ++i) m += x[i];
  cut.mean = m / static_cast<double>(x.size() - cut.start);
  return cut;
}

SteadyDischarge FindSteadyDischarge(const std::vector<double>& time,
                                    const std::vector<double>& flow,
                                    const std::vector<GroundLanding>& landings,
                                    const ZoneLayout& zones, double ground_speed,
                                    double speed_rpm) {
  SteadyDischarge s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.cv_percent = nan;
  const MserCut cut = MserTruncation(flow);
  if (!cut.settled) {
    s.note = flow.size() < 20 ? "too few flow samples (MSER-5 needs 4 batches of 5)"
                              : "the flow did not settle: the MSER-5 cut lies in the second half "
                                "of the run";
    return s;
  }
  if (!(cut.mean > 0.0)) {
    s.note = "no mass lands after the transient";
    return s;
  }
  const double t_end = time.back();
  s.start_time = cut.start == 0 ? 0.0 : time[cut.start - 1];
  s.mass_flow = cut.mean;
  s.mass_per_revolution = cut.mean * 60.0 / std::abs(speed_rpm);
  s.revolutions = (t_end - s.start_time) * std::abs(speed_rpm) / 60.0;
  s.reached = true;
  const double first = ground_speed * s.start_time;
  const double steps = std::max(0.0, std::ceil((first - zones.start) / zones.length - 1e-9));
  ZoneLayout steady = zones;
  steady.start = zones.start + steps * zones.length;
  s.zone_start = steady.start;
  const double laid = ground_speed * t_end - zones.length;
  if (steady.start + zones.count * zones.length > laid) {
    char why[200];
    std::snprintf(why, sizeof why,
                  "the zones (%.3f m) do not fit in the ground laid in steady state "
                  "(%.3f m to %.3f m)",
                  zones.count * zones.length, steady.start, laid);
    s.note = why;
    return s;
  }
  s.zones_laid = true;
  s.zone_masses = ZoneMasses(landings, steady);
  s.cv_percent = UniformityCvPercent(s.zone_masses);
  return s;
}

}  // namespace bpm

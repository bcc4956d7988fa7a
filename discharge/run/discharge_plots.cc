#include "discharge/run/discharge_plots.h"

#include <cstdio>
#include <string>
#include <vector>

namespace bpm {
namespace {

// The simulated time the run reached: its last sample, else its steps.
double EndTime(const DischargeSummary& s) {
  return s.samples.empty() ? static_cast<double>(s.steps) * s.dt : s.samples.back().time;
}

std::string NothingLandedNote(const DischargeSummary& s) {
  char buf[120];
  std::snprintf(buf, sizeof buf, "no granule has landed on the ground yet (t = %.3g s)",
                EndTime(s));
  return buf;
}

// Landings exist but every one lies outside the zones (a short run, or zones set off the strip).
std::string OutsideZonesNote(const DischargeSummary& s, const ZoneLayout& z) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "none of the %zu landings lies in the statistics zones (%.3g to %.3g m)",
                s.landings.size(), z.start, z.start + z.count * z.length);
  return buf;
}

bool AllZero(const std::vector<double>& v) {
  for (double x : v)
    if (x != 0.0) return false;
  return true;
}

}  // namespace

plot::Figure MassFlowFigure(const DischargeSummary& s) {
  plot::Figure f("Mass flow onto the ground", "Time (s)", "Mass flow (g/s)");
  if (s.landings.empty()) return f.SetEmptyNote(NothingLandedNote(s));
  std::vector<double> t, q;
  for (const DischargeSample& x : s.samples) {
    t.push_back(x.time);
    q.push_back(1e3 * x.mass_flow);
  }
  return f.AddLine("simulation", t, q);
}

plot::Figure ZoneMassFigure(const DischargeSummary& s, const ZoneLayout& zones) {
  plot::Figure z("Mass per statistics zone", "Zone", "Mass (g)");
  if (s.landings.empty()) return z.SetEmptyNote(NothingLandedNote(s));
  if (AllZero(s.zone_masses)) return z.SetEmptyNote(OutsideZonesNote(s, zones));
  std::vector<std::string> names;
  std::vector<double> grams;
  for (std::size_t k = 0; k < s.zone_masses.size(); ++k) {
    names.push_back(std::to_string(k + 1));
    grams.push_back(1e3 * s.zone_masses[k]);
  }
  return z.AddBars("simulation", names, grams);
}

}  // namespace bpm

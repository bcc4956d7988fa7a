// The steady state of a discharge: where the start-up transient of the landed mass flow ends, and
// what the discharger delivers after it (the mass per revolution, beside Eq. 3, and the CV over
// zones of the ground laid in steady state).
//
// The transient is cut by MSER-5 (White 1997, "An effective truncation heuristic for bias
// reduction in simulation output", Simulation 69(6) 323-334; White, Cobb & Spratt 2000, batch
// size 5): the flow samples are averaged in batches of 5 and the cut d* is the one that
// minimises the standard error of the mean of what remains, sum_{i>d} (b_i - b_bar_d)^2 /
// (k - d)^2. A cut in the second half of the series means the run never settled: no steady state.
// The mean after the cut may span less than a revolution; `revolutions` says how many it spans
// (a spiral wheel's flow varies little within one, which is what the spiral is for).
#pragma once

#include <string>
#include <vector>

#include "discharge/run/discharge_metrics.h"

namespace bpm {

struct MserCut {
  bool settled = false;  // the cut lies in the first half of the batches
  int start = 0;         // index of the first sample kept
  double mean = 0.0;     // mean of the samples kept
};

// MSER-m on the series x (m = batch). Needs at least 4 batches; fewer: settled = false.
MserCut MserTruncation(const std::vector<double>& x, int batch = 5);

struct SteadyDischarge {
  bool reached = false;
  double start_time = 0.0;           // s, end of the transient (NaN-free only when reached)
  double mass_flow = 0.0;            // kg/s, mean landed flow after it
  double mass_per_revolution = 0.0;  // kg, mass_flow x 60 / |n|
  double revolutions = 0.0;          // wheel turns after the transient
  bool zones_laid = false;           // the zones fit in the ground laid in steady state
  double zone_start = 0.0;           // m, ground coordinate of the first steady zone
  std::vector<double> zone_masses;   // kg
  double cv_percent = 0.0;           // Eq. 6-8 over those zones (NaN when not laid)
  std::string note;                  // why not reached, or why no zones
};

// From the landed mass-flow samples (flow[k] over (time[k-1], time[k]], time[-1] = 0), the
// landings on the ground and the zone layout: the transient cut by MSER-5, the steady mass per
// revolution at `speed_rpm`, and the zones' layout moved to the first zone boundary on ground
// laid after the transient (ground coordinate >= ground_speed x start_time); they must end a
// zone length short of the ground laid by the end of the run.
SteadyDischarge FindSteadyDischarge(const std::vector<double>& time,
                                    const std::vector<double>& flow,
                                    const std::vector<GroundLanding>& landings,
                                    const ZoneLayout& zones, double ground_speed,
                                    double speed_rpm);

}  // namespace bpm

// The plots of a discharge run folder (mass_flow.svg, zone_masses.svg) built from its summary.
// A short run in which nothing has landed yet gets plots that say so, with the time reached,
// instead of axes around nothing (util/svg_plot.h).
#pragma once

#include "discharge/run/discharge_metrics.h"
#include "discharge/run/discharge_run.h"
#include "util/svg_plot.h"

namespace bpm {

// Mass flow onto the ground (g/s) against time.
plot::Figure MassFlowFigure(const DischargeSummary& s);

// Landed mass (g) per statistics zone.
plot::Figure ZoneMassFigure(const DischargeSummary& s, const ZoneLayout& zones);

}  // namespace bpm

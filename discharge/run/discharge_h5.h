// What a discharge run adds to its run.h5, under /discharge (docs/output.md): the time series of
// mass_flow.csv and breakage_over_time.csv, the zones, the landings, the region of every broken
// bond, and metrics.json's numbers, each with its unit, so that one file holds the whole run.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bond_model/io/run_h5_table.h"
#include "discharge/run/discharge_run.h"

namespace bpm {

std::vector<RunH5Table> DischargeH5Tables(const DischargeOptions& o, const DischargeSummary& s);

// metrics.json mirrored under `root`: an object becomes a group, a number or boolean a scalar
// dataset, a list of numbers a column, a list of objects a group of columns; strings are left
// out, and so are the wall-clock figures (`wall_seconds`, `timing`), which differ from run to run
// and would make a resumed run's run.h5 differ from an uninterrupted one's. The unit comes from
// the key's suffix (_kg, _s, _m_per_s, ...); counts and fractions get "1"; a key whose unit is
// not known gets "unknown" (a test refuses it).
std::vector<RunH5Table> MetricsH5Tables(const nlohmann::json& metrics, const std::string& root);

// The unit of a metrics.json key (its last name) inside the object named `parent`.
std::string MetricUnit(const std::string& key, const std::string& parent);

}  // namespace bpm

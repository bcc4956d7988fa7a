#include "discharge/run/discharge_h5.h"

#include <algorithm>
#include <array>

#include "discharge/run/breakage_region.h"

namespace bpm {
namespace {

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool AllOf(const nlohmann::json& array, bool (nlohmann::json::*is)() const) {
  return std::all_of(array.begin(), array.end(), [&](const nlohmann::json& v) { return (v.*is)(); });
}

void Mirror(const nlohmann::json& j, const std::string& path, const std::string& key,
            const std::string& parent, std::vector<RunH5Table>* out) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) {
      if (key.empty() && (k == "wall_seconds" || k == "timing")) continue;
      Mirror(v, path + "/" + k, k, key, out);
    }
    return;
  }
  const std::string units = MetricUnit(key, parent);
  // An empty list of no known unit is an empty list of strings (warnings).
  if (j.is_array() && j.empty() && units == "unknown") return;
  if (j.is_boolean()) {
    out->push_back(RunH5Table::IntScalar(path, j.get<bool>() ? 1 : 0, "1"));
  } else if (j.is_number_integer()) {
    out->push_back(RunH5Table::IntScalar(path, j.get<long long>(), units));
  } else if (j.is_number()) {
    out->push_back(RunH5Table::Scalar(path, j.get<double>(), units));
  } else if (j.is_array() && !j.empty() && AllOf(j, &nlohmann::json::is_object)) {
    // A list of records: one column per field, rows in list order.
    std::vector<std::string> fields;
    for (const auto& [k, v] : j.front().items()) fields.push_back(k);
    for (const std::string& f : fields) {
      std::vector<double> column;
      for (const nlohmann::json& row : j) column.push_back(row.value(f, 0.0));
      out->push_back(RunH5Table::Column(path + "/" + f, column, MetricUnit(f, key)));
    }
  } else if (j.is_array() && AllOf(j, &nlohmann::json::is_number)) {
    if (!j.empty() && AllOf(j, &nlohmann::json::is_number_integer))
      out->push_back(RunH5Table::IntColumn(path, j.get<std::vector<long long>>(), units));
    else
      out->push_back(RunH5Table::Column(path, j.get<std::vector<double>>(), units));
  }
  // Strings (notes, warnings, the method's name) stay in metrics.json only.
}

}  // namespace

std::string MetricUnit(const std::string& key, const std::string& parent) {
  // Longest suffix first: _kg_per_s before _s, _n_m_per_rad before _rad.
  static const std::array<std::pair<const char*, const char*>, 13> kSuffixes = {{
      {"_n_m_s_per_rad", "N m s/rad"},
      {"_n_m_per_rad", "N m/rad"},
      {"_kg_m2", "kg m^2"},
      {"_kg_per_s", "kg/s"},
      {"_m_per_s", "m/s"},
      {"_seconds", "s"},
      {"_percent", "%"},
      {"_fraction", "1"},
      {"_deg", "deg"},
      {"_kg", "kg"},
      {"_nm", "N m"},
      {"_s", "s"},
      {"_m", "m"},
  }};
  for (const auto& [suffix, unit] : kSuffixes)
    if (EndsWith(key, suffix)) return unit;
  // Counts, codes and flags.
  static const std::array<const char*, 17> kDimensionless = {
      "bonds_formed", "bonds_broken", "spheres",  "fill_granules", "revolutions",
      "steps",        "reached",      "zones_laid", "compliant",   "segments",
      "cv_defined",   "dt_over_recommended", "neighbor_builds", "zones", "grooves",
      "blocks",       "frames"};
  if (std::find(kDimensionless.begin(), kDimensionless.end(), key) != kDimensionless.end())
    return "1";
  if (parent == "census" || parent == "breakage_by_region") return "1";  // sphere, bond counts
  return "unknown";
}

std::vector<RunH5Table> MetricsH5Tables(const nlohmann::json& metrics, const std::string& root) {
  std::vector<RunH5Table> out;
  Mirror(metrics, root, "", "", &out);
  return out;
}

std::vector<RunH5Table> DischargeH5Tables(const DischargeOptions& o, const DischargeSummary& s) {
  std::vector<RunH5Table> t;
  // mass_flow.csv and breakage_over_time.csv: one row per sample.
  std::vector<double> time, landed, flow, torque, freed;
  std::vector<long long> broken;
  for (const DischargeSample& x : s.samples) {
    time.push_back(x.time);
    landed.push_back(x.landed_mass);
    flow.push_back(x.mass_flow);
    torque.push_back(x.wheel_torque);
    broken.push_back(x.broken_bonds);
    freed.push_back(x.freed_mass_fraction);
  }
  t.push_back(RunH5Table::Column("/discharge/samples/time", time, "s"));
  t.push_back(RunH5Table::Column("/discharge/samples/landed_mass", landed, "kg"));
  t.push_back(RunH5Table::Column("/discharge/samples/mass_flow", flow, "kg/s"));
  t.push_back(RunH5Table::Column("/discharge/samples/wheel_torque", torque, "N m"));
  t.push_back(RunH5Table::IntColumn("/discharge/samples/broken_bonds", broken, "1"));
  t.push_back(RunH5Table::Column("/discharge/samples/freed_mass_fraction", freed, "1"));
  // zone_masses.csv.
  std::vector<double> start, end;
  for (std::size_t k = 0; k < s.zone_masses.size(); ++k) {
    start.push_back(o.zones.start + static_cast<double>(k) * o.zones.length);
    end.push_back(start.back() + o.zones.length);
  }
  t.push_back(RunH5Table::Column("/discharge/zones/start", start, "m"));
  t.push_back(RunH5Table::Column("/discharge/zones/end", end, "m"));
  t.push_back(RunH5Table::Column("/discharge/zones/mass", s.zone_masses, "kg"));
  // landings.csv.
  std::vector<double> lt, coordinate, mass;
  for (const GroundLanding& g : s.landings) {
    lt.push_back(g.time);
    coordinate.push_back(g.coordinate);
    mass.push_back(g.mass);
  }
  t.push_back(RunH5Table::Column("/discharge/landings/time", lt, "s"));
  t.push_back(RunH5Table::Column("/discharge/landings/ground_coordinate", coordinate, "m"));
  t.push_back(RunH5Table::Column("/discharge/landings/mass", mass, "kg"));
  // broken_bonds.csv's region column: one row per row of /breakage.
  std::vector<long long> region;
  for (BreakageRegion r : s.breakage_regions) region.push_back(static_cast<long long>(r));
  RunH5Table regions = RunH5Table::IntColumn("/discharge/breakage_region", region, "1");
  for (BreakageRegion r : AllBreakageRegions())
    regions.meaning += (regions.meaning.empty() ? "" : ", ") +
                       std::to_string(static_cast<int>(r)) + " = " + RegionName(r);
  t.push_back(std::move(regions));
  for (RunH5Table& m : MetricsH5Tables(s.ToJson(), "/discharge/metrics")) t.push_back(std::move(m));
  return t;
}

}  // namespace bpm

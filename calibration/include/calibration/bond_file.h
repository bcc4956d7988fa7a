// Bond-parameter files: the `[bonds]` table that `compress`, `calibrate` (calibrated.toml) and
// `discharge` exchange. Keys and units as in scene files (docs/scene.md):
//   normal_stiffness_per_area (N/m^3), shear_stiffness_per_area (N/m^3),
//   critical_normal_stress (Pa), critical_shear_stress (Pa), disk_radius (m) | disk_scale (-)
// Other top-level tables (e.g. [calibration] metadata) are allowed and ignored.
#pragma once

#include <string>

#include "bond_model/bond_law.h"
#include "bond_model/bond_table.h"  // ReadBondFile

namespace bpm {

// Writes [bonds] plus an optional preformatted TOML tail (other tables), atomically.
void WriteBondFile(const std::string& path, const BondParameters& b, const std::string& header_comment,
                   const std::string& extra_toml = "");
std::string BondTable(const BondParameters& b);  // the [bonds] table as TOML text

}  // namespace bpm

// The `[bonds]` table: one reader for scene files, bond-parameter files (calibrated.toml,
// experiments_data/table1_bond_parameters.toml) and discharge runs. Keys and units in
// docs/scene.md; every value is checked where it enters, unknown keys are errors.
#pragma once

#include <string>

#include <toml++/toml.h>

#include "bond_model/bond_law.h"

namespace bpm {

BondParameters ReadBondTable(const toml::table& t, const std::string& file);
// A TOML file with a [bonds] table; other top-level tables (e.g. [calibration]) are ignored.
BondParameters ReadBondFile(const std::string& path);

}  // namespace bpm

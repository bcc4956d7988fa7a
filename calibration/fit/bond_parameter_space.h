// The five bond parameters as a fit sees them: names, SI values, bounds, and the log-scaling
// theta = ln(p / p_ref) that makes a factor-of-2 error the same size for every parameter.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "bond_model/laws/bond_law.h"

namespace bpm {

enum class BondParam {
  kNormalStiffness = 0,  // N/m^3, normal_stiffness_per_area
  kShearStiffness = 1,   // N/m^3, shear_stiffness_per_area
  kCriticalNormal = 2,   // Pa, critical_normal_stress
  kCriticalShear = 3,    // Pa, critical_shear_stress
  kDiskRadius = 4,       // m, disk_radius
};
inline constexpr int kBondParamCount = 5;
inline constexpr std::array<BondParam, kBondParamCount> kAllBondParams = {
    BondParam::kNormalStiffness, BondParam::kShearStiffness, BondParam::kCriticalNormal,
    BondParam::kCriticalShear, BondParam::kDiskRadius};

const char* Name(BondParam p);   // the TOML key, e.g. "normal_stiffness_per_area"
const char* Unit(BondParam p);   // "N/m^3", "Pa" or "m"
const char* ShortName(BondParam p);  // the --fit alias: "sn", "st", "sigma", "tau", "rb"
std::optional<BondParam> ParseBondParam(const std::string& s);  // s: key or short alias
double Get(const BondParameters& b, BondParam p);
void Set(BondParameters* b, BondParam p, double value);

struct ParamBounds {
  double lower, upper;  // SI
};
// Default search box: a factor of 10 either side of Table 1 (the disk radius 0.5 mm .. 5 mm).
ParamBounds DefaultBounds(BondParam p);

}  // namespace bpm

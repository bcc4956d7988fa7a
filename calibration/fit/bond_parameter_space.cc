#include "calibration/fit/bond_parameter_space.h"

#include "util/error.h"

namespace bpm {

const char* Name(BondParam p) {
  switch (p) {
    case BondParam::kNormalStiffness: return "normal_stiffness_per_area";
    case BondParam::kShearStiffness: return "shear_stiffness_per_area";
    case BondParam::kCriticalNormal: return "critical_normal_stress";
    case BondParam::kCriticalShear: return "critical_shear_stress";
    case BondParam::kDiskRadius: return "disk_radius";
  }
  return "?";
}

const char* Unit(BondParam p) {
  switch (p) {
    case BondParam::kNormalStiffness:
    case BondParam::kShearStiffness: return "N/m^3";
    case BondParam::kCriticalNormal:
    case BondParam::kCriticalShear: return "Pa";
    case BondParam::kDiskRadius: return "m";
  }
  return "?";
}

const char* ShortName(BondParam p) {
  switch (p) {
    case BondParam::kNormalStiffness: return "sn";
    case BondParam::kShearStiffness: return "st";
    case BondParam::kCriticalNormal: return "sigma";
    case BondParam::kCriticalShear: return "tau";
    default: return "rb";
  }
}

std::optional<BondParam> ParseBondParam(const std::string& s) {
  for (BondParam p : kAllBondParams)
    if (s == Name(p)) return p;
  if (s == "sn" || s == "Sn" || s == "normal_stiffness") return BondParam::kNormalStiffness;
  if (s == "st" || s == "St" || s == "shear_stiffness") return BondParam::kShearStiffness;
  if (s == "sigma" || s == "sigma_c" || s == "normal_strength") return BondParam::kCriticalNormal;
  if (s == "tau" || s == "tau_c" || s == "shear_strength") return BondParam::kCriticalShear;
  if (s == "rb" || s == "R_B" || s == "radius") return BondParam::kDiskRadius;
  return std::nullopt;
}

double Get(const BondParameters& b, BondParam p) {
  switch (p) {
    case BondParam::kNormalStiffness: return b.normal_stiffness_per_area;
    case BondParam::kShearStiffness: return b.shear_stiffness_per_area;
    case BondParam::kCriticalNormal: return b.critical_normal_stress;
    case BondParam::kCriticalShear: return b.critical_shear_stress;
    case BondParam::kDiskRadius: return b.disk_radius;
  }
  return 0.0;
}

void Set(BondParameters* b, BondParam p, double v) {
  switch (p) {
    case BondParam::kNormalStiffness: b->normal_stiffness_per_area = v; break;
    case BondParam::kShearStiffness: b->shear_stiffness_per_area = v; break;
    case BondParam::kCriticalNormal: b->critical_normal_stress = v; break;
    case BondParam::kCriticalShear: b->critical_shear_stress = v; break;
    case BondParam::kDiskRadius:
      b->disk_radius = v;
      b->disk_scale = 0.0;
      break;
  }
}

ParamBounds DefaultBounds(BondParam p) {
  switch (p) {
    case BondParam::kNormalStiffness: return {3e8, 3e10};
    case BondParam::kShearStiffness: return {2e7, 2e9};
    case BondParam::kCriticalNormal: return {1e4, 1e6};
    case BondParam::kCriticalShear: return {8e3, 8e5};
    case BondParam::kDiskRadius: return {0.5e-3, 5e-3};
  }
  return {0, 0};
}

}  // namespace bpm

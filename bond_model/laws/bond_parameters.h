// The parameters of the parallel bond (docs/physics.md §3) and their one field table: every
// reader, writer, check and run key iterates kBondFields instead of naming the fields again, so
// a new parameter is one struct member and one row.
#pragma once

#include <array>
#include <string>

namespace bpm {

struct BondParameters {
  double normal_stiffness_per_area = 3e9;  // N/m^3  (Table 1)
  double shear_stiffness_per_area = 2e8;   // N/m^3  (Table 1)
  double critical_normal_stress = 1e5;     // Pa     (Table 1)
  double critical_shear_stress = 8e4;      // Pa     (Table 1)
  double disk_radius = 2.5e-3;             // m      (Table 1); used when disk_scale <= 0
  double disk_scale = 0.0;                 // -, if > 0: R_B = disk_scale * min(R_i, R_j) (EDEM)
  double contact_radius_scale = 1.0;       // -, contact radius / physical radius for bond finding
  double contact_radius = 0.0;             // m, absolute contact radius if > 0 (overrides scale)
  double creation_time = 0.0;              // s, simulated time at which bonds form
  bool breakable = true;                   // false: bonds never break (elastic tests)

  double DiskRadius(double r_i, double r_j) const;
};

// A bond disk radius within [kDiskRadiusSlip^-1, kDiskRadiusSlip] x the smaller sphere radius is
// plausible; outside it a unit slip is likely (mm written as m, or m as mm: a factor of 1000).
// EDEM's bonded disks are 0.5-3 x the particle radius; the paper's is 2.27 x.
inline constexpr double kDiskRadiusSlip = 20.0;
// Empty when plausible; otherwise the message of an input error naming the likely slip.
std::string DiskRadiusSlip(double disk_radius, double r_i, double r_j);

// How a [bonds] table gives a field.
enum class BondFieldPresence {
  kRequired,    // must be given
  kOptional,    // may be left out: the struct's default
  kDiskRadius,  // exactly one of the fields so marked (disk_radius, disk_scale) must be given
};

// The smallest value a field accepts.
enum class BondFieldBound { kPositive, kNonNegative, kAtLeastOne };

struct BondField {
  const char* key;                  // the key in [bonds] tables (scene, bond-parameter files)
  double BondParameters::*member;   // the member it sets
  const char* unit;                 // SI unit as written in files and messages ("-": none)
  BondFieldPresence presence;
  BondFieldBound bound;             // checked only when given (kDiskRadius) or always
};

inline constexpr std::array<BondField, 9> kBondFields = {{
    {"normal_stiffness_per_area", &BondParameters::normal_stiffness_per_area, "N/m^3",
     BondFieldPresence::kRequired, BondFieldBound::kPositive},
    {"shear_stiffness_per_area", &BondParameters::shear_stiffness_per_area, "N/m^3",
     BondFieldPresence::kRequired, BondFieldBound::kPositive},
    {"critical_normal_stress", &BondParameters::critical_normal_stress, "Pa",
     BondFieldPresence::kRequired, BondFieldBound::kPositive},
    {"critical_shear_stress", &BondParameters::critical_shear_stress, "Pa",
     BondFieldPresence::kRequired, BondFieldBound::kPositive},
    {"disk_radius", &BondParameters::disk_radius, "m", BondFieldPresence::kDiskRadius,
     BondFieldBound::kPositive},
    {"disk_scale", &BondParameters::disk_scale, "-", BondFieldPresence::kDiskRadius,
     BondFieldBound::kPositive},
    {"contact_radius", &BondParameters::contact_radius, "m", BondFieldPresence::kOptional,
     BondFieldBound::kNonNegative},
    {"contact_radius_scale", &BondParameters::contact_radius_scale, "-",
     BondFieldPresence::kOptional, BondFieldBound::kAtLeastOne},
    {"creation_time", &BondParameters::creation_time, "s", BondFieldPresence::kOptional,
     BondFieldBound::kNonNegative},
}};
// The one field that is not a number.
inline constexpr const char* kBondBreakableKey = "breakable";

// True when v satisfies the bound.
constexpr bool WithinBound(BondFieldBound bound, double v) {
  switch (bound) {
    case BondFieldBound::kPositive:
      return v > 0.0;
    case BondFieldBound::kNonNegative:
      return v >= 0.0;
    case BondFieldBound::kAtLeastOne:
      return v >= 1.0;
  }
  return false;
}
// "> 0", ">= 0", ">= 1", for messages.
constexpr const char* BoundText(BondFieldBound bound) {
  switch (bound) {
    case BondFieldBound::kPositive:
      return "> 0";
    case BondFieldBound::kNonNegative:
      return ">= 0";
    case BondFieldBound::kAtLeastOne:
      return ">= 1";
  }
  return "?";
}

// Checks what a [bonds] table's reader checks, on parameters made in code. False and *error set
// ("bonds.<key> must be > 0 <unit>") on the first violation.
bool BondParametersValid(const BondParameters& b, std::string* error);

}  // namespace bpm

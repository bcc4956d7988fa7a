#include "bond_model/laws/bond_parameters.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace bpm {
namespace {

std::string UnitSuffix(const BondField& f) {
  return std::string(f.unit) == "-" ? "" : std::string(" ") + f.unit;
}

}  // namespace

double BondParameters::DiskRadius(double r_i, double r_j) const {
  return disk_scale > 0.0 ? disk_scale * std::min(r_i, r_j) : disk_radius;
}

std::string DiskRadiusSlip(double disk_radius, double r_i, double r_j) {
  const double r = std::min(r_i, r_j);
  const double ratio = disk_radius / r;
  if (ratio <= kDiskRadiusSlip && ratio >= 1.0 / kDiskRadiusSlip) return "";
  char m[300];
  std::snprintf(m, sizeof m,
                "bonds.disk_radius = %g m is %.3g x the sphere radius %g m (plausible: %g to %g "
                "x); the file's lengths are in metres: was %s meant?",
                disk_radius, ratio, r, 1.0 / kDiskRadiusSlip, kDiskRadiusSlip,
                ratio > 1.0 ? (std::to_string(disk_radius * 1e-3) + " m (mm written as m)").c_str()
                            : (std::to_string(disk_radius * 1e3) + " m (m written as mm)").c_str());
  return m;
}

bool BondParametersValid(const BondParameters& b, std::string* error) {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(b.disk_radius > 0.0) && !(b.disk_scale > 0.0))
    return fail("bonds: disk_radius (m) or disk_scale must be > 0");
  for (const BondField& f : kBondFields) {
    if (f.presence == BondFieldPresence::kDiskRadius) continue;  // one of them, checked above
    // An absolute contact radius overrides the scale, which then goes unchecked (as in files
    // written before the scale existed).
    if (f.member == &BondParameters::contact_radius_scale && b.contact_radius > 0.0) continue;
    if (!WithinBound(f.bound, b.*f.member))
      return fail(std::string("bonds.") + f.key + " must be " + BoundText(f.bound) +
                  UnitSuffix(f));
  }
  return true;
}

}  // namespace bpm

#include "bond_model/bond_law.h"

#include <algorithm>
#include <cmath>

#include "bond_law_inline.h"

namespace bpm {

double BondParameters::DiskRadius(double r_i, double r_j) const {
  return disk_scale > 0.0 ? disk_scale * std::min(r_i, r_j) : disk_radius;
}

BondSection::BondSection(double r_b)
    : radius(r_b),
      area(M_PI * r_b * r_b),
      polar_moment(M_PI * r_b * r_b * r_b * r_b / 2.0),
      moment_of_inertia(M_PI * r_b * r_b * r_b * r_b / 4.0) {}

using bond_detail::Rodrigues;

Vec3 RotateAbout(const Vec3& v, const Vec3& n, double angle) {
  return Rodrigues::About(n, angle)(v);
}

Vec3 RotateFromTo(const Vec3& v, const Vec3& a, const Vec3& b) {
  return Rodrigues::FromTo(a, b)(v);
}

BondOutput UpdateBond(const BondParameters& p, const BondInput& in, BondState* b) {
  BondOutput out;
  if (b->broken) return out;
  UpdateBondInline(p, BondSection(b->disk_radius), in.x_i, in.x_j, in.v_i, in.v_j, in.w_i, in.w_j,
                   in.r_i, in.r_j, in.dt, b, /*stress=*/true, &out);
  return out;
}

}  // namespace bpm

#include "bond_model/bond_law.h"

#include <algorithm>
#include <cmath>

namespace bpm {

double BondParameters::DiskRadius(double r_i, double r_j) const {
  return disk_scale > 0.0 ? disk_scale * std::min(r_i, r_j) : disk_radius;
}

BondSection::BondSection(double r_b)
    : radius(r_b),
      area(M_PI * r_b * r_b),
      polar_moment(M_PI * r_b * r_b * r_b * r_b / 2.0),
      moment_of_inertia(M_PI * r_b * r_b * r_b * r_b / 4.0) {}

namespace {

// One Rodrigues rotation v -> v c + axis x v s + axis (axis . v)(1 - c), set up once and applied
// to several vectors (the bond's shear force and bending moment turn together).
struct Rodrigues {
  bool identity = true;
  Vec3 axis = Vec3::Zero();
  double c = 1.0, s = 0.0;

  static Rodrigues About(const Vec3& n, double angle) {
    Rodrigues r;
    if (angle == 0.0) return r;
    r.identity = false;
    r.axis = n;
    r.c = std::cos(angle);
    r.s = std::sin(angle);
    return r;
  }
  static Rodrigues FromTo(const Vec3& a, const Vec3& b) {
    Rodrigues r;
    const Vec3 k = a.cross(b);
    const double s = k.norm();    // sin of the angle
    if (s < 1e-300) return r;     // same direction (antiparallel cannot happen in one step)
    r.identity = false;
    r.c = a.dot(b);               // cos of the angle
    r.s = s;
    r.axis = k / s;
    return r;
  }
  Vec3 operator()(const Vec3& v) const {
    if (identity) return v;
    return v * c + axis.cross(v) * s + axis * (axis.dot(v)) * (1.0 - c);
  }
};

}  // namespace

Vec3 RotateAbout(const Vec3& v, const Vec3& n, double angle) {
  return Rodrigues::About(n, angle)(v);
}

Vec3 RotateFromTo(const Vec3& v, const Vec3& a, const Vec3& b) {
  return Rodrigues::FromTo(a, b)(v);
}

BondOutput UpdateBond(const BondParameters& p, const BondInput& in, BondState* b) {
  BondOutput out;
  if (b->broken) return out;
  const BondSection sec(b->disk_radius);
  const Vec3 d = in.x_j - in.x_i;
  const double len = d.norm();
  const Vec3 n = d / len;

  // Contact point: the middle of the gap (or overlap) between the two surfaces.
  const Vec3 xc = in.x_i + n * (in.r_i + 0.5 * (len - in.r_i - in.r_j));
  out.contact_point = xc;
  const Vec3 v_rel = (in.v_j + in.w_j.cross(xc - in.x_j)) - (in.v_i + in.w_i.cross(xc - in.x_i));
  // Normal: the change of the centre distance itself. Projecting the relative velocity on the
  // end-of-step axis would count every turn of the pair as a stretch of dt |v_t|^2 / (2L).
  if (b->length <= 0.0) b->length = len;  // a bond set up by hand: stress-free now
  const double stretch = len - b->length;
  const Vec3 vt = v_rel - v_rel.dot(n) * n;
  const Vec3 w_rel = in.w_j - in.w_i;
  const double wn = w_rel.dot(n);
  const Vec3 wt = w_rel - wn * n;

  // Turn the stored tangential vectors with the bond: tilt of the axis, then the mean spin about
  // it, so that a rigidly rotating pair builds no stress (physics.md §3).
  const double spin = 0.5 * (in.w_i + in.w_j).dot(n) * in.dt;
  const Rodrigues tilt = Rodrigues::FromTo(b->axis, n), turn = Rodrigues::About(n, spin);
  b->shear_force = turn(tilt(b->shear_force));
  b->bending_moment = turn(tilt(b->bending_moment));
  b->shear_force -= b->shear_force.dot(n) * n;
  b->bending_moment -= b->bending_moment.dot(n) * n;
  b->axis = n;

  // Increments (EDEM Bonding V2): dF_n = -v_n S_n A dt (as -S_n A dL), dF_t = -v_t S_t A dt,
  // dM_n = -w_n S_t J dt, dM_t = -w_t S_n (J/2) dt.
  const double sn = p.normal_stiffness_per_area, st = p.shear_stiffness_per_area;
  b->normal_force -= stretch * sn * sec.area;
  b->length = len;
  b->shear_force -= vt * (st * sec.area * in.dt);
  b->twist_moment -= wn * st * sec.polar_moment * in.dt;
  b->bending_moment -= wt * (sn * sec.moment_of_inertia * in.dt);

  out.force_on_j = b->normal_force * n + b->shear_force;
  const Vec3 moment_on_j = b->twist_moment * n + b->bending_moment;
  out.torque_on_j = moment_on_j + (xc - in.x_j).cross(out.force_on_j);
  out.torque_on_i = -moment_on_j + (xc - in.x_i).cross(-out.force_on_j);

  // Breakage (EDEM): sigma_c < -F_n/A + |M_t| R_B / I, or tau_c < |F_t|/A + |M_n| R_B / J.
  out.sigma = -b->normal_force / sec.area + b->bending_moment.norm() * sec.radius /
                                                sec.moment_of_inertia;
  out.tau = b->shear_force.norm() / sec.area + std::abs(b->twist_moment) * sec.radius /
                                                   sec.polar_moment;
  if (p.breakable) {
    if (out.sigma > p.critical_normal_stress) {
      out.failure = BondFailure::kTensionBending;
    } else if (out.tau > p.critical_shear_stress) {
      out.failure = BondFailure::kShearTwist;
    }
    if (out.failure != BondFailure::kNone) b->broken = true;
  }
  return out;
}

}  // namespace bpm

// Rigid walls: infinite planes and triangle meshes, each with a prescribed motion (constant
// translation velocity, rotation about an axis at a given speed) and, for planes, a surface
// velocity (a conveyor belt that moves tangentially without moving the plane). A mesh may instead
// hang on a hinge and turn under the load of the particles (a compliant brush segment).
#pragma once

#include <memory>
#include <numbers>
#include <string>

#include "bond_model/geometry/mesh.h"
#include "util/vec.h"

namespace bpm {

struct WallMotion {
  Vec3 velocity = Vec3::Zero();       // m/s, translation of the whole wall
  Vec3 rotation_axis = Vec3::UnitX(); // unit axis (normalised on use)
  Vec3 rotation_point = Vec3::Zero(); // m, a point on the axis at t = 0
  double angular_speed = 0.0;         // rad/s, right-handed about rotation_axis (rpm*2pi/60)
  double start_time = 0.0;            // s, the motion starts here (walls rest before)
};

// A hinge: the wall turns about motion.rotation_axis through motion.rotation_point, driven by the
// particles' torque about that axis and held by a torsional spring and a viscous damper,
//   I theta'' = tau - k theta - c theta',   |theta| <= max_angle (an inelastic stop),
// integrated with the particles' velocity Verlet. A hinged wall has no prescribed motion.
struct WallHinge {
  double inertia = 0.0;    // kg m^2 about the axis; 0: no hinge
  double stiffness = 0.0;  // N m/rad
  double damping = 0.0;    // N m s/rad
  double max_angle = 0.0;  // rad, either way from the rest pose
  bool enabled() const { return inertia > 0.0; }
};

// theta'' of a hinge under the particles' torque tau (N m) about its axis.
inline double HingeAcceleration(const WallHinge& h, double tau, double angle, double rate) {
  return (tau - h.stiffness * angle - h.damping * rate) / h.inertia;
}

enum class WallType { kPlane, kMesh };

struct Wall {
  std::string name;
  WallType type = WallType::kPlane;
  int material = 0;                      // index in the MaterialTable
  WallMotion motion;
  // Plane: a point and the unit normal pointing into the domain (towards the particles).
  Vec3 point = Vec3::Zero();             // m
  Vec3 normal = Vec3::UnitZ();
  Vec3 surface_velocity = Vec3::Zero();  // m/s, tangential conveyor velocity of a plane
  // Mesh: the reference geometry at t = 0, in metres.
  std::shared_ptr<const TriMesh> mesh;
  // Mesh: the mesh is a convex solid (a faceted cylinder, a probe, a rounded blade). A sphere
  // outside a convex solid touches it at one point, its closest: only that hit counts, and its
  // contact history carries over as it slides from facet to facet. Without the flag each facet
  // within reach that shares no edge or vertex with the closest one is a contact of its own
  // (right for concave corners), which on a finely faceted convex surface counts a sphere lying
  // on an edge between facets two or three times (tests/bond_model/test_wall_mesh_contact.cc).
  bool convex = false;
  // Mesh: facets meeting at less than this angle stand for one smooth surface (a cylinder or an
  // arc cut into facets): two hits of one sphere whose contact normals are closer than it are one
  // contact. Separate contacts of one sphere press it at distinct spots, their normals far apart
  // (90 deg in a right-angle corner, 45 deg and more at the wheel's groove corners), while the
  // facets of a curve differ by a few degrees and a sphere pressed into a concave arc a few times
  // its radius meets facets up to some 20 deg around its closest point. Counted apart, those
  // facets add up to two contacts' force more (tests/discharge/test_wheel_contact.cc). Facets
  // beside a convex edge need no angle: they lie behind the tangent plane of the closest hit and
  // are always dropped. 0 turns the angle rule off.
  double smooth_angle = 30.0 * std::numbers::pi / 180.0;  // rad
  // A hinged mesh's state: the angle from its rest pose (right-handed about the axis) and its
  // rate. The engine advances them; they are part of a checkpoint.
  WallHinge hinge;
  double hinge_angle = 0.0;  // rad
  double hinge_rate = 0.0;   // rad/s

  // Rigid transform of the wall at time t: x(t) = R (x0 - p) + p + v (t - t0).
  Mat3 Rotation(double t) const;
  Vec3 Translation(double t) const;           // the offset added after rotation
  Vec3 ToWorld(const Vec3& x0, double t) const;
  Vec3 ToBody(const Vec3& x, double t) const;  // inverse of ToWorld
  // Velocity of the wall material at world point x at time t (plus surface velocity for planes).
  Vec3 VelocityAt(const Vec3& x, double t) const;
  Vec3 AngularVelocity(double t) const;
  Vec3 PlanePoint(double t) const { return ToWorld(point, t); }
  Vec3 PlaneNormal(double t) const { return Rotation(t) * normal; }
};

}  // namespace bpm

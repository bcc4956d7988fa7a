// Test support for sphere-wall contacts: the paper's urea granule (material 0) against a PLA wall
// (material 1), the Hertz force of one such contact, and the force a wall takes from a granule
// resting on it (one tiny step, gravity off).
#pragma once

#include <memory>
#include <utility>

#include "bond_model/geometry/mesh.h"
#include "bond_model/geometry/wall.h"
#include "bond_model/laws/contact_law.h"
#include "bond_model/laws/material.h"
#include "bond_model/step/simulation.h"

namespace bpm::testing {

constexpr double kGranuleRadius = 1.1005e-3;                       // m, the paper's granule
constexpr double kUreaDensity = 1320.0;                            // kg/m^3
constexpr double kUreaModulus = 8.55e7, kUreaPoisson = 0.25;       // Pa, -
constexpr double kPlaModulus = 1.3e9, kPlaPoisson = 0.43;          // Pa, - (a printed wheel's PLA)

// Urea (0) and PLA (1); both pairs (urea-urea, urea-PLA) with restitution `e`, static friction
// `mu` and rolling friction `mu_r` of model `rolling`.
inline MaterialTable GranuleAndPlaMaterials(double e, double mu, double mu_r = 0.0,
                                            RollingModel rolling = RollingModel::kNone) {
  MaterialTable t;
  t.AddMaterial({"urea", kUreaDensity, kUreaModulus, kUreaPoisson});
  t.AddMaterial({"pla", 1240.0, kPlaModulus, kPlaPoisson});
  Interaction in;
  in.material_a = "urea";
  in.material_b = "urea";
  in.restitution = e;
  in.static_friction = mu;
  in.rolling_friction = mu_r;
  in.rolling_model = rolling;
  t.SetInteraction(in);
  in.material_b = "pla";
  t.SetInteraction(in);
  return t;
}

// N, the Hertz normal force of a granule on a PLA wall at `overlap` (m).
inline double GranuleWallHertz(double overlap) {
  const double e_star = 1.0 / ((1 - kUreaPoisson * kUreaPoisson) / kUreaModulus +
                               (1 - kPlaPoisson * kPlaPoisson) / kPlaModulus);
  return HertzNormalForce(e_star, kGranuleRadius, overlap);
}

// A PLA mesh wall of `mesh`, the default smooth angle.
inline Wall PlaMeshWall(std::shared_ptr<const TriMesh> mesh) {
  Wall w;
  w.type = WallType::kMesh;
  w.material = 1;
  w.mesh = std::move(mesh);
  return w;
}

// N, the force on `wall` after one (tiny) step of a granule at rest at `centre`, gravity off
// (restitution and friction 0.5: nothing moves in that step, so only the normal force acts).
inline Vec3 StaticWallForce(const Wall& wall, const Vec3& centre) {
  SimulationOptions o;
  o.dt = 1e-12;
  o.gravity = Vec3::Zero();
  Simulation sim(GranuleAndPlaMaterials(0.5, 0.5), o);
  ParticleSpec p;
  p.radius = kGranuleRadius;
  p.position = centre;
  sim.AddParticle(p);
  sim.AddWall(wall);
  sim.Step();
  return sim.wall_loads()[0].force;
}

}  // namespace bpm::testing

// Sphere-wall contacts: triangle meshes (one contact on a flat surface whatever edge or vertex the
// sphere sits on, two in a concave corner), a rotating mesh (a turntable) and a plane conveyor
// belt, against rigid-body closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "bond_model/laws/contact_law.h"
#include "bond_model/step/simulation.h"
#include "../support/granule_wall.h"

namespace bpm {
namespace {

using testing::GranuleAndPlaMaterials;
using testing::GranuleWallHertz;
using testing::PlaMeshWall;
using testing::StaticWallForce;
constexpr double kR = testing::kGranuleRadius;  // m

// The square [-a, a]^2 at z = 0, two triangles sharing the diagonal (-a,-a)-(a,a).
std::shared_ptr<TriMesh> Square(double a) {
  auto m = std::make_shared<TriMesh>();
  m->vertices = {{-a, -a, 0}, {a, -a, 0}, {a, a, 0}, {-a, a, 0}};
  m->triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

// A regular fan of n triangles around the vertex (0,0,0), radius a, at z = 0 (a meshed disk).
std::shared_ptr<TriMesh> Fan(double a, int n) {
  auto m = std::make_shared<TriMesh>();
  m->vertices.emplace_back(Vec3::Zero());
  for (int k = 0; k < n; ++k)
    m->vertices.emplace_back(a * std::cos(2 * M_PI * k / n), a * std::sin(2 * M_PI * k / n), 0);
  for (int k = 0; k < n; ++k) m->triangles.push_back({0, 1 + k, 1 + (k + 1) % n});
  return m;
}

constexpr double kDelta = 1e-6;  // m, overlap of the resting sphere

void ExpectOnePlaneContact(const Wall& mesh, const Vec3& xy, const char* where) {
  const Vec3 centre = xy + Vec3(0, 0, kR - kDelta);
  Wall plane_wall;  // z = 0, normal +z
  plane_wall.material = 1;
  const Vec3 plane = StaticWallForce(plane_wall, centre);
  const Vec3 f = StaticWallForce(mesh, centre);
  EXPECT_NEAR(plane.z(), -GranuleWallHertz(kDelta), 1e-6 * GranuleWallHertz(kDelta));
  EXPECT_NEAR((f - plane).norm(), 0.0, 1e-9 * plane.norm())
      << where << ": mesh force " << f.transpose() << " vs plane " << plane.transpose() << " ("
      << f.norm() / plane.norm() << " contacts)";
}

TEST(MeshContact, SphereOnTwoTriangleSquareGetsOneContactOnFaceDiagonalAndSharedVertex) {
  const double a = 5e-3;
  const Wall square = PlaMeshWall(Square(a));
  ExpectOnePlaneContact(square, Vec3(0.3 * a, -0.4 * a, 0), "face interior");
  ExpectOnePlaneContact(square, Vec3(0.2 * a, 0.2 * a, 0), "on the shared diagonal edge");
  ExpectOnePlaneContact(square, Vec3(0.2 * a + 1e-6, 0.2 * a, 0), "1 um off the diagonal");
  // The shared vertex (a, a): the sphere centred above it, and just inside each triangle.
  ExpectOnePlaneContact(square, Vec3(a, a, 0), "above the shared vertex");
  ExpectOnePlaneContact(square, Vec3(a - 2e-6, a - 1e-6, 0), "near the vertex, triangle 0");
  ExpectOnePlaneContact(square, Vec3(a - 1e-6, a - 2e-6, 0), "near the vertex, triangle 1");
}

TEST(MeshContact, SphereAboveTheCentreVertexOfATriangleFanGetsOneContact) {
  ExpectOnePlaneContact(PlaMeshWall(Fan(5e-3, 8)), Vec3::Zero(), "fan centre vertex");
}

TEST(MeshContact, SphereNearTheCentreVertexOfATriangleFanGetsOneContact) {
  // Inside triangle 0 of an 8-triangle fan, 0.2 contact-patch radii from the centre vertex.
  // Triangles 2 and 6 share only the centre vertex with triangle 0, yet their closest points to
  // the sphere lie on the interior of an edge (not at the vertex): such edge hits must not count
  // as extra contacts on a flat surface.
  const double patch = std::sqrt(2 * kR * kDelta);
  const double d = 0.2 * patch, phi = M_PI / 8;
  ExpectOnePlaneContact(PlaMeshWall(Fan(5e-3, 8)), Vec3(d * std::cos(phi), d * std::sin(phi), 0),
                        "near the fan centre vertex");
}

TEST(MeshContact, SphereInAConcaveRightAngleCornerGetsTwoContacts) {
  // Floor z = 0 (x in [0, 2a]) and a wall x = 0 (z in [0, 2a]), y in [-a, a], two triangles
  // each; normals (counter-clockwise) point into the region x > 0, z > 0.
  const double a = 5e-3;
  auto m = std::make_shared<TriMesh>();
  m->vertices = {{0, -a, 0}, {2 * a, -a, 0}, {2 * a, a, 0}, {0, a, 0},  // floor
                 {0, -a, 2 * a}, {0, a, 2 * a}};                          // wall top edge
  m->triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 5}, {0, 5, 4}};
  const Vec3 centre(kR - kDelta, 0.1 * a, kR - kDelta);
  const Vec3 f = StaticWallForce(PlaMeshWall(m), centre);
  const double fh = GranuleWallHertz(kDelta);
  EXPECT_NEAR(f.x(), -fh, 1e-6 * fh);  // the sphere pushes the wall towards -x ...
  EXPECT_NEAR(f.z(), -fh, 1e-6 * fh);  // ... and the floor towards -z
  EXPECT_NEAR(f.y(), 0.0, 1e-9 * fh);
}

TEST(MeshContact, SphereInAWideConcaveCornerGetsTwoContactsBeyondTheSmoothAngle) {
  // A floor z = 0 (x < 0) and a ramp rising at 45 deg (x > 0): a crease, not a facet of a curve
  // (Wall::smooth_angle is 30 deg), so a sphere in it is pressed by both.
  const double a = 5e-3, c = std::sqrt(0.5);
  auto m = std::make_shared<TriMesh>();
  m->vertices = {{-2 * a, -a, 0}, {0, -a, 0}, {0, a, 0}, {-2 * a, a, 0},  // floor
                 {2 * a * c, -a, 2 * a * c}, {2 * a * c, a, 2 * a * c}};  // ramp top edge
  m->triangles = {{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}};
  // The centre at the distance kR - kDelta from both planes, above the floor and the ramp faces.
  const double d = kR - kDelta;
  const Vec3 centre(-d * std::tan(M_PI / 8), 0.1 * a, d);
  const Vec3 f = StaticWallForce(PlaMeshWall(m), centre);
  const double fh = GranuleWallHertz(kDelta);
  // floor: fh along -z; ramp (inward normal (-c, 0, c)): fh along (c, 0, -c)
  EXPECT_NEAR(f.x(), fh * c, 1e-6 * fh);
  EXPECT_NEAR(f.z(), -fh * (1 + c), 1e-6 * fh);
  Wall off = PlaMeshWall(m);
  off.smooth_angle = 50 * M_PI / 180;  // taken for a facet of one smooth surface: one contact
  EXPECT_NEAR(StaticWallForce(off, centre).norm(), fh, 1e-6 * fh);
}

// A closed prism over the regular n-gon of circumradius a in the (x, z) plane (a faceted rod
// along y), y in [-len/2, len/2]: vertex k of each ring at angle 2 pi k / n, outward normals; each
// side facet is a long thin rectangle split along a diagonal, as a cylinder mesh is.
std::shared_ptr<TriMesh> Rod(double a, int n, double len) {
  auto m = std::make_shared<TriMesh>();
  for (double y : {0.5 * len, -0.5 * len})
    for (int k = 0; k < n; ++k)
      m->vertices.emplace_back(a * std::cos(2 * M_PI * k / n), y, a * std::sin(2 * M_PI * k / n));
  m->vertices.emplace_back(0, 0.5 * len, 0);
  m->vertices.emplace_back(0, -0.5 * len, 0);
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    m->triangles.push_back({k, k1, n + k1});
    m->triangles.push_back({k, n + k1, n + k});
    m->triangles.push_back({2 * n, k1, k});
    m->triangles.push_back({2 * n + 1, n + k, n + k1});
  }
  return m;
}

// A sphere pressed (overlap `delta`) onto a faceted rod of 48 facets at angle `angle` (rad, in
// the (x, z) plane) from the axis, its closest feature at the distance `feature` from the axis.
double RodContactForce(bool convex, double smooth_angle, double angle, double feature,
                       double delta) {
  Wall rod = PlaMeshWall(Rod(1e-3, 48, 16e-3));
  rod.convex = convex;
  rod.smooth_angle = smooth_angle;
  const Vec3 dir(std::cos(angle), 0, std::sin(angle));
  return StaticWallForce(rod, (feature + kR - delta) * dir + Vec3(0, 0.37e-3, 0)).norm();
}

TEST(MeshContact, SphereOnAnEdgeOfAConvexFacetedRodGetsOneContactAsOnAFacet) {
  // Under load (tens of um of overlap) the sphere at an edge between two facets also reaches the
  // diagonals of the facets beside it: counted as contacts of their own, they add about a
  // contact's force again. A wall marked convex counts its closest point only; on any mesh
  // those hits lie behind the tangent plane of the closest one, and are dropped as part of it.
  const int n = 48;
  const double delta = 20e-6, fh = GranuleWallHertz(delta), smooth = Wall{}.smooth_angle;
  const double apothem = 1e-3 * std::cos(M_PI / n);
  const double edge = 2 * M_PI / n * 12;  // the top edge
  EXPECT_NEAR(RodContactForce(true, 0.0, M_PI / n, apothem, delta), fh, 1e-6 * fh);  // mid-facet
  EXPECT_NEAR(RodContactForce(true, 0.0, edge, 1e-3, delta), fh, 1e-6 * fh);
  EXPECT_NEAR(RodContactForce(false, smooth, edge, 1e-3, delta), fh, 1e-6 * fh);
  EXPECT_NEAR(RodContactForce(false, 0.0, edge, 1e-3, delta), fh, 1e-6 * fh);
}

TEST(RotatingMesh, SphereOnATurntableRollsOnACircleAtTwoSeventhsOfTheTableSpeed) {
  // A ball rolling without slip on a table turning at Omega about z: m a = F, I dw/dt = r x F and
  // the no-slip condition give a = (2 Omega / 7) z x v, so the ball's velocity turns at 2/7 Omega.
  // Started at rest at radius r0, it slides until its contact point moves with the table
  // (v = 2/7 Omega r0 after t_s = 2 Omega r0 / (7 mu g)), then circles the axis at radius r0,
  // counter-clockwise like the table, at 2/7 Omega.
  const double omega = 10.0, r0 = 0.01, mu = 0.5, g = 9.81, dt = 2e-6, t_end = 0.1;
  SimulationOptions o;
  o.dt = dt;
  Simulation sim(GranuleAndPlaMaterials(0.41, mu), o);
  ParticleSpec p;
  p.radius = kR;
  p.position = Vec3(r0, 0, kR);
  sim.AddParticle(p);
  Wall table = PlaMeshWall(Square(0.05));
  table.motion.rotation_axis = Vec3::UnitZ();
  table.motion.angular_speed = omega;
  sim.AddWall(table);
  sim.RunUntil(t_end);
  const Vec3 x = sim.particles().x[0], v = sim.particles().v[0];
  const double radius = std::hypot(x.x(), x.y());
  const double t_s = 2 * omega * r0 / (7 * mu * g);
  const double orbit = 2.0 / 7.0 * omega;
  EXPECT_NEAR(radius, r0, 0.02 * r0);
  EXPECT_NEAR(v.head<2>().norm(), orbit * r0, 0.02 * orbit * r0);
  // Velocity tangential and counter-clockwise: along z x r.
  const Vec3 tangent = Vec3::UnitZ().cross(Vec3(x.x(), x.y(), 0)).normalized();
  EXPECT_GT(v.dot(tangent), 0.99 * v.head<2>().norm());
  // Angle travelled: 2/7 Omega (t - t_s/2) (uniform acceleration while sliding).
  const double angle = std::atan2(x.y(), x.x());
  EXPECT_NEAR(angle, orbit * (t_end - 0.5 * t_s), 0.03 * orbit * t_end);
}

// Plane conveyor z = 0 moving at V along x; a granule set on it at rest.
Simulation Conveyor(double mu, double mu_r, double speed) {
  SimulationOptions o;
  o.dt = 2e-6;
  const RollingModel rolling = mu_r > 0 ? RollingModel::kTypeA : RollingModel::kNone;
  Simulation sim(GranuleAndPlaMaterials(0.02, mu, mu_r, rolling), o);
  ParticleSpec p;
  p.radius = kR;
  p.position = Vec3(0, 0, kR);
  sim.AddParticle(p);
  Wall belt;
  belt.material = 1;
  belt.surface_velocity = Vec3(speed, 0, 0);
  sim.AddWall(belt);
  return sim;
}

TEST(PlaneConveyor, WithoutRollingResistanceASphereEndsRollingAtTwoSeventhsOfBeltSpeed) {
  // Friction mu g accelerates the sphere and spins it backwards until the contact point moves
  // with the belt: v + R |w| = V with v = mu g t, R |w| = 5/2 mu g t, so t_s = 2 V / (7 mu g) and
  // v = 2/7 V. Then it rolls without slip (nothing slows the spin without rolling resistance).
  const double V = 0.75, mu = 1.25;  // the paper's ground speed, fert-ground friction
  Simulation sim = Conveyor(mu, 0.0, V);
  sim.RunUntil(0.01);
  EXPECT_NEAR(sim.particles().v[0].x(), mu * 9.81 * 0.01, 0.02 * mu * 9.81 * 0.01);  // sliding
  sim.RunUntil(0.04);
  const Vec3 v = sim.particles().v[0], w = sim.particles().w[0];
  EXPECT_NEAR(v.x(), 2.0 / 7.0 * V, 0.01 * V);
  const double contact_point = v.x() - kR * w.y();  // v + w x (-R z)
  EXPECT_NEAR(contact_point, V, 0.01 * V);
}

TEST(PlaneConveyor, WithTypeARollingFrictionASphereReachesTheBeltSpeed) {
  // Paper's fert-ground friction mu = 1.25, rolling friction mu_r = 1.24 (type A). While
  // sliding, v = mu g t and the spin-up is only (mu - mu_r): the slip ends near t = V / (1.275 g)
  // = 0.06 s, after which the rolling torque stops the spin and the sphere rides with the belt.
  const double V = 0.75, mu = 1.25, mu_r = 1.24;
  Simulation sim = Conveyor(mu, mu_r, V);
  sim.RunUntil(0.03);
  EXPECT_NEAR(sim.particles().v[0].x(), mu * 9.81 * 0.03, 0.02 * mu * 9.81 * 0.03);
  sim.RunUntil(0.1);
  EXPECT_NEAR(sim.particles().v[0].x(), V, 0.01 * V);
  EXPECT_NEAR(sim.particles().v[0].y(), 0.0, 1e-6);
  EXPECT_LT(std::abs(sim.particles().w[0].y()) * kR, 0.01 * V);
}

}  // namespace
}  // namespace bpm

// A granule pressed onto the spiral grooved wheel gets the force of one Hertz contact wherever it
// touches a smooth part of it: the lands (a faceted cylinder, convex, its quads folded along their
// diagonals by the twist) and the circular-arc grooves (faceted concave arcs). The facets beside
// the closest one are within reach there too; counted as contacts of their own they add up to
// two contacts' force more.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "bond_model/geometry/triangle_geometry.h"
#include "bond_model/laws/contact_law.h"
#include "bond_model/step/simulation.h"
#include "discharge/geometry/wheel_geometry.h"
#include "../support/granule_wall.h"

namespace bpm {
namespace {

using testing::GranuleWallHertz;
using testing::PlaMeshWall;
using testing::StaticWallForce;
constexpr double kR = testing::kGranuleRadius;  // m

// The closest point of the mesh to p (brute force) and the way out of the solid there.
struct SurfacePoint {
  Vec3 point;
  Vec3 out;
  double dist;
};

SurfacePoint ClosestOnMesh(const TriMesh& m, const Vec3& p) {
  SurfacePoint best{Vec3::Zero(), Vec3::Zero(), INFINITY};
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const Vec3 a = m.Vertex(t, 0), b = m.Vertex(t, 1), c = m.Vertex(t, 2);
    const Vec3 q = ClosestPointOnTriangle(p, a, b, c).point;
    const double d = (q - p).norm();
    if (d >= best.dist) continue;
    Vec3 out = (p - q) / d;
    if (out.dot((b - a).cross(c - a)) < 0) out = -out;  // p inside the solid: step back out
    best = {q, out, d};
  }
  return best;
}

// The wheel's force on a granule at rest at `centre`, in units of one Hertz contact at the
// granule's overlap with the mesh (its radius less its distance to the closest facet).
double ContactsCounted(const std::shared_ptr<const TriMesh>& mesh, const Vec3& centre,
                       double smooth_angle = Wall{}.smooth_angle) {
  Wall w = PlaMeshWall(mesh);
  w.smooth_angle = smooth_angle;
  const double overlap = kR - ClosestOnMesh(*mesh, centre).dist;
  return StaticWallForce(w, centre).norm() / GranuleWallHertz(overlap);
}

struct Census {
  int samples = 0, off = 0;
  double worst = 1.0;
};

// Granules pressed in by `delta` at the point of the wheel closest to probes on the circle of
// radius `probe_radius` (outside the wheel: the lands and the groove lips; inside: the groove
// floors, and the lands seen from within), 90 azimuths x 3 axial positions.
Census Sample(const WheelOptions& wo, double probe_radius, double delta, bool lands_only) {
  auto mesh = std::make_shared<const TriMesh>(BuildSpiralWheel(wo).mesh);
  const double outer = 0.5 * wo.outer_diameter;
  Census c;
  for (int i = 0; i < 90; ++i) {
    const double phi = 2 * std::numbers::pi * (i + 0.37) / 90;
    for (double x : {-0.021, 0.0013, 0.017}) {
      const Vec3 probe(x, probe_radius * std::cos(phi), probe_radius * std::sin(phi));
      const SurfacePoint sp = ClosestOnMesh(*mesh, probe);
      if (lands_only && std::hypot(sp.point.y(), sp.point.z()) < outer - 1e-4) continue;
      const double n = ContactsCounted(mesh, sp.point + (kR - delta) * sp.out);
      ++c.samples;
      if (std::abs(n - 1.0) > 1e-3) ++c.off;
      if (std::abs(n - 1.0) > std::abs(c.worst - 1.0)) c.worst = n;
    }
  }
  return c;
}

void ExpectOneContact(const Census& c, const char* where, double delta) {
  EXPECT_GT(c.samples, 50) << where;
  EXPECT_EQ(c.off, 0) << where << " at " << delta * 1e6 << " um: " << c.off << " of " << c.samples
                      << " granules counted as more than one contact (worst " << c.worst << ")";
}

TEST(WheelContact, AGranuleOnTheArcGroovedWheelIsOneContactWhereverItTouches) {
  // The arc section has no concave corner: lands, lips and groove floors are each one smooth
  // surface, so every granule touching the wheel touches it once.
  WheelOptions wo;
  wo.section = GrooveSection::kArc;
  for (double delta : {2e-6, 20e-6, 60e-6}) {
    ExpectOneContact(Sample(wo, 0.033, delta, false), "outside", delta);
    ExpectOneContact(Sample(wo, 0.0285, delta, false), "inside", delta);
  }
}

TEST(WheelContact, AGranuleOnTheLandsOfTheScoopWheelIsOneContact) {
  const WheelOptions wo;  // the paper's optimum: scoop grooves, whose floors have corners
  for (double delta : {2e-6, 20e-6, 60e-6}) {
    ExpectOneContact(Sample(wo, 0.033, delta, true), "lands from outside", delta);
    ExpectOneContact(Sample(wo, 0.0285, delta, true), "lands from inside", delta);
  }
}

TEST(WheelContact, WithoutTheSmoothAngleTheFacetsBesideTheClosestAreCountedToo) {
  // The smooth-surface rule is what makes the counts above one: off, the same wheel counts
  // granules on the lands up to two and more contacts.
  auto mesh = std::make_shared<const TriMesh>(BuildSpiralWheel(WheelOptions{}).mesh);
  int over = 0;
  for (int i = 0; i < 90; ++i) {
    const double phi = 2 * std::numbers::pi * (i + 0.37) / 90;
    const Vec3 probe(0.0013, 0.0285 * std::cos(phi), 0.0285 * std::sin(phi));
    const SurfacePoint sp = ClosestOnMesh(*mesh, probe);
    if (ContactsCounted(mesh, sp.point + (kR - 20e-6) * sp.out, 0.0) > 1.5) ++over;
  }
  EXPECT_GT(over, 5);
}

}  // namespace
}  // namespace bpm

#include "bond_model/io/scene_checks.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "bond_model/laws/bond_parameters.h"
#include "bond_model/step/cell_grid.h"
#include "util/error.h"

namespace bpm {
namespace {

bool InDomain(const Vec3& p) { return p.cwiseAbs().maxCoeff() <= kSceneDomainHalfWidth; }

std::string Format(const Vec3& p) {
  std::ostringstream s;
  s.precision(6);
  s << "[" << p.x() << ", " << p.y() << ", " << p.z() << "]";
  return s.str();
}

[[noreturn]] void OutsideDomain(const std::string& where, const std::string& what, const Vec3& p) {
  std::ostringstream s;
  s << where << ": " << what << " " << Format(p) << " m lies outside the domain |x|, |y|, |z| <= "
    << kSceneDomainHalfWidth << " m (a length in mm given as metres?)";
  ThrowInput(s.str());
}

std::string Source(const Scene& sc, std::size_t i) {
  return i < sc.particle_sources.size() ? sc.particle_sources[i]
                                        : sc.path + ": particle " + std::to_string(i + 1);
}

void CheckDomain(const Scene& sc) {
  for (std::size_t i = 0; i < sc.particles.size(); ++i) {
    if (!InDomain(sc.particles[i].position))
      OutsideDomain(Source(sc, i), "particle position", sc.particles[i].position);
    if (!(sc.particles[i].radius <= kSceneDomainHalfWidth)) {
      std::ostringstream s;
      s << Source(sc, i) << ": radius " << sc.particles[i].radius << " m is larger than the domain ("
        << kSceneDomainHalfWidth << " m)";
      ThrowInput(s.str());
    }
  }
  for (const Wall& w : sc.walls) {
    const std::string where = sc.path + ": [[wall]] '" + w.name + "'";
    if (w.type == WallType::kPlane && !InDomain(w.point)) OutsideDomain(where, "point", w.point);
    if (!InDomain(w.motion.rotation_point))
      OutsideDomain(where, "rotation_point", w.motion.rotation_point);
    if (w.mesh)
      for (const Vec3& v : w.mesh->vertices)
        if (!InDomain(v)) OutsideDomain(where, "mesh vertex", v);
  }
}

void CheckOverlaps(const Scene& sc) {
  const std::size_t n = sc.particles.size();
  if (n < 2) return;
  std::vector<Vec3> x(n);
  std::vector<unsigned char> active(n, 1);
  double r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = sc.particles[i].position;
    r_max = std::max(r_max, sc.particles[i].radius);
  }
  CellGrid grid;
  grid.Build(x, active, 2.0 * r_max);
  const double limit = sc.options.max_overlap_fraction;
  for (std::size_t i = 0; i < n; ++i) {
    grid.ForEachNear(x[i], [&](int jj) {
      const auto j = static_cast<std::size_t>(jj);
      if (j <= i) return;
      const double ri = sc.particles[i].radius, rj = sc.particles[j].radius;
      const double d = (x[i] - x[j]).norm();
      const double overlap = ri + rj - d;
      if (d > 0.0 && !(overlap > limit * std::min(ri, rj))) return;
      std::ostringstream s;
      s.precision(6);
      if (d == 0.0) {
        s << Source(sc, j) << ": duplicated particle: same position " << Format(x[j])
          << " m as " << Source(sc, i);
      } else {
        s << Source(sc, j) << ": overlaps " << Source(sc, i) << " by " << overlap
          << " m, more than max_overlap_fraction (" << limit << ") x the smaller radius ("
          << std::min(ri, rj) << " m)";
      }
      ThrowInput(s.str());
    });
  }
}

}  // namespace

// The bonds' disk radius against the particles it would join (DiskRadiusSlip): a scene whose
// [bonds] disk radius is 1000 x the granules' was written in the wrong unit.
void CheckBondSize(const Scene& scene) {
  if (!scene.has_bonds || scene.particles.empty()) return;
  const BondParameters& b = scene.options.bonds;
  if (b.disk_scale > 0.0) return;  // relative to the particles by definition
  double r_min = scene.particles[0].radius, r_max = r_min;
  for (const ParticleSpec& p : scene.particles) {
    r_min = std::min(r_min, p.radius);
    r_max = std::max(r_max, p.radius);
  }
  // The pair that makes the ratio most plausible: the disk may join the smallest or the largest.
  const std::string big = DiskRadiusSlip(b.disk_radius, r_min, r_min);
  const std::string small = DiskRadiusSlip(b.disk_radius, r_max, r_max);
  if (!big.empty() && !small.empty())
    ThrowInput(scene.path + ": [bonds] " + (b.disk_radius > r_max ? big : small));
}

void CheckSceneGeometry(const Scene& scene) {
  CheckDomain(scene);
  CheckOverlaps(scene);
  CheckBondSize(scene);
}

}  // namespace bpm

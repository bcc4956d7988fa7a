// Checks of a whole scene once every table is read (LoadScene calls them): what no single key
// can show. Every failure is a kInput error naming the particle's file and line.
//   * The domain: every particle centre, plane point, rotation point and mesh vertex lies within
//     kSceneDomainHalfWidth of the origin, and no radius
//     exceeds it. A scene larger than that is a unit mistake (a file in
//     mm read as metres), and the neighbour grid could not cover it.
//   * No two particles overlap by more than max_overlap_fraction x the smaller radius (the
//     engine's blow-up limit; docs/physics.md §4): a duplicated particle or a wrong radius unit.
//   * The [bonds] disk radius lies within 1/20 to 20 x the particle radii (DiskRadiusSlip): a
//     disk radius written in mm where metres belong (2.5 for 2.5e-3) is named as such.
#pragma once

#include "bond_model/io/scene.h"

namespace bpm {

inline constexpr double kSceneDomainHalfWidth = 1000.0;  // m

void CheckSceneGeometry(const Scene& scene);

}  // namespace bpm

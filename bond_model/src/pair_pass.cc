// The pair pass's run-time choice of kernel, and the checks that its mirror structs have the
// layout of the engine's (pair_pass.h; Simulation::PairOut is checked where it is visible, in
// simulation_forces.cc).
#include "pair_pass.h"

#include <cstddef>

#include "bond_model/contact_law.h"
#include "bond_model/material.h"
#include "bond_model/vec.h"
#include "cpu_features.h"

namespace bpm::pair_pass {

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Winvalid-offsetof"  // ContactHistory holds Eigen vectors
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 is three packed doubles");
static_assert(sizeof(RawHistory) == sizeof(ContactHistory));
static_assert(offsetof(RawHistory, tangential_displacement) ==
              offsetof(ContactHistory, tangential_displacement));
static_assert(offsetof(RawHistory, rolling_moment) == offsetof(ContactHistory, rolling_moment));
#pragma GCC diagnostic pop
static_assert(sizeof(RawCoefficients) == sizeof(PairCoefficients));
static_assert(offsetof(RawCoefficients, e_star) == offsetof(PairCoefficients, e_star));
static_assert(offsetof(RawCoefficients, g_star) == offsetof(PairCoefficients, g_star));
static_assert(offsetof(RawCoefficients, beta) == offsetof(PairCoefficients, beta));
static_assert(offsetof(RawCoefficients, mu_s) == offsetof(PairCoefficients, mu_s));
static_assert(offsetof(RawCoefficients, mu_r) == offsetof(PairCoefficients, mu_r));
static_assert(offsetof(RawCoefficients, rolling) == offsetof(PairCoefficients, rolling));
static_assert(sizeof(RollingModel) == sizeof(int) && static_cast<int>(RollingModel::kNone) == 0 &&
              static_cast<int>(RollingModel::kTypeA) == 1 &&
              static_cast<int>(RollingModel::kEpsd) == 2);

int Run(const Args& a, int begin, int end) {
  return CpuHasAvx2() ? RunAvx2(a, begin, end) : RunGeneric(a, begin, end);
}

}  // namespace bpm::pair_pass

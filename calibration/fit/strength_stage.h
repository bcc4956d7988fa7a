// Stage 2 of the staged fit (staged_fit.h): the bond strengths from the strength feature P (the
// first fracture) of every test. One equation per test, g_t(theta) = mean over that test's
// curves of ln(P_sim / P_meas); the simulations run to twice the measured fracture time only.
//  - Common factor (one strength fitted, or both with a single test): the root of the mean of
//    the g_t by lines through the evaluated points, two new points per round.
//  - Independent factors (both strengths, two or more tests): the least-squares root of a local
//    affine model of the g_t, 1 + k new points per round (the estimate and one step along each
//    strength). A strength that no test sees at the estimate (every failure by the other
//    criterion) is lowered until one does: a criterion that no bond reaches says only that the
//    strength lies above it.
// Bounds: every factor stays inside the fit's bounds of its parameter (CalibrationOptions::bounds,
// DefaultBounds when empty; the common factor inside the tightest of its parameters'). A root
// beyond them is not searched for: the factor stops at the bound, and the parameter(s) whose
// bound stopped it are reported at that bound (StagedFitResult::strength_at_bound) and are not
// determined. The elastic stage's Levenberg-Marquardt keeps its own box (calibrate.cc).
// Error bars: cov(theta) = (B^T W B)^+ with B the tests' sensitivities d g_t / d theta at the
// root and W = diag(1 / var_t), var_t = roughness_t^2 (1 + 1/n) + noise_t^2: the scatter of the
// rough model about the local fit and the measured P's noise.
#pragma once

#include <functional>
#include <vector>

#include "calibration/fit/staged_fit.h"

namespace bpm {

// The measured curves after the trigger, their strength features and their tests.
struct MeasuredStrength {
  std::vector<ForceCurve> curves;
  std::vector<double> peak;    // N, the strength feature of each curve
  TestGroups groups;           // the curves' tests
  std::vector<double> noise;   // per test: sd of the mean of ln P_meas over its curves
};

// Fits r->stage2 with r->fitted's stiffnesses; sets r->fitted's strengths and the strength_*
// fields of *r.
void RunStrengthStage(const CalibrationOptions& o, const MeasuredStrength& m, const Block& block,
                      const CalibrationProgress& progress, StagedFitResult* r);

// g_t at the bond parameters `at`: mean over test t's curves of ln(P_sim / P_meas). The overload
// above simulates it; tests pass a stub to check the search itself.
using StrengthEquation = std::function<double(const BondParameters& at, int test)>;

// The same search on a given g (m.groups.tests and m.noise are read, m.curves and m.peak not).
void RunStrengthStage(const CalibrationOptions& o, const MeasuredStrength& m,
                      const StrengthEquation& g, const CalibrationProgress& progress,
                      StagedFitResult* r);

}  // namespace bpm

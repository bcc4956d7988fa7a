// The staged fit: bond parameters from the features of the curve that each of them controls,
// instead of one least-squares fit of the whole rough curve (docs/calibration.md, "Strategies").
//
//   The strength feature P of a curve is its first fracture: the first running maximum of the
//   smoothed force after which the force drops by `fracture_drop` (FindBreakPeak), or the
//   highest force when the curve never drops that much. A bonded block's later peaks come from
//   the compaction of its broken pieces, which the contacts, not the bonds, carry.
//   1. Elastic stage: the stiffnesses (S_n, S_t; R_B when S_n is not fitted) by the whole-curve
//      least squares of calibrate.h, on the measured curves cut where the force first reaches
//      `elastic_fraction` of P, with unbreakable bonds. Before the first failures the curve is
//      smooth in the parameters, so Levenberg-Marquardt and its covariance are sound.
//   2. Strength stage: with the stiffnesses of stage 1, the strengths so that the simulated P of
//      every test matches the measured one: one equation per test, g_t(theta) = mean over that
//      test's curves of ln(P_sim / P_meas) = 0.
//      - One strength fitted, or both with a single test: one common factor on the fitted
//        strengths (sigma_c, tau_c; their ratio stays at the start's), the root of the mean of
//        the g_t by secant steps on a least-squares line through the evaluated points (the
//        peak is rough in theta: the line averages the roughness, whose scatter enters the
//        error bar).
//      - Both strengths and two or more tests (a joint fit: uniaxial and punch, say): each its
//        own factor, the least-squares root of the g_t of a local affine model fitted to the
//        evaluated points (the k-dimensional form of the line). The tests' features weigh the
//        strengths differently (a punch fails the bonds at the probe's rim in shear), which
//        is what tells sigma_c from tau_c.
//      Peaks are taken on a moving average of `peak_window` samples, measured and simulated
//      alike, so the force noise does not bias them upwards.
//   The elastic stage takes every test's curve to its own 50 % of P, stacked: the slopes of
//   the tests together set the stiffnesses.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "calibration/fit/calibrate.h"
#include "calibration/fit/test_curve.h"

namespace bpm {

// The strength feature of a force series (see above): its smoothed first fracture, or its
// smoothed maximum when it never drops by `drop`; `fracture` says which.
struct StrengthFeature {
  double force = 0.0;     // N
  std::size_t index = 0;  // sample of the feature
  bool fracture = false;
};
struct StagedFitResult {
  BondParameters fitted;                       // all five (unfitted ones = start)
  std::vector<BondParam> stage1, stage2;       // the parameters each stage fitted
  CalibrationSummary elastic;                  // stage 1 as a calibration of its own
  double strength_log_factor = 0.0;            // theta of stage 2 (0 when skipped)
  double strength_log_error = 0.0;             // its standard error in ln p
  double strength_slope = 0.0;                 // d ln P / d theta near the root
  double roughness = 0.0;                      // sd of ln P about the line (model roughness)
  int strength_points = 0;                     // points on the final line
  double peak_noise = 0.0;                     // sd of ln P_meas from the force noise
  std::vector<double> strength_theta, strength_g;  // evaluated points of stage 2
  std::vector<StrengthFeature> measured_features;  // per curve
  // The strength stage's equations, one per test (GroupByTest order), whichever mode it ran in.
  std::vector<TextureTest> tests;
  bool independent_strengths = false;          // each stage2 parameter its own factor
  Eigen::VectorXd strength_log_factors;        // per stage2 parameter, ln(p / p_start)
  Eigen::MatrixXd strength_cov;                // stage2 x stage2, in ln p
  Eigen::MatrixXd strength_sensitivity;        // tests x stage2: d ln P_t / d ln p at the root
  Eigen::VectorXd strength_test_sd;            // per test: sd of g_t (roughness and noise)
  // Per stage2 parameter: why the strength stage left it at a bound of the fit (the root lies
  // beyond it), or empty; a non-empty one is reported as not determined.
  std::vector<std::string> strength_at_bound;
  int evaluations = 0, failed = 0;
  std::vector<std::string> notes;
};

StagedFitResult RunStagedFit(const CalibrationOptions& options,
                             const std::vector<TestCurve>& raw_curves, const Block& block,
                             const CalibrationProgress& progress = {});

StrengthFeature FindStrengthFeature(const std::vector<double>& force, int window, double drop);
// The feature with CalibrationOptions' default window and drop (5 samples, 10 %): the one
// definition that reports and tests compare curves by.
StrengthFeature FindDefaultStrengthFeature(const std::vector<double>& force);

// Smoothed peak of a force series: the maximum of its centred moving average of `window`
// samples (window 1: the plain maximum).
double SmoothedPeak(const std::vector<double>& force, int window);

// Standard deviation of the white noise on a sampled curve, from its second differences
// (sd(f[k+1] - 2 f[k] + f[k-1]) / sqrt(6)): the trend of a smooth curve cancels.
double NoiseSd(const std::vector<double>& force);

}  // namespace bpm

// The calibration objective: bond parameters (as theta = ln(p / p_start)) -> residuals between
// simulated and measured force-time curves. Each curve is simulated with its own test (uniaxial,
// punch, bend: test_curve.h); curves of the same test share one simulation. The residuals of all
// curves are stacked in the order the curves were given, each curve normalised by its own peak
// and sample count (calibrate.h), so each weighs the same. Evaluations are cached and run in
// parallel batches, one (point, test) simulation per job. See calibrate.h for the residuals.
#pragma once

#include <map>
#include <mutex>
#include <vector>

#include <Eigen/Core>

#include "calibration/fit/calibrate.h"
#include "calibration/fit/test_curve.h"

namespace bpm {

class CurveObjective {
 public:
  CurveObjective(const CalibrationOptions& options, const std::vector<TestCurve>& measured,
                 const Block& block);

  int num_params() const { return static_cast<int>(options_.fit.size()); }
  int num_residuals() const { return num_residuals_; }
  BondParameters ToParameters(const Eigen::VectorXd& theta) const;

  // Residuals at theta; false when the simulation failed (blew up or ended early).
  bool Residuals(const Eigen::VectorXd& theta, Eigen::VectorXd* r);
  // Several thetas at once, in parallel; returns one success flag per theta.
  std::vector<char> Batch(const std::vector<Eigen::VectorXd>& thetas,
                          std::vector<Eigen::VectorXd>* residuals);
  // The simulated curves at theta on each measured curve's grid.
  std::vector<ForceCurve> SimulatedCurves(const Eigen::VectorXd& theta);
  const std::vector<ForceCurve>& measured() const { return measured_; }
  const std::vector<TextureTest>& tests() const { return groups_.tests; }
  // Index (into tests()) of curve c's test, and the first residual row of curve c.
  int test_of_curve(int c) const { return groups_.of_curve[c]; }
  int first_row(int c) const { return first_row_[c]; }

  int evaluations() const { return evaluations_; }
  int failures() const { return failures_; }
  const std::vector<std::string>& failure_notes() const { return failure_notes_; }

 private:
  // The residual rows of the curves of test `group` (in curve order), and their simulated
  // curves when `sim` is given; false when the simulation failed.
  bool Simulate(const Eigen::VectorXd& theta, int group, std::vector<double>* r,
                std::vector<ForceCurve>* sim);

  CalibrationOptions options_;
  std::vector<ForceCurve> measured_;   // after the trigger, on their grids
  std::vector<double> peak_;           // N per curve
  const Block& block_;
  TestGroups groups_;
  std::vector<int> first_row_;         // per curve
  int num_residuals_ = 0;
  std::mutex mutex_;
  std::map<std::vector<double>, std::pair<bool, Eigen::VectorXd>> cache_;
  int evaluations_ = 0, failures_ = 0;
  std::vector<std::string> failure_notes_;
};

}  // namespace bpm

// What each test of a joint calibration tells about the fitted parameters: the Fisher
// information of its rows alone, and of all tests together (their sum), in theta = ln(p/p_start).
// From it each parameter's relative standard error with that test alone, whether that test
// determines it, and which parameters become determined when the other tests are added.
//
// A parameter is determined by an information matrix F when its relative standard error
// sqrt((F^+)_kk) is at most `max_relative_error` (the 25 % of calibrate.h's report), its
// correlation with no other exceeds 0.98, and it lies outside F's null space (weight < 1 %;
// eigenvalues below 1e-10 of the largest count as zero).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "calibration/fit/bond_parameter_space.h"

namespace bpm {

struct TestInformation {
  std::string test;                     // TestLabel of the test, or "all tests"
  Eigen::MatrixXd fisher;               // fitted x fitted
  Eigen::VectorXd eigenvalues;          // of fisher, largest first
  int rank = 0;
  std::vector<double> relative_error;   // per fitted parameter (INFINITY: in the null space)
  std::vector<char> determined;
};

TestInformation InformationOf(const std::string& test, const Eigen::MatrixXd& fisher,
                              double max_relative_error = 0.25);

// J_rows^T J_rows / s^2 over the given rows of the Jacobian, s^2 = |r_rows|^2 / (m - n) the
// residual variance of those rows (m rows, n columns; / m when m <= n).
Eigen::MatrixXd FisherOfRows(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& residuals,
                             const std::vector<int>& rows);

// Per test, then "all tests" (the sum of the tests' matrices).
std::vector<TestInformation> InformationByTest(const std::vector<std::string>& tests,
                                               const std::vector<Eigen::MatrixXd>& fisher);

// The parameters that the first test alone leaves undetermined and all tests together determine
// ("information: adding punch (probe 4 mm) to uniaxial determines: ..."), and a line naming
// those that all together still leave undetermined; nothing for a single test.
std::vector<std::string> WhatEachTestAdds(const std::vector<BondParam>& fitted,
                                          const std::vector<TestInformation>& by_test);

}  // namespace bpm

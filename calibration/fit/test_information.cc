#include "calibration/fit/test_information.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace bpm {

TestInformation InformationOf(const std::string& test, const Eigen::MatrixXd& fisher,
                              double max_relative_error) {
  const int n = static_cast<int>(fisher.rows());
  TestInformation info;
  info.test = test;
  info.fisher = fisher;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (fisher + fisher.transpose()));
  info.eigenvalues = es.eigenvalues().reverse();
  const double top = n ? std::max(0.0, info.eigenvalues[0]) : 0.0;
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd null_weight = Eigen::VectorXd::Zero(n);
  for (int q = 0; q < n; ++q) {
    const double l = es.eigenvalues()[q];
    const Eigen::VectorXd v = es.eigenvectors().col(q);
    if (top > 0.0 && l > 1e-10 * top) {
      cov += v * v.transpose() / l;
      ++info.rank;
    } else {
      null_weight += v.cwiseAbs2();
    }
  }
  for (int k = 0; k < n; ++k) {
    const double se = null_weight[k] > 0.01 ? INFINITY : std::sqrt(std::max(0.0, cov(k, k)));
    bool tied = false;
    for (int j = 0; j < n; ++j)  // a partner in the null space is no tie: it is not seen at all
      if (j != k && null_weight[j] <= 0.01 &&
          std::abs(cov(k, j)) > 0.98 * std::sqrt(cov(k, k) * cov(j, j)))
        tied = true;
    info.relative_error.push_back(se);
    info.determined.push_back(se <= max_relative_error && !tied);
  }
  return info;
}

Eigen::MatrixXd FisherOfRows(const Eigen::MatrixXd& J, const Eigen::VectorXd& r,
                             const std::vector<int>& rows) {
  const int m = static_cast<int>(rows.size()), n = static_cast<int>(J.cols());
  Eigen::MatrixXd Jr(m, n);
  double ss = 0.0;
  for (int i = 0; i < m; ++i) {
    Jr.row(i) = J.row(rows[i]);
    ss += r[rows[i]] * r[rows[i]];
  }
  const double s2 = ss / (m > n ? m - n : std::max(m, 1));
  return Jr.transpose() * Jr / std::max(s2, 1e-300);
}

std::vector<TestInformation> InformationByTest(const std::vector<std::string>& tests,
                                               const std::vector<Eigen::MatrixXd>& fisher) {
  std::vector<TestInformation> out;
  if (fisher.empty()) return out;
  Eigen::MatrixXd all = Eigen::MatrixXd::Zero(fisher[0].rows(), fisher[0].cols());
  for (std::size_t t = 0; t < fisher.size(); ++t) {
    out.push_back(InformationOf(tests[t], fisher[t]));
    all += fisher[t];
  }
  out.push_back(InformationOf("all tests", all));
  return out;
}

std::vector<std::string> WhatEachTestAdds(const std::vector<BondParam>& fitted,
                                          const std::vector<TestInformation>& by_test) {
  std::vector<std::string> lines;
  if (by_test.size() < 3) return lines;  // one test and "all": nothing is added
  const TestInformation& first = by_test.front();
  const TestInformation& all = by_test.back();
  std::string gained, still;
  for (std::size_t k = 0; k < fitted.size(); ++k) {
    if (!first.determined[k] && all.determined[k]) gained += std::string(gained.empty() ? "" : ", ") + Name(fitted[k]);
    if (!all.determined[k]) still += std::string(still.empty() ? "" : ", ") + Name(fitted[k]);
  }
  std::string others;
  for (std::size_t t = 1; t + 1 < by_test.size(); ++t)
    others += (t > 1 ? " and " : "") + by_test[t].test;
  lines.push_back("information: adding " + others + " to " + first.test + " determines: " +
                  (gained.empty() ? "nothing that " + first.test + " alone leaves undetermined"
                                  : gained));
  if (!still.empty()) lines.push_back("information: not determined by all tests together: " + still);
  return lines;
}

}  // namespace bpm

#include "calibration/fit/calibration_objective.h"

#include <algorithm>
#include <cmath>

#include "calibration/instrument/curve_ops.h"
#include "util/error.h"

namespace bpm {

CurveObjective::CurveObjective(const CalibrationOptions& options,
                               const std::vector<TestCurve>& measured, const Block& block)
    : options_(options), block_(block), groups_(GroupByTest(measured)) {
  for (const TestCurve& tc : measured) {
    const ForceCurve& c = tc.curve;
    const double t_end = c.time_s.back();
    ForceCurve g = ResampleCurve(c, UniformGrid(0.0, t_end, options_.grid_points));
    peak_.push_back(*std::max_element(g.force_N.begin(), g.force_N.end()));
    first_row_.push_back(num_residuals_);
    num_residuals_ += static_cast<int>(g.time_s.size());
    measured_.push_back(std::move(g));
  }
}

BondParameters CurveObjective::ToParameters(const Eigen::VectorXd& theta) const {
  BondParameters b = options_.start;
  for (int k = 0; k < num_params(); ++k) {
    const BondParam p = options_.fit[k];
    Set(&b, p, Get(options_.start, p) * std::exp(theta[k]));
  }
  return b;
}

namespace {
double At(const std::vector<double>& x, const std::vector<double>& y, double t) {
  if (t <= x.front()) return y.front();
  const auto it = std::lower_bound(x.begin(), x.end(), t);
  if (it == x.end()) return std::nan("");  // the simulation ended before t
  const std::size_t k = it - x.begin();
  if (k == 0) return y[0];
  const double w = (t - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + w * (y[k] - y[k - 1]);
}
}  // namespace

bool CurveObjective::Simulate(const Eigen::VectorXd& theta, int group, std::vector<double>* r,
                              std::vector<ForceCurve>* sim) {
  CompressionOptions co = options_.compression;
  co.threads = 1;
  co.test = groups_.tests[group];
  double t_end = 0.0;
  for (std::size_t c = 0; c < measured_.size(); ++c)
    if (groups_.of_curve[c] == group) t_end = std::max(t_end, measured_[c].time_s.back());
  co.max_displacement = t_end * co.platen_speed * 1.02 + 2.0 * co.sample_displacement;
  CompressionResult res;
  try {
    res = RunCompression(block_, ToParameters(theta), co);
  } catch (const Error& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (failure_notes_.size() < 20)
      failure_notes_.emplace_back(TestLabel(co.test) + ": " + e.what());
    return false;
  }
  r->clear();
  for (std::size_t c = 0; c < measured_.size(); ++c) {
    if (groups_.of_curve[c] != group) continue;
    const ForceCurve& m = measured_[c];
    const double scale = peak_[c] * std::sqrt(static_cast<double>(m.time_s.size()));
    ForceCurve s;
    s.name = "simulated " + m.name;
    const std::size_t peak_index =
        std::max_element(m.force_N.begin(), m.force_N.end()) - m.force_N.begin();
    for (std::size_t q = 0; q < m.time_s.size(); ++q) {
      const double f = At(res.time_s, res.force_N, m.time_s[q]);
      if (!std::isfinite(f)) return false;
      const double w = q <= peak_index ? 1.0 : options_.post_peak_weight;
      r->push_back(w * (f - m.force_N[q]) / scale);
      s.time_s.push_back(m.time_s[q]);
      s.force_N.push_back(f);
    }
    if (sim) sim->push_back(std::move(s));
  }
  return true;
}

bool CurveObjective::Residuals(const Eigen::VectorXd& theta, Eigen::VectorXd* r) {
  std::vector<Eigen::VectorXd> rs;
  const auto ok = Batch({theta}, &rs);
  *r = rs[0];
  return ok[0];
}

std::vector<char> CurveObjective::Batch(const std::vector<Eigen::VectorXd>& thetas,
                                        std::vector<Eigen::VectorXd>* residuals) {
  const int n = static_cast<int>(thetas.size());
  residuals->assign(n, Eigen::VectorXd());
  std::vector<char> ok(n, 0), todo(n, 1);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (int i = 0; i < n; ++i) {
      auto it = cache_.find(std::vector<double>(thetas[i].data(), thetas[i].data() + thetas[i].size()));
      if (it != cache_.end()) {
        ok[i] = it->second.first;
        (*residuals)[i] = it->second.second;
        todo[i] = 0;
      }
    }
  }
  std::vector<int> jobs;
  for (int i = 0; i < n; ++i)
    if (todo[i]) jobs.push_back(i);
  // One job per (point, test): a joint fit's tests run side by side. A failed simulation comes
  // back as an empty result (a test's residual rows are never empty).
  const int tests = static_cast<int>(groups_.tests.size());
  auto job = [&](int q) -> JobResult {
    std::vector<double> r;
    if (!Simulate(thetas[jobs[q / tests]], q % tests, &r, nullptr)) return {};
    return r;
  };
  const int count = static_cast<int>(jobs.size()) * tests;
  const std::vector<JobResult> results =
      options_.map ? options_.map(count, job) : OpenMpMap(options_.threads, count, job);
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const int i = jobs[j];
    ok[i] = 1;
    for (int g = 0; g < tests; ++g) ok[i] = ok[i] && !results[j * tests + g].empty();
    if (!ok[i]) continue;
    (*residuals)[i].resize(num_residuals_);
    std::vector<std::size_t> used(tests, 0);  // rows of each test's result taken so far
    for (std::size_t c = 0; c < measured_.size(); ++c) {
      const int g = groups_.of_curve[c];
      const JobResult& res = results[j * tests + g];
      for (std::size_t q = 0; q < measured_[c].time_s.size(); ++q)
        (*residuals)[i][first_row_[c] + q] = res[used[g]++];
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  for (int i = 0; i < n; ++i) {
    if (!todo[i]) continue;
    ++evaluations_;
    if (!ok[i]) ++failures_;  // counted from the results: the same on every MPI rank
    cache_[std::vector<double>(thetas[i].data(), thetas[i].data() + thetas[i].size())] = {
        ok[i] != 0, (*residuals)[i]};
  }
  return ok;
}

std::vector<ForceCurve> CurveObjective::SimulatedCurves(const Eigen::VectorXd& theta) {
  std::vector<std::vector<ForceCurve>> by_test(groups_.tests.size());
  for (std::size_t g = 0; g < groups_.tests.size(); ++g) {
    std::vector<double> r;
    if (!Simulate(theta, static_cast<int>(g), &r, &by_test[g]))
      ThrowSimulation("calibration: the simulation of the " + TestLabel(groups_.tests[g]) +
                      " test at the optimum failed");
  }
  std::vector<ForceCurve> sim;
  std::vector<std::size_t> used(groups_.tests.size(), 0);
  for (std::size_t c = 0; c < measured_.size(); ++c) {
    const int g = groups_.of_curve[c];
    sim.push_back(by_test[g][used[g]++]);
  }
  return sim;
}

}  // namespace bpm

#include "calibration/fit/strength_stage.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "calibration/instrument/curve_ops.h"
#include "util/error.h"

namespace bpm {
namespace {

// Least-squares line g = a + b theta through the points; returns false with fewer than 2
// distinct thetas.
bool FitLine(const std::vector<double>& x, const std::vector<double>& y, double* a, double* b,
             double* resid_sd) {
  const int n = static_cast<int>(x.size());
  if (n < 2) return false;
  double mx = 0, my = 0;
  for (int k = 0; k < n; ++k) mx += x[k], my += y[k];
  mx /= n;
  my /= n;
  double sxx = 0, sxy = 0;
  for (int k = 0; k < n; ++k) sxx += (x[k] - mx) * (x[k] - mx), sxy += (x[k] - mx) * (y[k] - my);
  if (sxx <= 1e-300) return false;
  *b = sxy / sxx;
  *a = my - *b * mx;
  double ss = 0;
  for (int k = 0; k < n; ++k) ss += std::pow(y[k] - *a - *b * x[k], 2);
  *resid_sd = n > 2 ? std::sqrt(ss / (n - 2)) : 0.0;
  return true;
}

// How far test t's strength simulations run: to the end of its measured curves, or, when every
// one has a first fracture, to twice its time: enough for a simulated fracture that comes up to
// twice as late (the root search starts from there).
double StrengthStageEnd(const MeasuredStrength& m, const StagedFitResult& r, int test) {
  double t_end = 0.0, t_feature = 0.0;
  bool all_fractures = true;
  for (std::size_t c = 0; c < m.curves.size(); ++c) {
    if (m.groups.of_curve[c] != test) continue;
    t_end = std::max(t_end, m.curves[c].time_s.back());
    all_fractures = all_fractures && r.measured_features[c].fracture;
    t_feature = std::max(t_feature, m.curves[c].time_s[r.measured_features[c].index]);
  }
  return all_fractures ? std::min(t_end, 2.0 * t_feature) : t_end;
}

// g_t(theta) for every test t at the strength factors e^theta (one per stage2 parameter, or one
// common to all), evaluated in batches side by side (one job per point and test); every point
// is recorded: theta and its g (NaN rows where a simulation failed).
class StrengthStage {
 public:
  StrengthStage(const CalibrationOptions& o, const MeasuredStrength& m, const StrengthEquation& g,
                const CalibrationProgress& progress, StagedFitResult* r)
      : o_(o), m_(m), g_(g), progress_(progress), r_(r) {}

  int tests() const { return static_cast<int>(m_.groups.tests.size()); }

  BondParameters ParamsAt(const Eigen::VectorXd& theta) const {
    BondParameters b = r_->fitted;
    for (std::size_t k = 0; k < r_->stage2.size(); ++k) {
      const double x = theta.size() == 1 ? theta[0] : theta[static_cast<int>(k)];
      Set(&b, r_->stage2[k], Get(o_.start, r_->stage2[k]) * std::exp(x));
    }
    return b;
  }

  void Evaluate(const std::vector<Eigen::VectorXd>& thetas) {
    const int nt = tests();
    std::vector<std::string> errors(thetas.size() * nt);
    auto job = [&](int i) -> JobResult {
      try {
        return {G(thetas[i / nt], i % nt)};
      } catch (const Error& e) {
        errors[i] = e.what();  // only the process that ran it knows the message
        return {};
      }
    };
    const int count = static_cast<int>(thetas.size()) * nt;
    const std::vector<JobResult> res =
        o_.map ? o_.map(count, job) : OpenMpMap(o_.threads, count, job);
    for (std::size_t i = 0; i < thetas.size(); ++i) {
      Eigen::VectorXd g(nt);
      std::string error;
      for (int t = 0; t < nt; ++t) {
        g[t] = res[i * nt + t].empty() ? std::nan("") : res[i * nt + t][0];
        if (error.empty()) error = errors[i * nt + t];
      }
      Record(thetas[i], g, error);
    }
  }

  std::vector<Eigen::VectorXd> points, values;  // successful evaluations: theta, g per test

 private:
  double G(const Eigen::VectorXd& theta, int test) const { return g_(ParamsAt(theta), test); }

  void Record(const Eigen::VectorXd& theta, const Eigen::VectorXd& g, const std::string& error) {
    ++r_->evaluations;
    std::ostringstream at;
    at.precision(4);
    for (int k = 0; k < theta.size(); ++k) at << (k ? ", " : "") << std::exp(theta[k]);
    if (!g.allFinite()) {
      ++r_->failed;
      r_->notes.push_back("staged fit: strength evaluation at factor(s) " + at.str() +
                          " failed: " + (error.empty() ? std::string("(on another MPI rank)") : error));
    } else {
      points.push_back(theta);
      values.push_back(g);
      if (theta.size() == 1) {
        r_->strength_theta.push_back(theta[0]);
        r_->strength_g.push_back(g.mean());
      }
    }
    if (progress_) {
      std::ostringstream line;
      line.precision(4);
      line << "staged fit, strength stage: factor(s) " << at.str() << " -> strength feature P";
      for (int t = 0; t < g.size(); ++t)
        line << (t ? ", " : " ") << (tests() > 1 ? TestLabel(m_.groups.tests[t]) + " " : "")
             << (std::isfinite(g[t]) ? 100 * (std::exp(g[t]) - 1) : NAN) << " %";
      line << " off the measured";
      progress_(line.str());
    }
  }

  const CalibrationOptions& o_;
  const MeasuredStrength& m_;
  const StrengthEquation& g_;
  const CalibrationProgress& progress_;
  StagedFitResult* r_;
};

// g_t by simulation: test t's compression at `at`, to its StrengthStageEnd, resampled on each of
// its measured curves' times; P on the same moving average as the measured P.
StrengthEquation SimulatedEquation(const CalibrationOptions& o, const MeasuredStrength& m,
                                   const Block& block, const StagedFitResult& r) {
  std::vector<double> t_end;
  for (std::size_t t = 0; t < m.groups.tests.size(); ++t)
    t_end.push_back(StrengthStageEnd(m, r, static_cast<int>(t)));
  return [&o, &m, &block, t_end](const BondParameters& at, int test) {
    const int window = std::max(1, o.peak_window);
    CompressionOptions co = o.compression;
    co.threads = 1;
    co.test = m.groups.tests[test];
    co.max_displacement = t_end[test] * co.platen_speed * 1.02 + 2.0 * co.sample_displacement;
    const CompressionResult res = RunCompression(block, at, co);
    double sum = 0.0;
    int n = 0;
    for (std::size_t c = 0; c < m.curves.size(); ++c) {
      if (m.groups.of_curve[c] != test) continue;
      std::vector<double> grid;
      for (double t : m.curves[c].time_s)
        if (t <= t_end[test]) grid.push_back(t);
      const ForceCurve s = ResampleCurve(ForceCurve{"", res.time_s, {}, res.force_N, ""}, grid);
      std::vector<double> f;
      for (double x : s.force_N)
        if (std::isfinite(x)) f.push_back(x);
      sum += std::log(FindStrengthFeature(f, window, o.fracture_drop).force / m.peak[c]);
      ++n;
    }
    return sum / n;
  };
}

// The fit's bounds of the stage2 parameters in theta = ln(p / p_start).
struct StrengthBox {
  Eigen::VectorXd lo, hi;
};
StrengthBox BoxOf(const CalibrationOptions& o, const std::vector<BondParam>& stage2) {
  const int d = static_cast<int>(stage2.size());
  StrengthBox box{Eigen::VectorXd(d), Eigen::VectorXd(d)};
  for (int k = 0; k < d; ++k) {
    const BondParam p = stage2[k];
    const ParamBounds bd = o.bounds.empty() ? DefaultBounds(p) : o.bounds[static_cast<int>(p)];
    box.lo[k] = std::log(bd.lower / Get(o.start, p));
    box.hi[k] = std::log(bd.upper / Get(o.start, p));
  }
  return box;
}

// The recorded points nearest `guess` (infinity norm): those within `reach`, at least `least`.
std::vector<int> NearPoints(const StrengthStage& st, const Eigen::VectorXd& guess, double reach,
                            std::size_t least) {
  std::vector<std::pair<double, int>> by_distance;
  for (std::size_t k = 0; k < st.points.size(); ++k)
    by_distance.emplace_back((st.points[k] - guess).cwiseAbs().maxCoeff(), static_cast<int>(k));
  std::sort(by_distance.begin(), by_distance.end());
  std::vector<int> out;
  for (const auto& [dist, k] : by_distance)
    if (dist <= reach || out.size() < least) out.push_back(k);
  return out;
}

// Local affine model g = a + B theta of every test through the points (least squares); the
// scatter of each test's g about it.
struct AffineModel {
  Eigen::VectorXd a, sd;  // per test
  Eigen::MatrixXd B;      // tests x parameters
};
AffineModel FitAffine(const StrengthStage& st, const std::vector<int>& use) {
  const int n = static_cast<int>(use.size()), d = static_cast<int>(st.points[0].size());
  const int nt = static_cast<int>(st.values[0].size());
  Eigen::MatrixXd X(n, d + 1), Y(n, nt);
  for (int i = 0; i < n; ++i) {
    X(i, 0) = 1.0;
    X.row(i).tail(d) = st.points[use[i]].transpose();
    Y.row(i) = st.values[use[i]].transpose();
  }
  const Eigen::MatrixXd C = X.colPivHouseholderQr().solve(Y);  // (d + 1) x tests
  AffineModel m{C.row(0).transpose(), Eigen::VectorXd::Zero(nt), C.bottomRows(d).transpose()};
  const Eigen::MatrixXd res = Y - X * C;
  if (n > d + 1)
    for (int t = 0; t < nt; ++t) m.sd[t] = std::sqrt(res.col(t).squaredNorm() / (n - d - 1));
  return m;
}

// Independent factors: Gauss-Newton on the local affine models, 1 + k points per round.
Eigen::VectorXd FindIndependentRoot(const CalibrationOptions& o, const StrengthBox& box,
                                    StrengthStage* st, StagedFitResult* r, AffineModel* model) {
  const int d = static_cast<int>(r->stage2.size());
  st->Evaluate({Eigen::VectorXd::Zero(d)});
  if (st->points.empty())
    ThrowSimulation("calibration: the simulation at the start point failed: " + r->notes.back());
  // Round 0's estimate: every test's P proportional to the strengths, one common factor.
  Eigen::VectorXd guess =
      Eigen::VectorXd::Constant(d, -st->values[0].mean()).cwiseMax(box.lo).cwiseMin(box.hi);
  double half = 0.1;
  for (int round = 0; round < 2 * o.strength_rounds; ++round) {
    std::vector<Eigen::VectorXd> pts{guess};
    for (int j = 0; j < d; ++j) {
      Eigen::VectorXd t = guess;
      // Towards the start, or inwards where that would leave the box.
      const double dj = guess[j] > 0 ? -half : half;
      t[j] += (t[j] + dj > box.hi[j] || t[j] + dj < box.lo[j]) ? -dj : dj;
      pts.push_back(t);
    }
    st->Evaluate(pts);
    if (st->points.size() < static_cast<std::size_t>(d + 1)) continue;
    // The round's own 1 + k points (a simplex of finite differences at the estimate) and any
    // earlier ones within reach; not farther ones: P is piecewise in the strengths (a test's
    // bonds fail by one criterion or the other), and a point past a kink bends the model.
    *model = FitAffine(*st, NearPoints(*st, guess, 2.0 * half, d + 1));
    const Eigen::MatrixXd& B = model->B;
    const Eigen::VectorXd g = model->a + B * guess;
    // Damped step: a strength that the features hardly see is not moved by them (below).
    const Eigen::MatrixXd A = B.transpose() * B + 1e-4 * Eigen::MatrixXd::Identity(d, d);
    Eigen::VectorXd step = -A.ldlt().solve(B.transpose() * g);
    for (int j = 0; j < d; ++j)
      if (B.col(j).cwiseAbs().maxCoeff() < 0.1 && B.cwiseAbs().maxCoeff() >= 0.1)
        step[j] = -0.2;  // no test fails by this criterion: lower the strength until one does
    const double longest = step.cwiseAbs().maxCoeff();
    if (longest > 0.7) step *= 0.7 / longest;
    // Not past the bounds: a root beyond them stops there (reported as at its bound).
    step = (guess + step).cwiseMax(box.lo).cwiseMin(box.hi) - guess;
    const bool converged = (B * step).cwiseAbs().maxCoeff() < o.strength_tolerance;
    guess += step;
    half = std::max(0.02, 0.5 * half);
    if (converged && round >= 1) break;
  }
  return guess;
}

// Common factor: the root of the mean of the g_t by lines, two points per round.
double FindCommonRoot(const CalibrationOptions& o, double lo, double hi, StrengthStage* st,
                      StagedFitResult* r, double* half_out) {
  // Round 0: the start and a point where a proportional law (P ~ strength) puts the root.
  st->Evaluate({Eigen::VectorXd::Zero(1)});
  if (r->strength_theta.empty())
    ThrowSimulation("calibration: the simulation at the start point failed: " + r->notes.back());
  double guess = std::clamp(-r->strength_g[0], lo, hi);
  double half = 0.1;  // spacing of the second point of a round; halves each round to 0.02
  for (int round = 0; round < o.strength_rounds; ++round) {
    // Two points per round (they run side by side): the current root estimate and a second one
    // `half` away towards the start, which keeps the line's slope well determined.
    double second = guess + (guess > 0 ? -half : half);
    if (second > hi || second < lo) second = 2.0 * guess - second;  // inwards at a bound
    st->Evaluate({Eigen::VectorXd::Constant(1, guess), Eigen::VectorXd::Constant(1, second)});
    // Line through the points within 2 half-widths of the estimate (at least the 3 nearest):
    // far points see another part of the curve (e.g. a fracture past the simulated end).
    std::vector<double> x, y;
    for (int k : NearPoints(*st, Eigen::VectorXd::Constant(1, guess), 2.0 * half, 3))
      x.push_back(r->strength_theta[k]), y.push_back(r->strength_g[k]);
    double a = 0, b = 0, sd = 0;
    if (!FitLine(x, y, &a, &b, &sd) || !(b > 0.05)) {
      b = 1.0;  // no usable slope: assume the proportional law through the nearest point
      a = y.front() - b * x.front();
    }
    const double next = std::clamp(-a / b, lo, hi);  // a root beyond the bounds stops there
    r->strength_slope = b;
    r->roughness = sd;
    r->strength_points = static_cast<int>(x.size());
    const bool converged = std::abs(next - guess) * b < o.strength_tolerance;
    guess = next;
    half = std::max(0.02, 0.5 * half);
    if (converged && round >= 1) break;
  }
  *half_out = half;
  return guess;
}

// (B^T W B)^+ with W = diag(1 / var_t): the root's covariance in ln p.
Eigen::MatrixXd RootCovariance(const Eigen::MatrixXd& B, const Eigen::VectorXd& var) {
  const Eigen::MatrixXd F = B.transpose() * var.cwiseInverse().asDiagonal() * B;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(F);
  const Eigen::VectorXd& l = es.eigenvalues();
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(F.rows(), F.cols());
  for (int q = 0; q < l.size(); ++q) {
    if (l[q] > 1e-10 * l.cwiseAbs().maxCoeff())
      cov += es.eigenvectors().col(q) * es.eigenvectors().col(q).transpose() / l[q];
    else  // a direction no feature sees: infinitely uncertain
      cov += es.eigenvectors().col(q) * es.eigenvectors().col(q).transpose() * 1e300;
  }
  return cov;
}

// r->strength_at_bound at the root `factors` (per stage2 parameter, in ln p / p_start): why each
// parameter that a bound stopped is not determined; empty strings for the others. With a common
// factor, the parameter whose own bound is the tightest stops the others too.
void ReportBounds(const CalibrationOptions& o, const StrengthStage& st, const StrengthBox& box,
                  const Eigen::VectorXd& factors, bool common, StagedFitResult* r) {
  const int d = static_cast<int>(r->stage2.size());
  r->strength_at_bound.assign(d, "");
  // How far the simulated P still is from the measured at the bound (the nearest point).
  double off = NAN;
  if (!st.points.empty()) {
    const Eigen::VectorXd at = common ? Eigen::VectorXd::Constant(1, factors[0]) : factors;
    const std::vector<int> near = NearPoints(st, at, 0.0, 1);
    off = 100.0 * (std::exp(st.values[near[0]].mean()) - 1.0);
  }
  const double lo = box.lo.maxCoeff(), hi = box.hi.minCoeff();
  for (int k = 0; k < d; ++k) {
    const double x = factors[k];
    const bool at_lo = common ? x <= lo + 1e-12 : x <= box.lo[k] + 1e-12;
    const bool at_hi = common ? x >= hi - 1e-12 : x >= box.hi[k] - 1e-12;
    if (!at_lo && !at_hi) continue;
    const BondParam p = r->stage2[k];
    const ParamBounds bd = o.bounds.empty() ? DefaultBounds(p) : o.bounds[static_cast<int>(p)];
    std::ostringstream why;
    why.precision(3);
    const char* side = at_lo ? "lower" : "upper";
    const bool own = !common || (at_lo ? box.lo[k] >= lo - 1e-12 : box.hi[k] <= hi + 1e-12);
    if (own) {
      why << "at its " << side << " bound (" << (at_lo ? bd.lower : bd.upper) << " " << Unit(p)
          << "): the first fracture asks for a " << (at_lo ? "lower" : "higher")
          << " value than the fit's bounds allow";
    } else {
      int q = 0;  // the parameter whose bound stopped the common factor
      for (int j = 0; j < d; ++j)
        if (at_lo ? box.lo[j] >= lo - 1e-12 : box.hi[j] <= hi + 1e-12) q = j;
      why << "fitted as one factor with " << Name(r->stage2[q]) << ", which is at its " << side
          << " bound: the factor stopped there";
    }
    if (std::isfinite(off))
      why << " (simulated P there " << (off >= 0 ? "+" : "") << off << " % off the measured)";
    r->strength_at_bound[k] = why.str();
    r->notes.push_back("staged fit: " + std::string(Name(p)) + " " + why.str());
  }
}

}  // namespace

void RunStrengthStage(const CalibrationOptions& o, const MeasuredStrength& m, const Block& block,
                      const CalibrationProgress& progress, StagedFitResult* r) {
  RunStrengthStage(o, m, SimulatedEquation(o, m, block, *r), progress, r);
}

void RunStrengthStage(const CalibrationOptions& o, const MeasuredStrength& m,
                      const StrengthEquation& g, const CalibrationProgress& progress,
                      StagedFitResult* r) {
  StrengthStage st(o, m, g, progress, r);
  const StrengthBox box = BoxOf(o, r->stage2);
  const int nt = st.tests(), d = static_cast<int>(r->stage2.size());
  r->tests = m.groups.tests;
  r->independent_strengths = d >= 2 && nt >= d;
  Eigen::VectorXd noise_var(nt);
  for (int t = 0; t < nt; ++t) noise_var[t] = m.noise[t] * m.noise[t];
  Eigen::VectorXd theta;
  AffineModel model;
  if (r->independent_strengths) {
    theta = FindIndependentRoot(o, box, &st, r, &model);
    const double n = static_cast<double>(NearPoints(st, theta, 0.04, d + 2).size());
    r->strength_sensitivity = model.B;
    r->strength_test_sd = (model.sd.array().square() * (1.0 + 1.0 / n) + noise_var.array()).sqrt();
    r->strength_cov = RootCovariance(model.B, r->strength_test_sd.array().square());
    r->strength_log_factors = theta;
    r->strength_log_factor = theta.mean();
    r->strength_log_error = std::sqrt(r->strength_cov.diagonal().maxCoeff());
  } else {
    double half = 0.02;
    const double root = FindCommonRoot(o, box.lo.maxCoeff(), box.hi.minCoeff(), &st, r, &half);
    theta = Eigen::VectorXd::Constant(1, root);
    // Error of the root: the line's scatter (model roughness) over the points used plus the
    // noise of the measured peaks (of the mean of the tests' g), both in ln P, over the slope.
    const double peak_var = noise_var.sum() / (nt * nt);
    r->peak_noise = std::sqrt(peak_var);
    const double var_g = r->roughness * r->roughness / std::max(1, r->strength_points) +
                         r->roughness * r->roughness + peak_var;
    r->strength_log_factor = root;
    r->strength_log_error = std::sqrt(var_g) / std::max(r->strength_slope, 1e-12);
    r->strength_log_factors = Eigen::VectorXd::Constant(d, root);
    r->strength_cov = Eigen::MatrixXd::Constant(d, d, r->strength_log_error * r->strength_log_error);
    // Each test's own line through the same points: what it alone says about the factor, the
    // same sensitivity for every strength (they move together).
    model = FitAffine(st, NearPoints(st, theta, 2.0 * half, 3));
    r->strength_sensitivity = model.B * Eigen::RowVectorXd::Ones(d);
    r->strength_test_sd = (model.sd.array().square() + noise_var.array()).sqrt();
  }
  ReportBounds(o, st, box, r->strength_log_factors, !r->independent_strengths, r);
  r->fitted = st.ParamsAt(theta);
}

}  // namespace bpm

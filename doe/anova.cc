#include "doe/anova.h"

#include <cmath>
#include <map>

#include "doe/fdist.h"
#include "util/error.h"

namespace bpm::doe {
namespace {

void SetF(AnovaRow* row, double ms_error, int df_error) {
  row->ms = row->ss / row->df;
  if (ms_error > 0.0 && df_error > 0) {
    row->f = row->ms / ms_error;
    row->p = FSurvival(row->f, row->df, df_error);
  }
}

std::vector<AnovaRow> PartialRows(const Fit& full, const Eigen::MatrixXd& coded,
                                  const Eigen::VectorXd& y, const std::string& where) {
  // Type III: SS(term | all other terms) = SS_res(model without term) - SS_res(model)
  // (the extra-sum-of-squares test of Montgomery 2013, ch. 10, tests on individual coefficients).
  std::vector<AnovaRow> rows;
  for (int j = 1; j < full.p; ++j) {
    const Fit reduced = FitLeastSquares(full.model.Without(j), coded, y, where);
    rows.push_back({full.model.TermName(j), reduced.ss_residual - full.ss_residual, 1});
  }
  return rows;
}

std::vector<AnovaRow> SequentialRows(const Fit& full, const Eigen::MatrixXd& coded,
                                     const Eigen::VectorXd& y, double ss_total,
                                     const std::string& where) {
  // Type I: each term's reduction of the residual when added after the terms before it.
  std::vector<AnovaRow> rows;
  Model growing = full.model;
  growing.terms.resize(1);
  double previous = ss_total;
  for (int j = 1; j < full.p; ++j) {
    growing.terms.push_back(full.model.terms[j]);
    const double ss_res = FitLeastSquares(growing, coded, y, where).ss_residual;
    rows.push_back({full.model.TermName(j), previous - ss_res, 1});
    previous = ss_res;
  }
  return rows;
}

std::vector<Coefficient> Coefficients(const Fit& fit, const Eigen::MatrixXd& coded, double ms_res,
                                      int df_res) {
  const double t = df_res > 0 ? TCritical(0.05, df_res) : kNaN;
  const Eigen::MatrixXd X = ModelMatrix(fit.model, coded);
  std::vector<Coefficient> out;
  for (int j = 0; j < fit.p; ++j) {
    Coefficient c;
    c.term = fit.model.TermName(j);
    c.estimate = fit.coef(j);
    c.std_error = std::sqrt(ms_res * fit.xtx_inverse(j, j));
    c.ci_low = c.estimate - t * c.std_error;
    c.ci_high = c.estimate + t * c.std_error;
    if (!fit.model.terms[j].IsIntercept()) {
      // VIF_j = (X'X)^-1_jj * sum_i (x_ij - mean_j)^2 (Myers et al. 2016, ch. 2,
      // multicollinearity).
      const double centred = (X.col(j).array() - X.col(j).mean()).square().sum();
      c.vif = fit.xtx_inverse(j, j) * centred;
    }
    out.push_back(c);
  }
  return out;
}

FitStatistics Statistics(const Fit& fit, const Eigen::VectorXd& y, double ss_total, double ms_res,
                         int df_res) {
  FitStatistics s;
  const double n = fit.n;
  s.mean = y.mean();
  s.std_dev = std::sqrt(ms_res);
  s.cv_percent = 100.0 * s.std_dev / s.mean;
  s.r2 = 1.0 - fit.ss_residual / ss_total;
  s.adj_r2 = 1.0 - ms_res / (ss_total / (n - 1.0));
  if (fit.leverage.maxCoeff() < 1.0 - 1e-10) {
    // PRESS = sum (e_i / (1 - h_ii))^2: the leave-one-out residuals (Myers et al. 2016, ch. 2,
    // PRESS).
    s.press = (fit.residual.array() / (1.0 - fit.leverage.array())).square().sum();
    s.pred_r2 = 1.0 - s.press / ss_total;
  }
  // Design-Expert's adequate precision: range of the predictions at the design points over the
  // root of their mean variance, mean V(yhat) = p sigma^2 / n (sum of leverages = p).
  const double mean_var = fit.p * ms_res / n;
  s.adeq_precision = (fit.fitted.maxCoeff() - fit.fitted.minCoeff()) / std::sqrt(mean_var);
  return s;
}

}  // namespace

AnovaRow PureError(const Eigen::MatrixXd& coded, const Eigen::VectorXd& y) {
  std::map<std::vector<long long>, std::vector<double>> groups;
  for (Eigen::Index i = 0; i < coded.rows(); ++i) {
    std::vector<long long> key;  // settings equal to 1e-9 coded units are one setting
    for (Eigen::Index f = 0; f < coded.cols(); ++f) key.push_back(std::llround(coded(i, f) * 1e9));
    groups[key].push_back(y(i));
  }
  AnovaRow row{"Pure Error", 0.0, 0};
  for (const auto& [key, values] : groups) {
    double mean = 0.0;
    for (double v : values) mean += v / values.size();
    for (double v : values) row.ss += (v - mean) * (v - mean);
    row.df += static_cast<int>(values.size()) - 1;
  }
  return row;
}

std::vector<const AnovaRow*> Anova::Rows() const {
  std::vector<const AnovaRow*> rows{&model};
  for (const AnovaRow& r : terms) rows.push_back(&r);
  rows.push_back(&residual);
  if (has_pure_error) rows.insert(rows.end(), {&lack_of_fit, &pure_error});
  rows.push_back(&total);
  return rows;
}

const AnovaRow* Anova::Find(const std::string& source) const {
  for (const AnovaRow* row : {&model, &residual, &lack_of_fit, &pure_error, &total}) {
    if (row->source == source) return row;
  }
  const int j = fit.model.Find(source);
  if (j > 0) return &terms.at(j - 1);
  return nullptr;
}

Anova ComputeAnova(const Model& model, const Eigen::MatrixXd& coded, const Eigen::VectorXd& y,
                   const std::string& response, const std::string& where) {
  Anova a;
  a.response = response;
  a.fit = FitLeastSquares(model, coded, y, where);
  const int n = a.fit.n, p = a.fit.p;
  const double ss_total = (y.array() - y.mean()).square().sum();
  a.total = {"Cor Total", ss_total, n - 1};
  a.residual = {"Residual", a.fit.ss_residual, n - p};
  a.residual.ms = a.residual.ss / a.residual.df;
  const double ms_res = a.residual.ms;
  a.model = {"Model", ss_total - a.fit.ss_residual, p - 1};
  SetF(&a.model, ms_res, n - p);
  a.terms = PartialRows(a.fit, coded, y, where);
  for (auto& row : a.terms) SetF(&row, ms_res, n - p);
  a.sequential = SequentialRows(a.fit, coded, y, ss_total, where);
  for (auto& row : a.sequential) SetF(&row, ms_res, n - p);
  a.pure_error = PureError(coded, y);
  a.lack_of_fit = {"Lack of Fit", a.fit.ss_residual - a.pure_error.ss, n - p - a.pure_error.df};
  a.has_pure_error = a.pure_error.df > 0 && a.lack_of_fit.df > 0;
  if (a.has_pure_error) {
    a.pure_error.ms = a.pure_error.ss / a.pure_error.df;
    SetF(&a.lack_of_fit, a.pure_error.ms,
         a.pure_error.df);  // F = MS_LOF / MS_PE (Montgomery 2013, ch. 11)
  }
  a.coefficients = Coefficients(a.fit, coded, ms_res, n - p);
  a.stats = Statistics(a.fit, y, ss_total, ms_res, n - p);
  return a;
}

Model DropTerms(const Model& model, const std::vector<std::string>& names, std::string* warning) {
  Model m = model;
  for (const auto& name : names) {
    const int j = m.Find(name);
    if (j < 0) ThrowInput("term '" + name + "' is not in the model");
    if (j == 0) ThrowInput("the intercept cannot be dropped");
    m = m.Without(j);
  }
  std::string missing;
  if (warning) *warning = m.IsHierarchical(&missing) ? "" : "model is not hierarchical: " + missing;
  return m;
}

Model BackwardEliminate(const Model& model, const Eigen::MatrixXd& coded, const Eigen::VectorXd& y,
                        double alpha, const std::string& where, std::vector<std::string>* steps) {
  Model m = model;
  while (m.Size() > 1) {
    const Anova a = ComputeAnova(m, coded, y, "", where);
    int worst = -1;
    for (int j = 1; j < m.Size(); ++j) {
      if (!m.IsRemovable(j) || std::isnan(a.terms[j - 1].p)) continue;
      if (worst < 0 || a.terms[j - 1].p > a.terms[worst - 1].p) worst = j;
    }
    if (worst < 0 || a.terms[worst - 1].p <= alpha) break;
    if (steps) {
      char line[160];
      std::snprintf(line, sizeof line, "removed %s (p = %.4f > %.4g)", m.TermName(worst).c_str(),
                    a.terms[worst - 1].p, alpha);
      steps->push_back(line);
    }
    m = m.Without(worst);
  }
  return m;
}

}  // namespace bpm::doe

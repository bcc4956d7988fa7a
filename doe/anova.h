// Analysis of variance of a fitted response-surface model, laid out as Design-Expert prints it:
// per term partial (Type III) sums of squares, the model, the residual split into lack of fit
// and pure error, the corrected total, and the fit statistics (R^2, adjusted and predicted R^2,
// adequate precision, C.V. %, std dev, PRESS). Also model reduction: dropping named terms and
// backward elimination that keeps the model hierarchical.
//
// Sources: Montgomery, "Design and Analysis of Experiments", 8th ed. (2013), ch. 10 (extra sum of
// squares, tests on groups of coefficients) and ch. 11 (lack of fit against pure error from
// replicated points); Myers, Montgomery, Anderson-Cook, "Response Surface Methodology", 4th ed.
// (2016), ch. 2 (PRESS, predicted R^2, VIF); Stat-Ease, Design-Expert 10 help, "ANOVA output"
// (adequate precision, C.V. %, "maintain hierarchy").
#pragma once

#include <Eigen/Dense>
#include <limits>
#include <string>
#include <vector>

#include "doe/model.h"

namespace bpm::doe {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct AnovaRow {
  std::string source;  // "Model", a term name, "Residual", "Lack of Fit", "Pure Error", "Cor Total"
  double ss = 0.0;     // sum of squares
  int df = 0;          // degrees of freedom
  double ms = kNaN;    // mean square ss/df (NaN for the total)
  double f = kNaN;     // F value (NaN where none is formed)
  double p = kNaN;     // P(F > f)
};

struct FitStatistics {
  double std_dev = 0.0;         // sqrt(MS residual)
  double mean = 0.0;            // mean response
  double cv_percent = 0.0;      // 100 std_dev / mean
  double r2 = 0.0;              // 1 - SS_res / SS_total
  double adj_r2 = 0.0;          // 1 - MS_res / (SS_total / (n - 1))
  double pred_r2 = kNaN;        // 1 - PRESS / SS_total (NaN when a run has leverage 1)
  double press = kNaN;          // sum (e_i / (1 - h_ii))^2
  double adeq_precision = 0.0;  // (max yhat - min yhat) / sqrt(p MS_res / n)
};

struct Coefficient {
  std::string term;
  double estimate = 0.0;   // coded units
  double std_error = 0.0;  // sqrt(MS_res (X'X)^-1_jj)
  double ci_low = 0.0;     // 95 % confidence interval
  double ci_high = 0.0;
  double vif = kNaN;  // variance inflation factor (NaN for the intercept)
};

struct Anova {
  std::string response;
  Fit fit;
  std::vector<Coefficient> coefficients;
  AnovaRow model;
  std::vector<AnovaRow> terms;       // partial (Type III) SS, F against MS residual
  std::vector<AnovaRow> sequential;  // sequential (Type I) SS in model order
  AnovaRow residual;
  bool has_pure_error = false;  // replicated settings exist and lack of fit is testable
  AnovaRow lack_of_fit;
  AnovaRow pure_error;
  AnovaRow total;  // corrected total
  FitStatistics stats;

  // The row of a source by name ("Model", "X1*X3", "Lack of Fit" ...), or nullptr.
  const AnovaRow* Find(const std::string& source) const;
  // The rows as the table prints them: model, terms, residual, lack of fit and pure error (when
  // testable), total.
  std::vector<const AnovaRow*> Rows() const;
};

// Fits the model and builds the table. coded: one row per run; y: the response. `where` prefixes
// input errors (the file name). Throws kInput when the model cannot be fitted.
Anova ComputeAnova(const Model& model, const Eigen::MatrixXd& coded, const Eigen::VectorXd& y,
                   const std::string& response, const std::string& where);

// Pure error: the scatter of runs at identical factor settings. Sets ss and df.
AnovaRow PureError(const Eigen::MatrixXd& coded, const Eigen::VectorXd& y);

// Removes named terms (names as Model::Find accepts). Throws kInput for an unknown term or the
// intercept. The result may be non-hierarchical; *warning then says which term is missing.
Model DropTerms(const Model& model, const std::vector<std::string>& names, std::string* warning);

// Backward elimination: repeatedly removes the removable term (one that divides no other term)
// with the largest partial-F p-value while that p-value exceeds alpha. *steps gets one line per
// removal. Montgomery (2013) ch. 10 (backward elimination) with the hierarchy rule of
// Design-Expert's "maintain hierarchy".
Model BackwardEliminate(const Model& model, const Eigen::MatrixXd& coded, const Eigen::VectorXd& y,
                        double alpha, const std::string& where, std::vector<std::string>* steps);

}  // namespace bpm::doe

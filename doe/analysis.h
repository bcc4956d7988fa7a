// `bpmcal doe analyze` as a library call: read a results table, fit the full quadratic model of
// each response, optionally reduce it, build the ANOVA, compare with a published ANOVA table, and
// optimise the desirability of the goals. doe_report.h writes what this computes.
//
// The factors are read from coded columns: NAME_coded when the table has it (a plan written by
// `doe plan`, whose NAME column then gives the natural units), otherwise a column NAME holding
// coded values (the paper's Table 4: X1, X2, X3). Natural units come from a coding table when
// given (experiments_data/table3_factor_coding.csv), else from the NAME columns, else coded.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "doe/anova.h"
#include "doe/desirability.h"
#include "doe/factor.h"
#include "doe/optimize.h"
#include "doe/published.h"

namespace bpm::doe {

struct AnalyzeOptions {
  std::vector<std::string> responses;   // response columns to analyse (required)
  std::vector<std::string> factors;     // factor names; empty: every NAME_coded column, or
                                        // else the columns X1, X2, ...
  std::string coding_file;              // optional coding table (natural units, levels)
  // Gives a long name and unit to a factor the input leaves bare (no coding table: a plan's
  // columns carry names only); the caller knows what its names mean (`doe run`'s discharge
  // factors, apps/bpmcal/cmd_doe.cc). Unset: bare factors keep their coded names.
  std::function<void(Factor*)> describe_factor;
  std::vector<Goal> goals;              // optional desirability goals
  bool reduce = false;                  // backward elimination keeping hierarchy
  double alpha = 0.05;                  // p above which a term leaves (with reduce)
  std::vector<std::string> drop_terms;  // terms removed by name before any elimination
  double coded_limit = 1.0;             // largest |coded| accepted (a rotatable CCD: alpha)
  std::string published_anova_file;     // optional published ANOVA to check
  BoxOptimizeOptions optimizer;         // desirability search

  bool IsValid(std::string* error) const;
};

struct ResponseAnalysis {
  std::string name;
  Anova full;                                // full quadratic model
  std::optional<Anova> reduced;              // after drop_terms and/or elimination
  std::vector<std::string> reduction_steps;  // one line per removed term
  std::string reduction_warning;             // non-empty when the reduced model is not hierarchical
  std::vector<Disagreement> disagreements;   // with the published table, for the full model

  const Anova& Final() const { return reduced ? *reduced : full; }
};

struct DoeData {
  std::string file;
  std::vector<Factor> factors;
  Eigen::MatrixXd coded;  // runs x factors
  std::vector<std::string> response_names;
  std::vector<Eigen::VectorXd> responses;  // one vector per response
};

struct Analysis {
  DoeData data;
  std::vector<ResponseAnalysis> responses;
  std::optional<DesirabilityResult> optimum;  // when goals were given
};

// Reads and checks the table: missing columns, non-numeric cells, coded values outside
// [-coded_limit, coded_limit] or off a categorical factor's levels, too few runs. Throws kInput
// naming file, line and column.
DoeData LoadDoeData(const std::string& path, const AnalyzeOptions& options);

// LoadDoeData, then everything else.
Analysis Analyze(const std::string& path, const AnalyzeOptions& options);

}  // namespace bpm::doe

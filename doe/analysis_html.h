// report.html of `bpmcal doe analyze`: one self-contained page (util/html_report.h) with the
// command line, the data and its factors, per response the verdict (is the model significant,
// does it lack fit), the fit statistics, the ANOVA table (partial sums of squares, lack of fit
// against pure error), the coefficients and the coded equation, the reduced model when there is
// one, the disagreements with a published table, the response-surface plots inlined, and the
// desirability optimum.
#pragma once

#include <string>
#include <vector>

#include "doe/analysis.h"
#include "doe/surface_plots.h"

namespace bpm::doe {

// One line: whether the model explains the response (model p <= 0.05) and, with replicated
// runs, whether it lacks fit (lack-of-fit p <= 0.05).
std::string ModelVerdict(const Anova& anova);

// `plots` as SurfacePlots(analysis) gives them; command_line is argv as recorded (empty: not
// known).
std::string AnalysisHtml(const Analysis& analysis, const std::vector<SurfacePlot>& plots,
                         const std::vector<std::string>& command_line);

}  // namespace bpm::doe

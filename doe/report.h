// What `bpmcal doe analyze` writes into its output folder, from an Analysis (doe_analysis.h):
//   anova.json    every number: coefficients, ANOVA rows (partial and sequential SS), fit
//                 statistics, reduced models, disagreements with a published table
//   anova.md      the same as tables a person can read, Design-Expert's layout
//   optimum.json  the desirability optimum, continuous and per categorical level (with goals)
//   contour_<response>_<A>_<B>.svg  the response over each pair of factors (surface_plots.h),
//                 with .png and .pdf beside it
//   report.html   all of it on one self-contained page, with the command line (analysis_html.h)
// All files are written atomically.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "doe/analysis.h"

namespace bpm::doe {

nlohmann::json AnovaJson(const Analysis& analysis);
std::string AnovaMarkdown(const Analysis& analysis);
nlohmann::json OptimumJson(const Analysis& analysis);

// The fitted equation in coded factors, e.g. "Y1 = 8.10 - 1.20 X1 + ...", with `digits`
// significant digits per coefficient.
std::string CodedEquation(const Anova& anova, int digits);

// Writes the files above; returns their paths. command_line (argv as recorded) goes into
// report.html. Throws kIo.
std::vector<std::filesystem::path> WriteAnalysis(const Analysis& analysis,
                                                 const std::filesystem::path& dir,
                                                 const std::vector<std::string>& command_line = {});

// A few lines for the terminal: per response R^2 and model p, disagreements, the optimum.
std::string AnalysisBrief(const Analysis& analysis);

}  // namespace bpm::doe

#include "doe/report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "doe/analysis_html.h"
#include "doe/anova_text.h"
#include "doe/surface_plots.h"
#include "util/atomic_file.h"
#include "util/version.h"

namespace bpm::doe {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json RowJson(const AnovaRow& r) {
  return {{"source", r.source}, {"sum_of_squares", r.ss},
          {"df", r.df},         {"mean_square", r.ms},
          {"F", r.f},           {"p", r.p}};
}

json StatsJson(const FitStatistics& s) {
  return {{"std_dev", s.std_dev},       {"mean", s.mean},
          {"cv_percent", s.cv_percent}, {"r2", s.r2},
          {"adj_r2", s.adj_r2},         {"pred_r2", s.pred_r2},
          {"press", s.press},           {"adeq_precision", s.adeq_precision}};
}

json ModelJson(const Anova& a) {
  json j;
  for (const auto& c : a.coefficients) {
    j["coefficients"].push_back({{"term", c.term},
                                 {"estimate", c.estimate},
                                 {"std_error", c.std_error},
                                 {"ci95_low", c.ci_low},
                                 {"ci95_high", c.ci_high},
                                 {"vif", c.vif}});
  }
  j["equation_coded"] = CodedEquation(a, 4);
  j["anova"].push_back(RowJson(a.model));
  for (const auto& r : a.terms) j["anova"].push_back(RowJson(r));
  j["anova"].push_back(RowJson(a.residual));
  if (a.has_pure_error) {
    j["anova"].push_back(RowJson(a.lack_of_fit));
    j["anova"].push_back(RowJson(a.pure_error));
  }
  j["anova"].push_back(RowJson(a.total));
  for (const auto& r : a.sequential) j["sequential_type1"].push_back(RowJson(r));
  j["statistics"] = StatsJson(a.stats);
  j["sum_of_squares_type"] = "partial (Type III)";
  return j;
}

std::string MarkdownAnova(const Anova& a) {
  std::ostringstream md;
  md << "| Source | Sum of squares | df | Mean square | F value | p-value | |\n"
     << "|---|---:|---:|---:|---:|---:|---|\n";
  auto row = [&](const AnovaRow& r) {
    md << "| " << r.source << " | " << Sig(r.ss) << " | " << r.df << " | " << Sig(r.ms) << " | "
       << FText(r.f) << " | " << PText(r.p) << " | " << Stars(r.p) << " |\n";
  };
  for (const AnovaRow* r : a.Rows()) row(*r);
  const auto& s = a.stats;
  md << "\n| Std. dev. | Mean | C.V. % | R² | Adjusted R² | Predicted R² | Adeq precision | PRESS "
        "|\n"
     << "|---:|---:|---:|---:|---:|---:|---:|---:|\n| " << Sig(s.std_dev) << " | " << Sig(s.mean)
     << " | " << Sig(s.cv_percent) << " | " << Fmt("%.4f", s.r2) << " | " << Fmt("%.4f", s.adj_r2)
     << " | " << Fmt("%.4f", s.pred_r2) << " | " << Fmt("%.3f", s.adeq_precision) << " | "
     << Sig(s.press)
     << " |\n\n| Term | Coefficient (coded) | Std. error | 95 % CI low | 95 % CI high | VIF |\n"
     << "|---|---:|---:|---:|---:|---:|\n";
  for (const auto& c : a.coefficients) {
    md << "| " << c.term << " | " << Sig(c.estimate) << " | " << Sig(c.std_error) << " | "
       << Sig(c.ci_low) << " | " << Sig(c.ci_high) << " | " << Fmt("%.3f", c.vif) << " |\n";
  }
  md << "\n`" << CodedEquation(a, 4) << "`\n";
  return md.str();
}

json SolutionJson(const Analysis& a, const DesirabilitySolution& s,
                  const std::vector<Goal>& goals) {
  json j{{"mode", s.mode}, {"desirability", s.overall}};
  for (std::size_t f = 0; f < a.data.factors.size(); ++f) {
    const Factor& factor = a.data.factors[f];
    json fj{{"coded", s.coded(f)}, {"natural", factor.NaturalText(s.coded(f))}};
    if (!factor.unit.empty()) fj["unit"] = factor.unit;
    if (!factor.categorical()) fj["natural_value"] = factor.ToNatural(s.coded(f));
    j["factors"][factor.name] = fj;
  }
  for (std::size_t i = 0; i < goals.size(); ++i) {
    j["responses"][goals[i].response] = {{"predicted", s.predicted[i]},
                                         {"desirability", s.desirability[i]}};
  }
  return j;
}

}  // namespace

std::string CodedEquation(const Anova& a, int digits) {
  std::string eq = a.response + " =";
  for (const auto& c : a.coefficients) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, std::abs(c.estimate));
    const bool first = &c == &a.coefficients.front();
    eq += first ? (c.estimate < 0 ? " -" : " ") : (c.estimate < 0 ? " - " : " + ");
    eq += buf;
    if (!first) eq += " " + c.term;
  }
  return eq;
}

json AnovaJson(const Analysis& a) {
  json j{{"bpmcal_version", kVersion}, {"input", a.data.file}};
  for (const auto& f : a.data.factors) {
    json fj{{"name", f.name}, {"kind", f.categorical() ? "categorical" : "continuous"}};
    if (f.categorical()) {
      fj["levels"] = f.labels;
    } else {
      fj["low"] = f.low;
      fj["high"] = f.high;
    }
    if (!f.unit.empty()) fj["unit"] = f.unit;
    j["factors"].push_back(fj);
  }
  for (const auto& r : a.responses) {
    json rj{{"response", r.name}, {"full_quadratic", ModelJson(r.full)}};
    if (r.reduced) {
      rj["reduced"] = ModelJson(*r.reduced);
      rj["reduced"]["steps"] = r.reduction_steps;
      if (!r.reduction_warning.empty()) rj["reduced"]["warning"] = r.reduction_warning;
    }
    for (const auto& d : r.disagreements) {
      rj["published_disagreements"].push_back({{"source", d.source},
                                               {"quantity", d.quantity},
                                               {"printed", d.printed},
                                               {"computed", d.computed},
                                               {"kind", d.kind},
                                               {"note", d.note},
                                               {"line", d.line}});
    }
    j["responses"].push_back(rj);
  }
  return j;
}

std::string AnovaMarkdown(const Analysis& a) {
  std::ostringstream md;
  md << "# ANOVA of " << a.data.file << "\n\n"
     << a.data.coded.rows()
     << " runs. Sums of squares are partial (Type III); F against the residual mean square, lack "
        "of fit against pure error (replicated settings). ** p <= 0.01, * p <= 0.05.\n";
  for (const auto& r : a.responses) {
    md << "\n## " << r.name << ": full quadratic model\n\n" << MarkdownAnova(r.full);
    if (!r.disagreements.empty()) {
      md << "\n### Where the published table disagrees with these data\n\n";
      for (const auto& d : r.disagreements) md << "- " << d.Describe() << "\n";
    }
    if (r.reduced) {
      md << "\n## " << r.name << ": reduced model\n\n";
      for (const auto& s : r.reduction_steps) md << "- " << s << "\n";
      if (!r.reduction_warning.empty()) md << "- warning: " << r.reduction_warning << "\n";
      md << "\n" << MarkdownAnova(*r.reduced);
    }
  }
  return md.str();
}

json OptimumJson(const Analysis& a) {
  if (!a.optimum) return json::object();
  const DesirabilityResult& o = *a.optimum;
  json j;
  for (const auto& g : o.goals) {
    json gj{{"response", g.response}, {"goal", GoalName(g.kind)}, {"low", g.low},
            {"high", g.high},         {"weight", g.weight},       {"importance", g.importance}};
    if (g.kind == GoalKind::kTarget) {
      gj["target"] = g.target;
      gj["weight_high"] = g.weight_high;
    }
    j["goals"].push_back(gj);
  }
  j["continuous"] = SolutionJson(a, o.continuous, o.goals);
  j["continuous_rounded"] = SolutionJson(a, o.continuous_rounded, o.goals);
  for (const auto& s : o.per_level) j["per_level"].push_back(SolutionJson(a, s, o.goals));
  if (o.best_level >= 0) j["best_per_level"] = SolutionJson(a, o.per_level[o.best_level], o.goals);
  return j;
}

std::vector<fs::path> WriteAnalysis(const Analysis& a, const fs::path& dir,
                                   const std::vector<std::string>& command_line) {
  fs::create_directories(dir);
  std::vector<fs::path> paths{dir / "anova.json", dir / "anova.md"};
  WriteTextAtomically(paths[0], AnovaJson(a).dump(2) + "\n");
  WriteTextAtomically(paths[1], AnovaMarkdown(a));
  if (a.optimum) {
    paths.push_back(dir / "optimum.json");
    WriteTextAtomically(paths.back(), OptimumJson(a).dump(2) + "\n");
  }
  const std::vector<SurfacePlot> plots = SurfacePlots(a);
  for (const auto& p : WriteSurfacePlots(plots, dir)) paths.push_back(p);
  paths.push_back(dir / "report.html");
  WriteTextAtomically(paths.back(), AnalysisHtml(a, plots, command_line));
  return paths;
}

std::string AnalysisBrief(const Analysis& a) {
  std::ostringstream s;
  for (const auto& r : a.responses) {
    const Anova& f = r.Final();
    s << r.name << ": R2 " << Fmt("%.4f", f.stats.r2) << ", adj R2 " << Fmt("%.4f", f.stats.adj_r2)
      << ", pred R2 " << Fmt("%.4f", f.stats.pred_r2) << ", model p " << PText(f.model.p)
      << (f.has_pure_error ? ", lack of fit p " + PText(f.lack_of_fit.p) : "") << "\n  "
      << CodedEquation(f, 4) << "\n";
    for (const auto& d : r.disagreements) s << "  published table: " << d.Describe() << "\n";
  }
  if (a.optimum) {
    auto line = [&](const DesirabilitySolution& sol) {
      s << "optimum (" << sol.mode << "): D = " << Fmt("%.4f", sol.overall);
      for (std::size_t f = 0; f < a.data.factors.size(); ++f) {
        s << ", " << a.data.factors[f].name << " = " << a.data.factors[f].NaturalText(sol.coded(f));
      }
      for (std::size_t i = 0; i < a.optimum->goals.size(); ++i) {
        s << ", " << a.optimum->goals[i].response << " = " << Fmt("%.3f", sol.predicted[i]);
      }
      s << "\n";
    };
    line(a.optimum->continuous);
    if (a.optimum->best_level >= 0) line(a.optimum->per_level[a.optimum->best_level]);
  }
  return s.str();
}

}  // namespace bpm::doe

#include "doe/analysis_html.h"

#include "doe/anova_text.h"
#include "doe/report.h"
#include "util/html_report.h"
#include "util/manifest.h"
#include "util/version.h"

namespace bpm::doe {
namespace {

constexpr double kAlpha = 0.05;

html::Table FactorTable(const std::vector<Factor>& factors) {
  html::Table t;
  t.caption = "Factors";
  t.header = {"factor", "name", "unit", "kind", "coded -1", "coded +1", "levels"};
  for (const Factor& f : factors) {
    std::string levels;
    for (const auto& l : f.labels) levels += (levels.empty() ? "" : ", ") + l;
    t.rows.push_back({f.name, f.description, f.unit, f.categorical() ? "categorical" : "continuous",
                      f.categorical() ? "" : Sig(f.low), f.categorical() ? "" : Sig(f.high),
                      levels});
  }
  return t;
}

html::Table AnovaTable(const Anova& a, const std::string& caption) {
  html::Table t;
  t.caption = caption;
  t.header = {"source", "sum of squares", "df", "mean square", "F value", "p-value", ""};
  auto row = [&](const AnovaRow& r) {
    t.rows.push_back(
        {r.source, Sig(r.ss), std::to_string(r.df), Sig(r.ms), FText(r.f), PText(r.p), Stars(r.p)});
  };
  for (const AnovaRow* r : a.Rows()) row(*r);
  return t;
}

html::Table StatisticsTable(const Anova& a) {
  const FitStatistics& s = a.stats;
  html::Table t;
  t.caption = "Fit statistics";
  t.header = {"std. dev.",   "mean",         "C.V. %",          "R²",
              "adjusted R²", "predicted R²", "adeq. precision", "PRESS"};
  t.rows.push_back({Sig(s.std_dev), Sig(s.mean), Sig(s.cv_percent), Fmt("%.4f", s.r2),
                    Fmt("%.4f", s.adj_r2), Fmt("%.4f", s.pred_r2), Fmt("%.3f", s.adeq_precision),
                    Sig(s.press)});
  return t;
}

html::Table CoefficientTable(const Anova& a) {
  html::Table t;
  t.caption = "Coefficients (coded factors)";
  t.header = {"term", "coefficient", "std. error", "95 % CI low", "95 % CI high", "VIF"};
  for (const auto& c : a.coefficients)
    t.rows.push_back({c.term, Sig(c.estimate), Sig(c.std_error), Sig(c.ci_low), Sig(c.ci_high),
                      Fmt("%.3f", c.vif)});
  return t;
}

void AddModel(html::Document& doc, const Anova& a, const std::string& what) {
  doc.Paragraph(
      ModelVerdict(a),
      a.model.p <= kAlpha && !(a.has_pure_error && a.lack_of_fit.p <= kAlpha) ? "good" : "bad");
  doc.AddTable(StatisticsTable(a));
  doc.AddTable(
      AnovaTable(a, "ANOVA, " + what + " (partial sums of squares; ** p <= 0.01, * p <= 0.05)"));
  doc.AddTable(CoefficientTable(a));
  doc.Preformatted(CodedEquation(a, 4));
}

void AddOptimum(html::Document& doc, const Analysis& a) {
  const DesirabilityResult& o = *a.optimum;
  html::Table t;
  t.caption = "Desirability optimum";
  t.header = {"solution", "D"};
  for (const auto& f : a.data.factors) t.header.push_back(f.name);
  for (const auto& g : o.goals) t.header.push_back(g.response + " (" + GoalName(g.kind) + ")");
  auto row = [&](const DesirabilitySolution& s) {
    std::vector<std::string> cells{s.mode, Fmt("%.4f", s.overall)};
    for (std::size_t f = 0; f < a.data.factors.size(); ++f)
      cells.push_back(a.data.factors[f].NaturalText(s.coded(static_cast<Eigen::Index>(f))));
    for (double p : s.predicted) cells.push_back(Fmt("%.4g", p));
    t.rows.push_back(cells);
  };
  row(o.continuous);
  row(o.continuous_rounded);
  for (const auto& s : o.per_level) row(s);
  doc.Heading(2, "Optimum");
  doc.AddTable(t);
}

}  // namespace

std::string ModelVerdict(const Anova& a) {
  std::string v = a.response + ": the model " +
                  (a.model.p <= kAlpha ? "is significant" : "is NOT significant") + " (model p " +
                  PText(a.model.p) + ", R² " + Fmt("%.4f", a.stats.r2) + ")";
  if (a.has_pure_error)
    v += a.lack_of_fit.p <= kAlpha
             ? "; it LACKS FIT (lack-of-fit p " + PText(a.lack_of_fit.p) + ")"
             : "; no significant lack of fit (p " + PText(a.lack_of_fit.p) + ")";
  else
    v += "; lack of fit not testable (no replicated runs)";
  return v;
}

std::string AnalysisHtml(const Analysis& a, const std::vector<SurfacePlot>& plots,
                         const std::vector<std::string>& command_line) {
  html::Document doc("Response-surface analysis");
  doc.Paragraph("bpmcal " + std::string(kVersion) + " " + kGitHash);
  doc.Heading(2, "Command line");
  doc.Preformatted(command_line.empty() ? "(not recorded)" : ShellQuoted(command_line));
  doc.Paragraph("Data: " + a.data.file + ", " + std::to_string(a.data.coded.rows()) + " runs.");
  doc.AddTable(FactorTable(a.data.factors));
  doc.Heading(2, "Verdicts");
  for (const auto& r : a.responses)
    doc.Paragraph(ModelVerdict(r.Final()), r.Final().model.p <= kAlpha ? "good" : "bad");
  for (const auto& r : a.responses) {
    doc.Heading(2, r.name + ": full quadratic model");
    AddModel(doc, r.full, "full quadratic model");
    if (!r.disagreements.empty()) {
      doc.Heading(3, "Where the published table disagrees with these data");
      for (const auto& d : r.disagreements) doc.Paragraph(d.Describe(), "bad");
    }
    if (r.reduced) {
      doc.Heading(2, r.name + ": reduced model");
      for (const auto& s : r.reduction_steps) doc.Paragraph(s);
      if (!r.reduction_warning.empty()) doc.Paragraph("warning: " + r.reduction_warning, "bad");
      AddModel(doc, *r.reduced, "reduced model");
    }
    bool first = true;
    for (const SurfacePlot& p : plots) {
      if (p.response != r.name) continue;
      if (first) doc.Heading(3, r.name + ": response surface");
      first = false;
      doc.Svg(p.svg, p.file_name);
    }
  }
  if (a.optimum) AddOptimum(doc, a);
  return doc.ToHtml();
}

}  // namespace bpm::doe

#include "doe/analysis.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>

#include "util/error.h"

namespace bpm::doe {
namespace {

const std::string kCodedSuffix = "_coded";

std::vector<std::string> DefaultFactorNames(const CsvTable& t) {
  std::vector<std::string> names;
  for (const auto& c : t.columns) {
    if (c.size() > kCodedSuffix.size() &&
        c.compare(c.size() - kCodedSuffix.size(), kCodedSuffix.size(), kCodedSuffix) == 0) {
      names.push_back(c.substr(0, c.size() - kCodedSuffix.size()));
    }
  }
  if (!names.empty()) return names;
  static const std::regex symbol("X[0-9]+");
  for (const auto& c : t.columns) {
    if (std::regex_match(c, symbol)) names.push_back(c);
  }
  if (names.empty()) {
    ThrowInputAt(t.file, t.header_line, "",
                 "no factor columns found (NAME_coded or X1, X2, ...); name them with --factors");
  }
  return names;
}

// A factor from a natural-units column beside its coded column, when there is one.
Factor InferFactor(const CsvTable& t, const std::string& name, int coded_col) {
  Factor f;
  f.name = name;
  const int nat = coded_col >= 0 && t.columns[coded_col] != name ? t.ColumnIndex(name) : -1;
  if (nat < 0) return f;  // natural = coded
  std::map<double, std::string> levels;
  bool numeric = true;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto [it, fresh] = levels.emplace(t.Number(r, coded_col), t.rows[r][nat]);
    if (!fresh && it->second != t.rows[r][nat]) {
      ThrowInputAt(t.file, t.lines[r], "column " + name,
                   "'" + t.rows[r][nat] + "' at coded " + FormatNumber(it->first) +
                       ", where an earlier row has '" + it->second + "'");
    }
    numeric = numeric && t.IsNumber(r, nat);
  }
  if (!numeric) {
    f.kind = FactorKind::kCategorical;
    for (const auto& [coded, label] : levels) f.labels.push_back(label);
    f.levels = static_cast<int>(f.labels.size());
    return f;
  }
  // Continuous: natural = a + b coded through the extreme rows.
  const auto lo = levels.begin(), hi = std::prev(levels.end());
  double nlo = 0, nhi = 0;
  ParseNumber(lo->second, &nlo);
  ParseNumber(hi->second, &nhi);
  if (lo->first == hi->first) return f;
  const double slope = (nhi - nlo) / (hi->first - lo->first);
  f.low = nlo + (-1.0 - lo->first) * slope;
  f.high = nlo + (1.0 - lo->first) * slope;
  f.levels = static_cast<int>(levels.size());
  return f;
}

void CheckCoded(const CsvTable& t, std::size_t r, int col, const Factor& f, double limit) {
  const double c = t.Number(r, col);
  const std::string field = "column " + t.columns[col];
  if (std::abs(c) > limit + 1e-9) {
    ThrowInputAt(t.file, t.lines[r], field,
                 "coded value " + FormatNumber(c) + " outside the coded range [-" +
                     FormatNumber(limit) + ", " + FormatNumber(limit) +
                     "] (a rotatable CCD needs --coded-limit ALPHA)");
  }
  if (f.categorical() && std::abs(f.LevelCoded(f.NearestLevel(c)) - c) > 1e-9) {
    ThrowInputAt(
        t.file, t.lines[r], field,
        "coded value " + FormatNumber(c) + " is not a level of categorical factor " + f.name);
  }
}

std::vector<Factor> ResolveFactors(const CsvTable& t, const std::vector<std::string>& names,
                                   const std::vector<int>& cols, const AnalyzeOptions& o) {
  const std::string& coding_file = o.coding_file;
  std::vector<Factor> coding;
  if (!coding_file.empty()) coding = FactorsFromCodingTable(ReadCsv(coding_file));
  std::vector<Factor> factors;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (coding_file.empty()) {
      factors.push_back(InferFactor(t, names[i], cols[i]));
      if (o.describe_factor) o.describe_factor(&factors.back());
      continue;
    }
    auto it = std::find_if(coding.begin(), coding.end(),
                           [&](const Factor& f) { return f.name == names[i]; });
    if (it == coding.end()) {
      ThrowInputAt(coding_file, 0, "",
                   "factor " + names[i] + " of " + t.file + " is not coded here");
    }
    factors.push_back(*it);
  }
  return factors;
}

ResponseAnalysis AnalyzeResponse(const DoeData& d, std::size_t i, const AnalyzeOptions& o,
                                 const std::vector<PublishedRow>& published) {
  ResponseAnalysis r;
  r.name = d.response_names[i];
  std::vector<std::string> names;
  for (const auto& f : d.factors) names.push_back(f.name);
  const Model full = FullQuadratic(names);
  r.full = ComputeAnova(full, d.coded, d.responses[i], r.name, d.file);
  r.disagreements = ComparePublishedAnova(r.full, published);
  if (!o.reduce && o.drop_terms.empty()) return r;
  Model m = DropTerms(full, o.drop_terms, &r.reduction_warning);
  for (const auto& t : o.drop_terms) r.reduction_steps.push_back("dropped " + t + " (by name)");
  if (o.reduce)
    m = BackwardEliminate(m, d.coded, d.responses[i], o.alpha, d.file, &r.reduction_steps);
  r.reduced = ComputeAnova(m, d.coded, d.responses[i], r.name, d.file);
  return r;
}

std::optional<DesirabilityResult> Optimize(const Analysis& a, const AnalyzeOptions& o) {
  if (o.goals.empty()) return std::nullopt;
  std::vector<Fit> fits;
  std::vector<Goal> goals = o.goals;
  for (auto& g : goals) {
    const auto it =
        std::find(a.data.response_names.begin(), a.data.response_names.end(), g.response);
    if (it == a.data.response_names.end()) {
      ThrowInput("goal " + g.response + ": not among the analysed responses (--responses)");
    }
    const std::size_t i = it - a.data.response_names.begin();
    FillLimitsFromData(&g, a.data.responses[i].minCoeff(), a.data.responses[i].maxCoeff());
    fits.push_back(a.responses[i].Final().fit);
  }
  return OptimizeDesirability(a.data.factors, fits, goals, o.optimizer);
}

}  // namespace

bool AnalyzeOptions::IsValid(std::string* error) const {
  if (responses.empty()) {
    *error = "name at least one response (--responses Y1,Y2)";
    return false;
  }
  if (!(alpha > 0.0 && alpha < 1.0)) {
    *error = "alpha must lie in (0, 1)";
    return false;
  }
  if (!(coded_limit >= 1.0)) {
    *error = "the coded limit must be at least 1";
    return false;
  }
  return optimizer.IsValid(error);
}

DoeData LoadDoeData(const std::string& path, const AnalyzeOptions& o) {
  std::string error;
  if (!o.IsValid(&error)) ThrowInput(error);
  const CsvTable t = ReadCsv(path);
  DoeData d;
  d.file = path;
  const std::vector<std::string> names = o.factors.empty() ? DefaultFactorNames(t) : o.factors;
  std::vector<int> cols;
  for (const auto& n : names) {
    const int coded = t.ColumnIndex(n + kCodedSuffix);
    cols.push_back(coded >= 0 ? coded : t.RequireColumn(n));
  }
  std::vector<int> rcols;
  for (const auto& n : o.responses) rcols.push_back(t.RequireColumn(n));
  if (t.rows.empty()) ThrowInputAt(path, t.header_line, "", "the table has a header but no runs");
  d.factors = ResolveFactors(t, names, cols, o);
  d.coded.resize(static_cast<Eigen::Index>(t.rows.size()), static_cast<Eigen::Index>(names.size()));
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    for (std::size_t f = 0; f < names.size(); ++f) {
      CheckCoded(t, r, cols[f], d.factors[f], o.coded_limit);
      d.coded(r, f) = t.Number(r, cols[f]);
    }
  }
  d.response_names = o.responses;
  for (int c : rcols) {
    const std::vector<double> v = t.NumberColumn(c);
    d.responses.emplace_back(Eigen::Map<const Eigen::VectorXd>(v.data(), v.size()));
  }
  const int p = FullQuadratic(names).Size();
  if (static_cast<int>(t.rows.size()) <= p) {
    ThrowInputAt(path, 0, "",
                 "too few runs for the full quadratic model in " + std::to_string(names.size()) +
                     " factors: " + std::to_string(t.rows.size()) + " runs, " + std::to_string(p) +
                     " terms, at least " + std::to_string(p + 1) + " runs needed");
  }
  return d;
}

Analysis Analyze(const std::string& path, const AnalyzeOptions& o) {
  Analysis a;
  a.data = LoadDoeData(path, o);
  std::vector<PublishedRow> published;
  if (!o.published_anova_file.empty())
    published = ReadPublishedAnova(ReadCsv(o.published_anova_file));
  for (std::size_t i = 0; i < a.data.responses.size(); ++i) {
    a.responses.push_back(AnalyzeResponse(a.data, i, o, published));
  }
  a.optimum = Optimize(a, o);
  return a;
}

}  // namespace bpm::doe

#include "calibration/fit/fit_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "calibration/fit/staged_fit.h"
#include "util/svg_plot.h"

namespace bpm {
namespace {

// Where the staged fit cut and measured one curve: sample indices into its force series.
struct CurveFeatures {
  StrengthFeature strength;
  std::size_t elastic_end = 0;  // first sample at or above elastic_fraction x P
};

CurveFeatures FeaturesOf(const CalibrationOptions& o, const ForceCurve& c) {
  CurveFeatures f;
  f.strength = FindStrengthFeature(c.force_N, std::max(1, o.peak_window), o.fracture_drop);
  f.elastic_end = c.force_N.empty() ? 0 : c.force_N.size() - 1;
  for (std::size_t k = 0; k < c.force_N.size(); ++k)
    if (c.force_N[k] >= o.elastic_fraction * f.strength.force) {
      f.elastic_end = k;
      break;
    }
  return f;
}

// The first fracture and the end of the elastic part of every measured curve, as two marker
// series (and, for a single curve, labelled vertical lines, which several curves would crowd).
void MarkFeatures(const CalibrationOptions& o, const CalibrationSummary& s, plot::Figure* fit) {
  std::vector<double> pt, pf, et, ef;
  bool all_fracture = true;
  for (const ForceCurve& c : s.measured) {
    if (c.force_N.empty()) continue;
    const CurveFeatures f = FeaturesOf(o, c);
    all_fracture = all_fracture && f.strength.fracture;
    pt.push_back(c.time_s[f.strength.index]);
    pf.push_back(f.strength.force);
    et.push_back(c.time_s[f.elastic_end]);
    ef.push_back(c.force_N[f.elastic_end]);
  }
  if (pt.empty()) return;
  char cut[96];
  std::snprintf(cut, sizeof cut, "end of the elastic part (%.0f %% of P)", 100 * o.elastic_fraction);
  const std::string strength = all_fracture ? "first fracture P" : "strength feature P";
  fit->AddSeries({strength, pt, pf, plot::Style::kMarkers, "#000000", false});
  fit->AddSeries({cut, et, ef, plot::Style::kMarkers, "#E69F00", false});
  if (pt.size() == 1) fit->AddVLine(pt[0], strength).AddVLine(et[0], "elastic cut");
}

// "sigma_c = 1.02e+06 Pa, s.e. 3.1e+04 (3.0 %)" per fitted parameter.
void ListValues(const CalibrationSummary& s, plot::Figure* fit) {
  fit->AddNote("fitted values (standard error):");
  for (const FittedParameter& p : s.parameters) {
    char line[200];
    if (std::isfinite(p.std_error))
      std::snprintf(line, sizeof line, "%s = %.4g %s, s.e. %.2g (%.1f %%)%s", Name(p.param),
                    p.value, Unit(p.param), p.std_error, 100 * std::abs(p.relative_error),
                    p.determined ? "" : ", not determined");
    else
      std::snprintf(line, sizeof line, "%s = %.4g %s, s.e. not estimable%s", Name(p.param),
                    p.value, Unit(p.param), p.determined ? "" : ", not determined");
    fit->AddNote(line);
  }
}

}  // namespace

std::string FitSvg(const CalibrationOptions& o, const CalibrationSummary& s) {
  plot::Figure fit("Calibration: measured vs fitted", "Time (s)", "Force (N)");
  plot::Figure res("Residuals", "Time (s)", "Simulated - measured (N)");
  for (std::size_t c = 0; c < s.measured.size(); ++c) {
    fit.AddSeries({s.measured[c].name + " (measured)", s.measured[c].time_s, s.measured[c].force_N,
                   plot::Style::kMarkers, "", false});
    if (c < s.simulated.size()) {
      fit.AddLine(s.measured[c].name + " (fitted)", s.simulated[c].time_s, s.simulated[c].force_N);
      std::vector<double> r;
      for (std::size_t k = 0; k < s.simulated[c].force_N.size(); ++k)
        r.push_back(s.simulated[c].force_N[k] - s.measured[c].force_N[k]);
      res.AddMarkers(s.measured[c].name, s.simulated[c].time_s, r);
    }
  }
  if (s.strategy == CalibrationStrategy::kStaged) MarkFeatures(o, s, &fit);
  ListValues(s, &fit);
  fit.SetEmptyNote("no measured curve to plot");
  res.SetEmptyNote("no simulated curve at the optimum");
  res.AddHLine(0.0);
  res.SetSize(720, 220);
  return plot::MultiPanel({fit, res}).ToSvg();
}

}  // namespace bpm

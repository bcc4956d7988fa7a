// RunStagedFit(): the elastic stage (a whole-curve fit of the stiffnesses on the pre-failure part)
// and the strength stage (the peak-force root). See staged_fit.h.
#include "calibration/fit/staged_fit.h"

#include "calibration/fit/strength_stage.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "calibration/instrument/curve_ops.h"
#include "util/error.h"

namespace bpm {

double SmoothedPeak(const std::vector<double>& f, int window) {
  const int n = static_cast<int>(f.size());
  if (n == 0) return std::nan("");
  const int h = std::max(0, (window - 1) / 2);
  double best = -1e300;
  for (int k = 0; k < n; ++k) {
    const int a = std::max(0, k - h), b = std::min(n - 1, k + h);
    double s = 0.0;
    for (int q = a; q <= b; ++q) s += f[q];
    best = std::max(best, s / (b - a + 1));
  }
  return best;
}

StrengthFeature FindDefaultStrengthFeature(const std::vector<double>& force) {
  const CalibrationOptions defaults;
  return FindStrengthFeature(force, defaults.peak_window, defaults.fracture_drop);
}

StrengthFeature FindStrengthFeature(const std::vector<double>& f, int window, double drop) {
  StrengthFeature out;
  const int n = static_cast<int>(f.size());
  if (n == 0) return out;
  const int h = std::max(0, (window - 1) / 2);
  ForceCurve c;  // the moving average, on a sample-index axis
  for (int k = 0; k < n; ++k) {
    const int a = std::max(0, k - h), b = std::min(n - 1, k + h);
    double s = 0.0;
    for (int q = a; q <= b; ++q) s += f[q];
    c.time_s.push_back(k);
    c.force_N.push_back(s / (b - a + 1));
  }
  if (const auto pk = FindBreakPeak(c, drop)) {
    out.force = pk->force_N;
    out.index = pk->index;
    out.fracture = true;
  } else {
    const Peak top = FindPeak(c);
    out.force = top.force_N;
    out.index = top.index;
  }
  return out;
}

double NoiseSd(const std::vector<double>& f) {
  std::vector<double> d;
  for (std::size_t k = 1; k + 1 < f.size(); ++k) d.push_back(std::abs(f[k + 1] - 2 * f[k] + f[k - 1]));
  if (d.empty()) return 0.0;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  // Median absolute second difference -> sd (normal: MAD x 1.4826); breakage jumps are outliers.
  return 1.4826 * d[d.size() / 2] / std::sqrt(6.0);
}

namespace {

bool IsStiffness(BondParam p) {
  return p == BondParam::kNormalStiffness || p == BondParam::kShearStiffness;
}
bool IsStrength(BondParam p) {
  return p == BondParam::kCriticalNormal || p == BondParam::kCriticalShear;
}
bool Has(const std::vector<BondParam>& v, BondParam p) {
  return std::find(v.begin(), v.end(), p) != v.end();
}

// The raw curve up to (and including) the first sample at or above fraction x peak.
ForceCurve CutAtFraction(const ForceCurve& c, double fraction, double peak) {
  ForceCurve out;
  out.name = c.name + " (elastic part)";
  for (std::size_t k = 0; k < c.time_s.size(); ++k) {
    out.time_s.push_back(c.time_s[k]);
    if (!c.displacement_m.empty()) out.displacement_m.push_back(c.displacement_m[k]);
    out.force_N.push_back(c.force_N[k]);
    if (c.force_N[k] >= fraction * peak) break;
  }
  return out;
}

// Which fitted parameters each stage takes: stiffnesses (and R_B when S_n is fixed) to the
// elastic stage, strengths to the strength stage.
void AssignStages(const CalibrationOptions& o, StagedFitResult* r) {
  for (BondParam p : o.fit) {
    if (IsStiffness(p)) r->stage1.push_back(p);
    if (IsStrength(p)) r->stage2.push_back(p);
  }
  // R_B sets the elastic slope with S_n (k = S_n pi R_B^2): the elastic stage fits it only when
  // S_n is fixed.
  if (Has(o.fit, BondParam::kDiskRadius) && !Has(o.fit, BondParam::kNormalStiffness))
    r->stage1.push_back(BondParam::kDiskRadius);
  if (Has(o.fit, BondParam::kDiskRadius) && Has(o.fit, BondParam::kNormalStiffness))
    r->notes.emplace_back(
        "staged fit: disk_radius is kept at its start value: the elastic slope "
        "determines S_n R_B^2 only, and normal_stiffness_per_area is fitted");
}

// The measured curves after the trigger, their strength features (which also set where the
// elastic part ends) and tests, and the noise of each test's mean ln P_meas.
MeasuredStrength MeasureStrength(const CalibrationOptions& o, const std::vector<TestCurve>& raw,
                                 const CalibrationProgress& progress, StagedFitResult* r) {
  const int window = std::max(1, o.peak_window);
  MeasuredStrength m;
  m.groups = GroupByTest(raw);
  std::vector<double> noise_var(m.groups.tests.size(), 0.0);
  std::vector<int> count(m.groups.tests.size(), 0);
  for (std::size_t k = 0; k < raw.size(); ++k) {
    const ForceCurve& c = raw[k].curve;
    ForceCurve t = ApplyTrigger(c, o.compression.trigger_force);
    const StrengthFeature ft = FindStrengthFeature(t.force_N, window, o.fracture_drop);
    r->measured_features.push_back(ft);
    m.peak.push_back(ft.force);
    const double sd = NoiseSd(t.force_N) / std::sqrt(static_cast<double>(window)) / ft.force;
    noise_var[m.groups.of_curve[k]] += sd * sd;
    ++count[m.groups.of_curve[k]];
    std::ostringstream line;
    line.precision(4);
    line << "staged fit: curve '" << c.name << "'"
         << (raw[k].test.kind == TextureTestKind::kUniaxial ? "" : " (" + TestLabel(raw[k].test) + ")")
         << ": strength feature "
         << (ft.fracture ? "first fracture" : "highest force (no fracture drop of ")
         << (ft.fracture ? "" : std::to_string(100 * o.fracture_drop) + " %)") << " at t = "
         << t.time_s[ft.index] << " s, " << ft.force << " N";
    r->notes.push_back(line.str());
    if (progress) progress(line.str());
    m.curves.push_back(std::move(t));
  }
  // Each test's n curves average its noise down (in ln P).
  for (std::size_t t = 0; t < noise_var.size(); ++t)
    m.noise.push_back(std::sqrt(noise_var[t]) / count[t]);
  return m;
}

// Stage 1: the stiffnesses from the elastic part of the curves, with unbreakable bonds.
void ElasticStage(const CalibrationOptions& o, const std::vector<TestCurve>& raw,
                  const MeasuredStrength& m, const Block& block,
                  const CalibrationProgress& progress, StagedFitResult* r) {
  CalibrationOptions e = o;
  e.fit = r->stage1;
  e.strategy = CalibrationStrategy::kCurve;
  e.start.breakable = false;
  // Without failures the curve is smooth in the stiffnesses: a small difference step gives an
  // accurate Jacobian (with noisy data a coarse one moves the optimum).
  e.fd_step = std::min(o.fd_step, o.elastic_fd_step);
  e.global_samples = 0;
  e.profiles = false;
  // The elastic stage is the first half of the whole fit's progress (calibrate.cc gives the
  // strength stage 0.55-0.8 and the final evaluations the rest).
  e.fraction_done = nullptr;
  if (o.fraction_done) e.fraction_done = [&o](double f) { o.fraction_done(0.05 + 0.5 * f); };
  std::vector<TestCurve> cut;
  for (std::size_t c = 0; c < raw.size(); ++c)
    cut.push_back({CutAtFraction(raw[c].curve, o.elastic_fraction, m.peak[c]), raw[c].test});
  if (progress) {
    std::ostringstream line;
    line << "staged fit, elastic stage: " << e.fit.size() << " stiffness parameter(s) on the "
         << "curve(s) up to " << 100 * o.elastic_fraction << " % of the strength feature";
    progress(line.str());
  }
  r->elastic = Calibrate(e, cut, block, progress);
  for (BondParam p : r->stage1) Set(&r->fitted, p, Get(r->elastic.fitted, p));
  r->evaluations += r->elastic.evaluations;
  r->failed += r->elastic.failed_evaluations;
}

}  // namespace

StagedFitResult RunStagedFit(const CalibrationOptions& o, const std::vector<TestCurve>& raw,
                             const Block& block, const CalibrationProgress& progress) {
  StagedFitResult r;
  r.fitted = o.start;
  AssignStages(o, &r);
  const MeasuredStrength measured = MeasureStrength(o, raw, progress, &r);
  if (o.fraction_done) o.fraction_done(0.05);
  if (!r.stage1.empty()) ElasticStage(o, raw, measured, block, progress, &r);
  if (o.fraction_done) o.fraction_done(0.55);
  if (r.stage2.empty()) return r;
  // Each evaluated point of the strength stage is one progress line; a round has 1 + k points
  // (k = 1 for the common factor), so the stage's share is counted in lines.
  const int k = r.stage2.size() > 1 && measured.groups.tests.size() > 1
                    ? static_cast<int>(r.stage2.size())
                    : 1;
  const double expected = std::max(1, o.strength_rounds * (1 + k));
  int lines = 0;
  const CalibrationProgress counted = [&](const std::string& line) {
    ++lines;
    if (o.fraction_done) o.fraction_done(0.55 + 0.25 * std::min(1.0, lines / expected));
    if (progress) progress(line);
  };
  RunStrengthStage(o, measured, block, counted, &r);
  if (o.fraction_done) o.fraction_done(0.8);
  if (r.stage2.size() > 1 && !r.independent_strengths)
    r.notes.emplace_back(
        "staged fit: critical_normal_stress and critical_shear_stress were fitted "
        "as one factor (the peak force sets the strength level; their ratio is "
        "kept at the start's)");
  return r;
}

}  // namespace bpm

// The sensitivity table of docs/calibration.md ("Sensitivity of the features to the bond
// parameters", issue 23 item 3): d ln(feature) / d ln(parameter) for each texture-analyser test
// (uniaxial, punch, bend) and each of the five bond parameters, at Table 1 on the shipped block,
// by central differences at +-10 % (ln 1.1 - ln 0.9 apart), with the accelerated compression the
// calibrator uses (speed factor kDefaultSpeedFactor). The features are those of the staged fit,
// measured by calibration/fit/curve_features.h: the elastic slope (least squares on force vs
// displacement over the Table 1 run's elastic part, to 50 % of its P: the window the elastic
// stage fits on; bonds breakable, as in the other features' runs), the strength feature P (first
// fracture) and the crushing peak (highest smoothed force of the whole curve: uniaxial to 2.4 mm,
// punch and bend to 1.5 mm, as the shipped synthetic curves). Each run is one simulation; the
// features are taken on the simulated samples (every 5 um of travel).
//
// Noise: the failure cascade is rough in the parameters, so each test is also run at S_n x
// (1 +- 0.02), (1 +- 0.04); the scatter of ln(feature) about a line through those 5 points
// (3 degrees of freedom) is the feature's roughness s_f, and an entry is below the noise when
// |sensitivity| < 2 sqrt(2) s_f / (ln 1.1 - ln 0.9), twice the sd that roughness gives a central
// difference. Prints Markdown; asserts nothing (the glue's test: tests/calibration/
// test_curve_features.cc).
//   bench_sensitivity [threads]   (default 2: simulations side by side, one thread each)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bond_model/io/bond_table.h"
#include "calibration/block/block.h"
#include "calibration/compression/compression.h"
#include "calibration/compression/compression_config.h"
#include "calibration/fit/bond_parameter_space.h"
#include "calibration/fit/curve_features.h"
#include "calibration/fit/parallel_map.h"

using namespace bpm;

namespace {

constexpr double kStep = 0.10;                      // relative step of the central differences
const double kJitter[] = {0.96, 0.98, 1.02, 1.04};  // S_n factors of the roughness runs

struct Run {
  int test;
  int param;  // kAllBondParams index; -1: Table 1 itself
  double factor;
};

// Residual sd of y about its least-squares line in x (n - 2 degrees of freedom).
double LineScatter(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < x.size(); ++k) mx += x[k] / n, my += y[k] / n;
  double sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k)
    sxx += (x[k] - mx) * (x[k] - mx), sxy += (x[k] - mx) * (y[k] - my);
  const double b = sxy / sxx;
  double ss = 0;
  for (std::size_t k = 0; k < x.size(); ++k) ss += std::pow(y[k] - my - b * (x[k] - mx), 2);
  return std::sqrt(ss / (n - 2));
}

}  // namespace

int main(int argc, char** argv) {
  const int threads = argc > 1 ? std::atoi(argv[1]) : 2;
  const std::string root = BPMCAL_SOURCE_DIR;
  const Block block = LoadBlock(root + "/experiments_data/block_seed1.h5");
  const BondParameters table1 =
      ReadBondFile(root + "/experiments_data/table1_bond_parameters.toml");
  // The tests and how far each is pushed: as the shipped synthetic curves (experiments_data/).
  const TextureTestKind kinds[] = {TextureTestKind::kUniaxial, TextureTestKind::kPunch,
                                   TextureTestKind::kBend};
  const double travel[] = {2.4e-3, 1.5e-3, 1.5e-3};
  const char* features[] = {"elastic slope", "first fracture P", "crushing peak"};

  std::vector<Run> runs;
  for (int t = 0; t < 3; ++t) {
    runs.push_back({t, -1, 1.0});
    for (int p = 0; p < kBondParamCount; ++p)
      for (double f : {1.0 + kStep, 1.0 - kStep}) runs.push_back({t, p, f});
    for (double f : kJitter) runs.push_back({t, 0, f});
  }
  const auto t0 = std::chrono::steady_clock::now();
  // The Table 1 runs first: their elastic parts (to 50 % of their P) are the windows on which
  // every run's elastic slope is taken, as the elastic stage compares a simulation with the
  // measured curve on the measured curve's elastic part.
  std::vector<double> window(3, 0.0);
  std::vector<JobResult> res(runs.size());
  auto simulate = [&](int i) {
    const Run& run = runs[i];
    BondParameters b = table1;
    if (run.param >= 0) {
      const BondParam p = kAllBondParams[run.param];
      Set(&b, p, Get(table1, p) * run.factor);
    }
    CompressionOptions co;
    co.method = CompressionMethod::kAccelerated;
    co.speed_factor = kDefaultSpeedFactor;
    co.threads = 1;
    co.test.kind = kinds[run.test];
    co.max_displacement = travel[run.test];
    const CompressionResult r = RunCompression(block, b, co);
    const ForceCurve c{"", r.time_s, r.displacement_m, r.force_N, ""};
    const CurveFeatures f = MeasureDefaultCurveFeatures(c);
    if (run.param < 0)
      return JobResult{f.elastic_slope, f.strength.force, f.crushing_peak, f.elastic_end};
    return JobResult{ElasticSlopeUpTo(c, window[run.test]), f.strength.force, f.crushing_peak};
  };
  std::vector<int> bases, others;
  for (int i = 0; i < static_cast<int>(runs.size()); ++i)
    (runs[i].param < 0 ? bases : others).push_back(i);
  const std::vector<JobResult> rb =
      OpenMpMap(threads, static_cast<int>(bases.size()), [&](int k) { return simulate(bases[k]); });
  for (std::size_t k = 0; k < bases.size(); ++k) {
    res[bases[k]] = rb[k];
    window[runs[bases[k]].test] = rb[k][3];
  }
  const std::vector<JobResult> ro = OpenMpMap(threads, static_cast<int>(others.size()),
                                              [&](int k) { return simulate(others[k]); });
  for (std::size_t k = 0; k < others.size(); ++k) res[others[k]] = ro[k];
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const double span = std::log(1.0 + kStep) - std::log(1.0 - kStep);
  std::printf(
      "Sensitivity d ln(feature) / d ln(parameter) at Table 1, shipped block "
      "(block_seed1.h5), accelerated x%.0f, central differences at +-%.0f %%; "
      "%zu simulations, wall %.0f s on %d thread(s).\n\n",
      kDefaultSpeedFactor, 100 * kStep, runs.size(), wall, threads);
  std::printf("| test | feature | at Table 1 | S_n | S_t | sigma_c | tau_c | R_B | noise |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (int t = 0; t < 3; ++t) {
    auto value = [&](int param, double factor, int feature) {
      for (std::size_t i = 0; i < runs.size(); ++i)
        if (runs[i].test == t && runs[i].param == param && runs[i].factor == factor)
          return res[i][feature];
      return std::nan("");
    };
    for (int q = 0; q < 3; ++q) {
      std::vector<double> x{0.0}, y{std::log(value(-1, 1.0, q))};
      for (double f : kJitter) x.push_back(std::log(f)), y.push_back(std::log(value(0, f, q)));
      const double noise = 2.0 * std::sqrt(2.0) * LineScatter(x, y) / span;
      const double v0 = value(-1, 1.0, q);
      std::printf("| %s | %s | %.4g %s |", TextureTestName(kinds[t]).c_str(), features[q], v0,
                  q == 0 ? "N/m" : "N");
      for (int p = 0; p < kBondParamCount; ++p) {
        const double s =
            (std::log(value(p, 1.0 + kStep, q)) - std::log(value(p, 1.0 - kStep, q))) / span;
        if (std::abs(s) < noise)
          std::printf(" (%.2f) |", s);
        else
          std::printf(" %.2f |", s);
      }
      std::printf(" %.2f |\n", noise);
    }
  }
  std::printf(
      "\nIn parentheses: below the noise (|s| < noise, the last column: "
      "2 sqrt(2) x the feature's roughness in ln over ln 1.1 - ln 0.9).\n");
  return 0;
}

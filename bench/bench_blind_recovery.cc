// Blind recovery of the bond strengths by a joint fit (issue 23, item 5; docs/calibration.md,
// "Joint fits"): curves made at hidden bonds other than Table 1, with a shear strength weak
// against the normal one (tau_c / sigma_c = 0.6, Table 1: 0.8) that a uniaxial curve does not
// show (its first fracture stays tension-controlled), 1 % force noise, fitted back from
// factor-2 starts with the uniaxial and punch curves together and with the uniaxial curve alone.
// Prints figures; asserts nothing (the suite's fast version: JointStagedFit.* in
// tests/calibration/test_blind_recovery.cc). Calibrations run on OpenMP's default threads.
//   bench_blind_recovery [seeds]     (default 1: noise seed 1 only)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "calibration/block/block.h"
#include "calibration/fit/calibrate.h"
#include "paper/defaults.h"

using namespace bpm;

namespace {

BondParameters Hidden() {
  BondParameters b = paper::Table1Bonds();
  b.normal_stiffness_per_area = 4.5e9;   // Table 1 x 1.5
  b.shear_stiffness_per_area = 3.0e8;    // S_n / 15 as in Table 1
  b.critical_normal_stress = 1.2e5;      // x 1.2
  b.critical_shear_stress = 7.2e4;       // x 0.9: tau_c / sigma_c = 0.6
  return b;
}

// The hidden block's curve of `test` to `max_displacement`, every sample x (1 + 0.01 N(0, 1)).
ForceCurve NoisyCurve(const Block& block, const TextureTest& test, double max_displacement,
                      std::uint64_t seed) {
  CompressionOptions c;
  c.method = CompressionMethod::kAccelerated;
  c.speed_factor = 1200;
  c.test = test;
  c.max_displacement = max_displacement;
  const CompressionResult r = RunCompression(block, Hidden(), c);
  ForceCurve f{"hidden " + TextureTestName(test.kind), r.time_s, r.displacement_m, r.force_N, ""};
  std::mt19937_64 rng(seed * 7919 + static_cast<int>(test.kind));
  std::normal_distribution<double> n01(0.0, 1.0);
  for (double& x : f.force_N) x *= 1.0 + 0.01 * n01(rng);
  return f;
}

void Report(const char* what, const CalibrationSummary& s, double wall) {
  const BondParameters h = Hidden();
  std::printf("%s: %d simulations, wall %.1f s, %s\n", what, s.evaluations, wall,
              s.adequacy.adequate ? "adequate" : "INADEQUATE");
  for (const FittedParameter& p : s.parameters)
    std::printf("  %-26s %.4g  / hidden %.4f  SE %.2f %%  %s\n", Name(p.param), p.value,
                p.value / Get(h, p.param), 100 * p.relative_error,
                p.determined ? "determined" : "NOT determined");
  for (const CurveAdequacy& c : s.adequacy.curves)
    std::printf("  curve %-30s RMS %.1f %% of peak, peak %+.1f %%\n", c.name.c_str(), 100 * c.rms,
                100 * c.peak);
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 1;
  const Block block = LoadBlock(std::string(BPMCAL_SOURCE_DIR) + "/experiments_data/block_seed1.h5");
  TextureTest punch;
  punch.kind = TextureTestKind::kPunch;
  const double starts[][3] = {{2, 0.5, 2}, {0.5, 2, 0.5}, {2, 2, 0.5}, {0.5, 0.5, 2}};
  for (int seed = 1; seed <= seeds; ++seed) {
    // As the shipped synthetic curves: uniaxial to 2.4 mm, punch to 1.5 mm.
    const ForceCurve uni = NoisyCurve(block, TextureTest{}, 2.4e-3, seed);
    const ForceCurve pun = NoisyCurve(block, punch, 1.5e-3, seed);
    for (int k = 0; k < 4; ++k) {
      const double* f = starts[k];
      CalibrationOptions o;
      o.start = Hidden();
      o.start.normal_stiffness_per_area *= f[0];
      o.start.critical_normal_stress *= f[1];
      o.start.critical_shear_stress *= f[2];
      o.fit = {BondParam::kNormalStiffness, BondParam::kCriticalNormal, BondParam::kCriticalShear};
      o.compression.method = CompressionMethod::kAccelerated;
      o.compression.speed_factor = 1200;
      o.profiles = false;
      char what[160];
      for (int alone = 0; alone < 2; ++alone) {
        std::vector<TestCurve> curves{{uni, TextureTest{}}};
        if (!alone) curves.push_back({pun, punch});
        const auto t0 = std::chrono::steady_clock::now();
        const CalibrationSummary s = Calibrate(o, curves, block);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::snprintf(what, sizeof what, "noise seed %d, start x (%g, %g, %g), %s", seed, f[0],
                      f[1], f[2], alone ? "uniaxial alone" : "uniaxial + punch");
        Report(what, s, wall);
        if (!alone && seed == 1 && k == 0) std::printf("%s", s.InformationTable().c_str());
      }
    }
  }
  return 0;
}

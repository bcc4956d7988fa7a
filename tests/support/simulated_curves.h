// Test support for the calibration suites: the shipped block, the fast accelerated compression
// and force curves simulated on it at known bonds, standing in for measured ones (a fit that is
// given them must give those bonds back).
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "calibration/block/block.h"
#include "calibration/compression/compression.h"
#include "calibration/instrument/force_curve.h"

namespace bpm::testing {

// experiments_data/block_seed1.h5, read once.
inline const Block& ShippedBlock() {
  static const Block b =
      LoadBlock(std::string(BPMCAL_SOURCE_DIR) + "/experiments_data/block_seed1.h5");
  return b;
}

// The punch with the default (TA.XT P/4) probe.
inline TextureTest Punch() {
  TextureTest t;
  t.kind = TextureTestKind::kPunch;
  return t;
}

// The accelerated path at x 1200 the real platen speed: what the calibration suites simulate with.
inline CompressionOptions Accelerated() {
  CompressionOptions c;
  c.method = CompressionMethod::kAccelerated;
  c.speed_factor = 1200;
  return c;
}

// The shipped block's curve of `test` at `bonds` to `max_displacement` (m) on the accelerated
// path, as a measured curve named "<label> <test>".
inline ForceCurve SimulatedCurve(const BondParameters& bonds, const TextureTest& test,
                                 double max_displacement, const std::string& label = "simulated") {
  CompressionOptions c = Accelerated();
  c.test = test;
  c.max_displacement = max_displacement;
  const CompressionResult r = RunCompression(ShippedBlock(), bonds, c);
  return ForceCurve{label + " " + TextureTestName(test.kind), r.time_s, r.displacement_m,
                    r.force_N, ""};
}

// `curve` with every force sample x (1 + relative_sd N(0, 1)), N drawn from mt19937_64(seed).
inline ForceCurve WithForceNoise(ForceCurve curve, double relative_sd, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  for (double& f : curve.force_N) f *= 1.0 + relative_sd * n01(rng);
  return curve;
}

}  // namespace bpm::testing

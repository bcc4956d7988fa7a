// Calibration bench: (1) the roughness of the objective, a cost slice along each bond parameter
// around Table 1 on the shipped synthetic curve; (2) the wall time of one fit of the shipped
// curve (S_n and sigma_c from a start off by 2x). Prints figures; asserts nothing.
//   bench_calibration [slice|fit|all]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "calibration/block/block.h"
#include "calibration/fit/calibrate.h"
#include "calibration/fit/calibration_objective.h"
#include "calibration/instrument/instrument_reader.h"
#include "paper/defaults.h"

using namespace bpm;

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "all";
  const std::string dir = BPMCAL_SOURCE_DIR;
  const Block block = LoadBlock(dir + "/experiments_data/block_seed1.h5");
  const auto curves = ReadInstrumentFile(dir + "/experiments_data/synthetic_table1_taxt.txt").curves;
  CalibrationOptions o;
  o.start = paper::Table1Bonds();
  o.compression.method = CompressionMethod::kAccelerated;
  o.compression.speed_factor = 1200;
  o.profiles = false;
  if (what == "slice" || what == "all") {
    const double offsets[] = {-0.4, -0.2, -0.1, -0.05, -0.02, 0.0, 0.02, 0.05, 0.1, 0.2, 0.4};
    for (BondParam p : kAllBondParams) {
      CalibrationOptions oo = o;
      oo.fit = {p};
      std::vector<TestCurve> measured;
      for (const auto& c : curves) measured.push_back({c, TextureTest{}});  // uniaxial
      CurveObjective obj(oo, measured, block);
      std::vector<Eigen::VectorXd> pts;
      for (double d : offsets) pts.push_back(Eigen::VectorXd::Constant(1, d));
      std::vector<Eigen::VectorXd> rs;
      const auto ok = obj.Batch(pts, &rs);
      std::printf("slice %-27s", Name(p));
      for (std::size_t k = 0; k < pts.size(); ++k)
        std::printf(" %+.2f:%.2e", offsets[k], ok[k] ? 0.5 * rs[k].squaredNorm() : NAN);
      std::printf("\n");
    }
  }
  if (what == "fit" || what == "all") {
    o.fit = {BondParam::kNormalStiffness, BondParam::kCriticalNormal};
    o.start.normal_stiffness_per_area *= 2;
    o.start.critical_normal_stress *= 0.5;
    const auto t0 = std::chrono::steady_clock::now();
    const CalibrationSummary s = Calibrate(o, curves, block);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("fit: %d simulations, %d iterations, wall %.1f s, final cost %.3e\n%s", s.evaluations,
                s.iterations, wall, s.final_cost, s.FullReport().c_str());
  }
  return 0;
}

#include "calibration/compression/compression.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "bond_model/step/run_loop.h"
#include "bond_model/step/simulation.h"
#include "calibration/compression/compression_checkpoint.h"
#include "calibration/compression/quasi_static.h"
#include "calibration/compression/texture_scene.h"
#include "paper/defaults.h"
#include "util/error.h"

#include "calibration/compression/trigger.h"
namespace bpm {

bool CompressionOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(platen_speed > 0.0)) return fail("platen_speed must be > 0 m/s");
  if (!(speed_factor >= 1.0)) return fail("speed_factor must be >= 1");
  if (!(density_scale >= 1.0)) return fail("density_scale must be >= 1");
  if (platen_material != "steel" && platen_material != "pla")
    return fail("platen_material must be \"steel\" or \"pla\", got \"" + platen_material + "\"");
  if (!(trigger_force >= 0.0)) return fail("trigger_force must be >= 0 N");
  if (!(max_displacement > 0.0)) return fail("max_displacement must be > 0 m");
  if (!(drop_fraction >= 0.0 && drop_fraction < 1.0)) return fail("drop_fraction must be in [0, 1)");
  if (!(sample_displacement > 0.0)) return fail("sample_displacement must be > 0 m");
  if (!(dt > 0.0)) return fail("dt must be > 0 s");
  if (!(quasistatic_rolling_eps > 0.0)) return fail("quasistatic_rolling_eps must be > 0 rad/s");
  std::string why;
  if (!test.IsValid(&why)) return fail("test: " + why);
  return true;
}

namespace {

double Interpolate(const std::vector<double>& x, const std::vector<double>& y, double at);

}  // namespace

double CompressionInertialNumberAtPeak(const Block& block, double peak_force_N,
                                       double platen_speed, double density, double loaded_area) {
  const double h = block.height();
  const double footprint = loaded_area > 0.0 ? loaded_area
                                             : block.stats.envelope.x() * block.stats.envelope.y();
  const double p_peak = std::max(peak_force_N, 1e-12) / std::max(footprint, 1e-12);
  return (platen_speed / h) * block.options.diameter * std::sqrt(density / p_peak);
}

// Least-squares slope through the points up to 30 % of the peak force.
double CompressionInitialStiffness(const CompressionResult& r) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t k = 0; k < r.force_N.size(); ++k) {
    if (r.displacement_m[k] > r.displacement_at_peak || r.force_N[k] > 0.3 * r.peak_force) break;
    const double x = r.displacement_m[k], y = r.force_N[k];
    sx += x; sy += y; sxx += x * x; sxy += x * y;
    ++n;
  }
  if (n < 2) return 0.0;
  const double den = n * sxx - sx * sx;
  return den > 0 ? (n * sxy - sx * sy) / den : 0.0;
}

namespace {

double Interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (x.empty()) return 0.0;
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), at);
  const std::size_t k = it - x.begin();
  const double t = (at - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + t * (y[k] - y[k - 1]);
}

}  // namespace

CompressionScene MakeCompressionScene(const Block& block, const BondParameters& bonds,
                                      const CompressionOptions& o) {
  const bool accel = o.method == CompressionMethod::kAccelerated;
  const double density_scale = accel ? o.density_scale : 1.0;

  MaterialTable mats;
  Material urea = paper::Urea();
  urea.density *= density_scale;
  mats.AddMaterial(urea);
  mats.AddMaterial(paper::Steel());
  mats.AddMaterial(paper::Pla());
  for (Interaction in : {paper::UreaUrea(), paper::UreaSteel(), paper::UreaPla()}) {
    in.rolling_model = o.rolling_model;
    mats.SetInteraction(in);
  }

  SimulationOptions so;
  so.dt = o.dt * std::sqrt(density_scale);
  so.threads = o.threads;
  so.bonds = bonds;
  so.gravity = o.gravity ? Vec3(0, 0, -9.81) : Vec3::Zero();
  CompressionScene scene;
  scene.sim = std::make_unique<Simulation>(mats, so);
  Simulation& sim = *scene.sim;
  const TextureTestLayout layout =
      LayOutTextureTest(block, o.test, mats.Index(o.platen_material), o.SimulatedSpeed());
  for (int i = 0; i < block.size(); ++i) {
    ParticleSpec s;
    s.radius = block.radii[i];
    s.material = 0;
    s.position = block.positions[i];
    if (layout.block_shift != Vec3::Zero()) s.position += layout.block_shift;
    s.group = 0;
    sim.AddParticle(s);
  }
  for (const auto& b : block.bonds) sim.AddBond(b[0], b[1]);
  std::vector<int> index;  // layout's wall k is the engine's wall index[k]
  for (const Wall& w : layout.walls) index.push_back(sim.AddWall(w));
  scene.platen = index[layout.tool];
  scene.base = layout.base >= 0 ? index[layout.base] : -1;
  for (int k : layout.supports) scene.supports.push_back(index[k]);
  scene.tool_start_time = layout.tool_start_time;
  return scene;
}

CompressionResult RunCompression(const Block& block, const BondParameters& bonds,
                                 const CompressionOptions& o, const CompressionProgress& progress) {
  return RunCompression(block, bonds, o, progress, CheckpointOptions{});
}

CompressionResult RunCompression(const Block& block, const BondParameters& bonds,
                                 const CompressionOptions& o, const CompressionProgress& progress,
                                 const CheckpointOptions& ckpt) {
  std::string error;
  if (!o.IsValid(&error)) ThrowInput("compression options: " + error);
  if (o.max_displacement >= block.height()) {
    char m[300];
    std::snprintf(m, sizeof m,
                  "compression: the maximum displacement %.4g mm reaches the block's height "
                  "%.4g mm (the tool would meet the lower plate or the supports); "
                  "--max-displacement and max_displacement_mm are in mm",
                  1e3 * o.max_displacement, 1e3 * block.height());
    ThrowInput(m);
  }
  CheckTextureTestFitsBlock(block, o.test);
  if (o.method == CompressionMethod::kQuasiStatic && o.test.kind != TextureTestKind::kUniaxial)
    ThrowInput("compression: --test " + TextureTestName(o.test.kind) +
               " is not available with --method quasistatic (its equilibrium solver models the "
               "two plates of the uniaxial test only); use --method accelerated or explicit");
  if (o.method == CompressionMethod::kQuasiStatic)
    return RunQuasiStaticCompression(block, bonds, o, QuasiStaticOptions{}, nullptr, progress);
  const auto wall_start = std::chrono::steady_clock::now();
  const bool accel = o.method == CompressionMethod::kAccelerated;
  CompressionScene scene = MakeCompressionScene(block, bonds, o);
  Simulation& sim = *scene.sim;
  const int platen_id = scene.platen;
  const double start_time = scene.tool_start_time;
  const double v = o.SimulatedSpeed();
  const SimulationOptions& so = sim.options();

  CompressionResult r;
  r.method = accel ? "accelerated" : "explicit";
  r.bonds_formed = static_cast<int>(block.bonds.size());
  const long long sample_steps =
      std::max<long long>(1, std::llround(o.sample_displacement / (v * so.dt)));
  CompressionLoopState loop;
  const double real_speed = o.platen_speed;
  RunLoopHooks hooks;
  hooks.save = [&](CheckpointData* c, const std::filesystem::path&) {
    SaveCompressionState(r, loop, c);
  };
  hooks.restore = [&](const CheckpointData& c, const std::filesystem::path&) {
    RestoreCompressionState(c, &r, &loop);
  };
  hooks.after_step = [&] {
    if (sim.step_count() % sample_steps != 0) return true;
    const double travel = v * std::max(0.0, sim.time() - start_time);
    const double f = sim.wall_loads()[platen_id].force.z();
    if (!PassedTrigger(travel, f, o.trigger_force, block.height(), &loop.travel_at_trigger))
      return true;
    const double d = travel - loop.travel_at_trigger;
    r.displacement_m.push_back(d);
    r.time_s.push_back(d / real_speed);  // the instrument's time axis
    r.force_N.push_back(f);
    if (f > r.peak_force) {
      r.peak_force = f;
      r.time_at_peak = d / real_speed;
      r.displacement_at_peak = d;
    }
    if (progress && d - loop.last_report > 0.02 * o.max_displacement) {
      loop.last_report = d;
      progress(d / o.max_displacement, r);
    }
    if (d >= o.max_displacement) return false;
    return !(o.drop_fraction > 0.0 && r.displacement_at_peak < d &&
             f < o.drop_fraction * r.peak_force);
  };
  const RunKey key = CompressionRunKeyFields(block, bonds, o);
  RunLoopOptions lo{key.Digest(), ckpt, -1};
  lo.run_key_fields = key.fields().dump();  // a refused resume names the inputs that differ
  RunLoop run(&sim, lo, std::move(hooks));
  run.Start();
  run.Run();
  r.initial_stiffness = CompressionInitialStiffness(r);
  r.bonds_broken = sim.broken_bond_count();
  r.steps = sim.step_count();
  r.max_inertial_number =
      CompressionInertialNumberAtPeak(block, r.peak_force, v, sim.materials().material(0).density,
                                      LoadedArea(block, o.test));
  if (accel && r.max_inertial_number > 1e-3)
    r.warnings.push_back("inertial number " + std::to_string(r.max_inertial_number) +
                         " > 1e-3: the test may not be quasi-static at this speed");
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

double RmsDifferenceUpTo(const CompressionResult& reference, const CompressionResult& other, double end_m) {
  const CompressionResult &a = reference, &b = other;
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < a.displacement_m.size(); ++k) {
    if (a.displacement_m[k] > end_m) break;
    const double fb = Interpolate(b.displacement_m, b.force_N, a.displacement_m[k]);
    sum += (a.force_N[k] - fb) * (a.force_N[k] - fb);
    ++n;
  }
  return n > 0 ? std::sqrt(sum / n) : 0.0;
}

CurveDifference CompareCurves(const CompressionResult& a, const CompressionResult& b) {
  CurveDifference d;
  d.rms_before_peak = a.peak_force > 0 ? RmsDifferenceUpTo(a, b, a.displacement_at_peak) / a.peak_force : 0.0;
  d.peak = a.peak_force > 0 ? std::abs(b.peak_force - a.peak_force) / a.peak_force : 0.0;
  return d;
}

}  // namespace bpm

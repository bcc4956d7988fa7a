// Discharge scene and short runs: wheel motion, block placement, mass bookkeeping, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include "bond_model/kernels/cpu_features.h"
#include "discharge/run/discharge_checkpoint.h"
#include "discharge/run/discharge_run.h"
#include "util/error.h"
#include "util/plot_export.h"

namespace bpm {
namespace {

const std::string kBlock = std::string(BPMCAL_SOURCE_DIR) + "/experiments_data/block_seed1.h5";

DischargeOptions Small(int blocks, double duration) {
  DischargeOptions o;
  o.block_file = kBlock;
  o.blocks = blocks;
  o.duration = duration;
  o.threads = 1;
  o.feed.blocks_at_start = true;  // in the hopper at t = 0: short runs see the machine at work
  return o;
}

TEST(DischargeScene, WheelTurnsAtTheRpmAndCarriesTowardsTheOutlet) {
  DischargeOptions o = Small(1, 0.01);
  const DischargeScene sc = BuildDischargeScene(o, ReadDischargeBlock(kBlock));
  const Wall& w = sc.sim->walls()[sc.wheel_wall];
  const double omega = 21.0 * 2.0 * std::numbers::pi / 60.0;
  EXPECT_NEAR(w.AngularVelocity(0.5).dot(Vec3::UnitX()), omega, 1e-12);
  // After a quarter turn the top of the wheel sits at -y (turned towards the outlet side).
  const double quarter = 0.5 * std::numbers::pi / omega;
  const Vec3 top(0.0, 0.0, 0.03);
  EXPECT_NEAR(w.ToWorld(top, quarter).y(), -0.03, 1e-9);
  // The top moves towards -y (the outlet side), the -y side moves down.
  EXPECT_LT(w.VelocityAt(Vec3(0.0, 0.0, 0.03), 0.1).y(), 0.0);
  EXPECT_LT(w.VelocityAt(Vec3(0.0, -0.03, 0.0), 0.1).z(), 0.0);
  EXPECT_LT(sc.outlet_y, 0.0);
  // The ground moves along -y at 0.75 m/s.
  const Wall& g = sc.sim->walls()[sc.ground_wall];
  EXPECT_NEAR(g.VelocityAt(Vec3(0.0, -0.1, sc.ground_z), 0.1).y(), -0.75, 1e-12);
}

TEST(DischargeScene, GranuleOnTheWheelIsCarriedTowardsTheOutletSide) {
  // One granule laid on top of the wheel; the rest of the block is taken out. Forward rpm must
  // carry it towards -y (the outlet side), reversed rpm towards +y.
  const DischargeBlock block = ReadDischargeBlock(kBlock);
  double vy[2];
  for (int k = 0; k < 2; ++k) {
    DischargeOptions o = Small(1, 0.1);
    o.speed_rpm = k == 0 ? 21.0 : -21.0;
    o.block_drop_speed = 0.0;
    DischargeScene sc = BuildDischargeScene(o, block);
    Particles& p = sc.sim->mutable_particles();
    for (int i = 1; i < p.size(); ++i) sc.sim->Deactivate(i);
    p.x[0] = Vec3(0.005, 0.0, 0.030 + p.radius[0] + 1e-4);
    p.v[0].setZero();
    sc.sim->RunUntil(0.05);
    vy[k] = sc.sim->particles().v[0].y();
  }
  EXPECT_LT(vy[0], 0.0);
  EXPECT_GT(vy[1], 0.0);
}

TEST(DischargeScene, BlocksStartInTheBoxWithoutOverlapAndBonded) {
  DischargeOptions o = Small(20, 0.01);
  const DischargeBlock block = ReadDischargeBlock(kBlock);
  const DischargeScene sc = BuildDischargeScene(o, block);
  const Particles& p = sc.sim->particles();
  ASSERT_EQ(p.size(), 20 * block.size());
  EXPECT_EQ(sc.sim->bonds().size(), 20 * block.bonds.size());
  for (int i = 0; i < p.size(); ++i) {
    EXPECT_GT(p.x[i].z() - p.radius[i], o.discharger.throat_z);
    EXPECT_NEAR(p.v[i].z(), -0.6, 1e-12);
    for (int j = i + 1; j < p.size(); ++j) {
      if (p.group[i] == p.group[j]) continue;
      EXPECT_GE((p.x[i] - p.x[j]).norm(), p.radius[i] + p.radius[j]) << i << " " << j;
    }
  }
}

TEST(DischargeRun, EverySphereIsAccountedFor) {
  DischargeOptions o = Small(2, 0.02);
  o.feed.fill_mass = 1e-3;  // 136 loose granules, created from t = 0 over 10 ms
  o.feed.fill_time = 0.01;
  const DischargeSummary s = RunDischarge(o);
  EXPECT_EQ(s.census.total(), s.spheres);
  EXPECT_EQ(s.fill_granules, s.spheres - 2 * ReadDischargeBlock(kBlock).size());
  EXPECT_NEAR(s.fill_mass, 1e-3, 0.5 * s.fill_mass / s.fill_granules);
  EXPECT_EQ(s.census.waiting, 0);  // all created by 10 ms
  EXPECT_DOUBLE_EQ(s.fed_mass, s.block_mass + s.fill_mass);
  EXPECT_EQ(s.census.landed, static_cast<int>(s.landings.size()));
  EXPECT_GT(s.block_mass, 0.0);
  EXPECT_LE(s.landed_mass + s.removed_mass, s.fed_mass * (1 + 1e-12));
  EXPECT_GE(s.broken_bond_fraction, 0.0);
  EXPECT_LE(s.broken_bond_fraction, 1.0);
  EXPECT_FALSE(s.samples.empty());
}

TEST(DischargeRun, GranulesReachingTheGroundAreLaidAndStraysRemoved) {
  // Sphere 0 starts just above the ground under the outlet, sphere 1 outside the domain; the
  // other spheres are taken out (they count as in the discharger).
  DischargeOptions o = Small(1, 0.01);
  double y0 = 0.0, t_land = 0.0;
  o.scene_hook = [&](DischargeScene& sc) {
    Particles& p = sc.sim->mutable_particles();
    for (int i = 2; i < p.size(); ++i) sc.sim->Deactivate(i);  // the rest of the block out
    y0 = sc.outlet_y - 0.01;
    p.x[0] = Vec3(0.0, y0, sc.ground_z + 1.5 * p.radius[0]);
    p.v[0] = Vec3(0.0, 0.0, -0.5);
    p.x[1] = Vec3(0.0, 0.6, 0.0);
    t_land = 0.5 * p.radius[0] / 0.5;  // about when its bottom reaches the ground
  };
  const DischargeSummary s = RunDischarge(o);
  EXPECT_EQ(s.census.total(), s.spheres);
  EXPECT_EQ(s.census.removed, 1);
  ASSERT_EQ(s.census.landed, 1);
  ASSERT_EQ(s.landings.size(), 1u);
  EXPECT_NEAR(s.landings[0].time, t_land, 2e-4);
  // s = v_g t - (y_o - y): 0.75 m/s x t - 0.01 m.
  EXPECT_NEAR(s.landings[0].coordinate, 0.75 * s.landings[0].time - 0.01, 1e-5);
  EXPECT_NEAR(s.landed_mass + s.removed_mass, 2.0 * s.landings[0].mass, 1e-15);
}

TEST(DischargeRun, WritesTheRunFolder) {
  DischargeOptions o = Small(2, 0.02);
  o.output_interval = 0.01;
  o.out_dir = std::filesystem::path(BPMCAL_TEST_TMP) / "discharge_run_folder";
  std::filesystem::remove_all(o.out_dir);  // an earlier run's files would pass for this one's
  RunDischarge(o);
  for (const char* f : {"metrics.json", "mass_flow.csv", "mass_flow.svg", "broken_bonds.csv",
                        "breakage_over_time.csv", "zone_masses.csv", "zone_masses.svg", "run.h5",
                        "run.xdmf", "manifest.json"}) {
    EXPECT_TRUE(std::filesystem::exists(o.out_dir / f)) << f;
  }
  // The plots as PNG and PDF too, from the same drawing (util/plot_export.h).
  if (plot::ImageExportAvailable())
    for (const char* f : {"mass_flow.png", "mass_flow.pdf", "zone_masses.png", "zone_masses.pdf"})
      EXPECT_TRUE(std::filesystem::exists(o.out_dir / f)) << f;
}

// Every broken bond is located: metrics.json counts them per region (summing to the bonds
// broken), each row of broken_bonds.csv names its region, and breakage_map.svg draws them.
TEST(DischargeRun, LocatesEveryBrokenBondInARegionOfTheMachine) {
  DischargeOptions o = Small(2, 0.02);
  o.write_frames = false;
  o.snapshots = 0;
  o.out_dir = std::filesystem::path(BPMCAL_TEST_TMP) / "discharge_breakage_regions";
  std::filesystem::remove_all(o.out_dir);
  o.bonds.critical_normal_stress = 1e-3;
  o.bonds.critical_shear_stress = 1e-3;
  o.scene_hook = [](DischargeScene& sc) {
    sc.sim->mutable_particles().v[sc.sim->bonds().front().j] += Vec3(1.0, 0.0, 0.0);
  };
  const DischargeSummary s = RunDischarge(o);
  ASSERT_GT(s.bonds_broken, 0);
  int sum = 0;
  for (int n : s.breakage_by_region) sum += n;
  EXPECT_EQ(sum, s.bonds_broken);
  ASSERT_EQ(s.breakage_regions.size(), static_cast<std::size_t>(s.bonds_broken));
  std::ifstream metrics(o.out_dir / "metrics.json");
  const nlohmann::json m = nlohmann::json::parse(metrics);
  int sum_json = 0;
  for (const auto& [name, n] : m.at("breakage_by_region").items()) sum_json += n.get<int>();
  EXPECT_EQ(sum_json, s.bonds_broken);
  std::set<std::string> names;
  for (BreakageRegion r : AllBreakageRegions()) names.insert(RegionName(r));
  std::ifstream csv(o.out_dir / "broken_bonds.csv");
  std::string line;
  std::getline(csv, line);
  while (std::getline(csv, line))
    EXPECT_EQ(names.count(line.substr(line.rfind(',') + 1)), 1u) << line;
  EXPECT_TRUE(std::filesystem::exists(o.out_dir / "breakage_map.svg"));
}

// One per-bond breakage log in every run folder, with or without frames, and one row per
// broken bond (the time series of the count is breakage_over_time.csv).
TEST(DischargeRun, WritesOnePerBondBreakageLogWithOrWithoutFrames) {
  for (bool frames : {true, false}) {
    DischargeOptions o = Small(2, 0.02);
    o.write_frames = frames;
    o.snapshots = 0;
    o.out_dir = std::filesystem::path(BPMCAL_TEST_TMP) /
                (frames ? "discharge_breakage_frames" : "discharge_breakage_no_frames");
    std::filesystem::remove_all(o.out_dir);
    // Bonds that break under any stress, and one sphere kicked out of its block: the bonds
    // around it break in the first steps.
    o.bonds.critical_normal_stress = 1e-3;
    o.bonds.critical_shear_stress = 1e-3;
    o.scene_hook = [](DischargeScene& sc) {
      Particles& p = sc.sim->mutable_particles();
      p.v[sc.sim->bonds().front().j] += Vec3(1.0, 0.0, 0.0);
    };
    const DischargeSummary s = RunDischarge(o);
    ASSERT_GT(s.bonds_broken, 0);
    std::ifstream in(o.out_dir / "broken_bonds.csv");
    std::string header, line;
    std::getline(in, header);
    EXPECT_EQ(header, "time_s,bond,i,j,x,y,z,mode,sigma_pa,tau_pa,region") << frames;
    int rows = 0;
    while (std::getline(in, line)) ++rows;
    EXPECT_EQ(rows, s.bonds_broken) << frames;
  }
}

TEST(DischargeRun, WritesOneSnapshotPerTenthOfTheRunWithEverySphereDrawn) {
  DischargeOptions o = Small(2, 0.004);
  o.snapshots = 4;
  o.write_frames = false;
  o.out_dir = std::filesystem::path(BPMCAL_TEST_TMP) / "discharge_snapshots";
  std::filesystem::remove_all(o.out_dir);
  RunDischarge(o);
  for (const char* name : {"t_0.000s.svg", "t_0.001s.svg", "t_0.002s.svg", "t_0.003s.svg",
                           "t_0.004s.svg"}) {
    const auto path = o.out_dir / "snapshots" / name;
    ASSERT_TRUE(std::filesystem::exists(path)) << name;
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    const std::string svg = text.str();
    int circles = 0;
    for (auto i = svg.find("<circle"); i != std::string::npos; i = svg.find("<circle", i + 1))
      ++circles;
    EXPECT_EQ(circles, 2 * 2 * 182) << name;  // two views, two blocks, nothing landed yet
    EXPECT_NE(svg.find("across the wheel"), std::string::npos);
    EXPECT_NE(svg.find("along the axis"), std::string::npos);
  }
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(o.out_dir / "snapshots"))
    ++files;
  EXPECT_EQ(files, 5);
  o.snapshots = 0;
  std::filesystem::remove_all(o.out_dir);
  RunDischarge(o);
  EXPECT_FALSE(std::filesystem::exists(o.out_dir / "snapshots"));
}

TEST(DischargeSnapshots, FileNamesNeverCollideHoweverCloseTheSnapshots) {
  EXPECT_EQ(SnapshotFileName(1.0, 1.0), "t_1.000s.svg");
  EXPECT_EQ(SnapshotFileName(0.002, 0.001), "t_0.002s.svg");
  EXPECT_EQ(SnapshotFileName(0.0002, 0.0001), "t_0.0002s.svg");
  // The most snapshots IsValid allows (10000) over a short run, at the times the run takes them
  // (the first 2 us step at or after k spacing).
  for (const double duration : {10.0, 1.0, 0.1, 0.02}) {  // 0.02: one snapshot per step
    const double spacing = duration / 10000, dt = 2e-6;
    std::set<std::string> names;
    for (int k = 0; k <= 10000; ++k)
      names.insert(SnapshotFileName(std::ceil(k * spacing / dt - 0.5) * dt, spacing));
    EXPECT_EQ(names.size(), 10001u) << "duration " << duration;
  }
}

TEST(DischargeRun, RunKeyChangesWithTheWheelGeometryButNotTheThreads) {
  DischargeOptions o = Small(2, 0.01);
  const std::string key = DischargeRunKey(o);
  o.threads = 2;
  EXPECT_EQ(DischargeRunKey(o), key);
  o.wheel.groove_depth *= 1.1;
  EXPECT_NE(DischargeRunKey(o), key);
  o = Small(2, 0.01);
  o.discharger.brush_gap *= 2.0;
  EXPECT_NE(DischargeRunKey(o), key);
}

TEST(DischargeRun, RunKeyCoversEveryBondParameterBreakableIncluded) {
  const DischargeOptions base = Small(2, 0.01);
  const std::string key = DischargeRunKey(base);
  for (const BondField& f : kBondFields) {
    DischargeOptions o = base;
    o.bonds.*f.member = o.bonds.*f.member * 1.5 + 1e-3;
    EXPECT_NE(DischargeRunKey(o), key) << f.key;
  }
  DischargeOptions o = base;
  o.bonds.breakable = false;
  EXPECT_NE(DischargeRunKey(o), key);
}

TEST(DischargeRun, IsBitwiseIdenticalOnOneAndTwoThreads) {
  // 3 blocks of 182 = 546 spheres, above kParallelMin, so the parallel loops run.
  DischargeOptions o = Small(3, 0.01);
  const DischargeBlock block = ReadDischargeBlock(kBlock);
  ASSERT_GT(3 * block.size(), kParallelMin);
  o.threads = 1;
  DischargeScene a = BuildDischargeScene(o, block);
  o.threads = 2;
  DischargeScene b = BuildDischargeScene(o, block);
  a.sim->RunUntil(0.004);
  b.sim->RunUntil(0.004);
  ASSERT_EQ(a.sim->step_count(), b.sim->step_count());
  for (int i = 0; i < a.sim->particles().size(); ++i) {
    ASSERT_EQ(a.sim->particles().x[i], b.sim->particles().x[i]) << i;
    ASSERT_EQ(a.sim->particles().v[i], b.sim->particles().v[i]) << i;
  }
}

TEST(DischargeRun, IsBitwiseTheSameOnTheScalarLawsAsOnTheVectorisedPasses) {
  // The AVX2 and AVX-512 bond and pair passes (bond_model/kernels/bond_pass.h, pair_pass.h) against
  // the scalar laws, through the whole engine: blocks dropped fast enough to break bonds on the
  // wheel.
  if (!CpuHasAvx2()) GTEST_SKIP() << "this CPU runs the scalar laws only";
  DischargeOptions o = Small(3, 0.012);
  o.block_drop_speed = 10.0;
  const DischargeBlock block = ReadDischargeBlock(kBlock);
  SetPassLevelForTesting(PassLevel::kScalar);
  DischargeScene a = BuildDischargeScene(o, block);
  a.sim->RunUntil(0.012);
  ASSERT_GT(a.sim->breakage_log().size(), 50u) << "the run must break bonds";
  std::vector<PassLevel> levels = {PassLevel::kAvx2};
  if (CpuHasAvx512()) levels.push_back(PassLevel::kAvx512);
  for (PassLevel level : levels) {
    SCOPED_TRACE(PassLevelName(level));
    SetPassLevelForTesting(level);
    ASSERT_EQ(UsedPassLevel(), level);
    DischargeScene b = BuildDischargeScene(o, block);
    b.sim->RunUntil(0.012);
    ASSERT_EQ(a.sim->breakage_log().size(), b.sim->breakage_log().size());
    for (std::size_t k = 0; k < a.sim->breakage_log().size(); ++k) {
      EXPECT_EQ(a.sim->breakage_log()[k].bond, b.sim->breakage_log()[k].bond) << k;
      EXPECT_EQ(a.sim->breakage_log()[k].sigma, b.sim->breakage_log()[k].sigma) << k;
    }
    for (int i = 0; i < a.sim->particles().size(); ++i) {
      ASSERT_EQ(a.sim->particles().x[i], b.sim->particles().x[i]) << i;
      ASSERT_EQ(a.sim->particles().v[i], b.sim->particles().v[i]) << i;
      ASSERT_EQ(a.sim->particles().w[i], b.sim->particles().w[i]) << i;
    }
  }
  SetPassLevelForTesting(PassLevel::kAvx512);  // no cap: what the CPU has
}

TEST(DischargeOptions, RejectsBadInput) {
  DischargeOptions o = Small(2, 0.1);
  std::string why;
  EXPECT_TRUE(o.IsValid(&why)) << why;
  o.blocks = 0;
  EXPECT_FALSE(o.IsValid(&why));
  o = Small(2, 0.1);
  o.zones.count = 1;
  EXPECT_FALSE(o.IsValid(&why));
  o = Small(2, 0.1);
  o.block_file.clear();
  EXPECT_FALSE(o.IsValid(&why));
  o = Small(2, 0.01);  // 10000 snapshots of a 0.01 s run: two per 2 us step
  o.snapshots = 10000;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("at most one per time step"), std::string::npos) << why;
  o.snapshots = 5000;  // one per step
  EXPECT_TRUE(o.IsValid(&why)) << why;
  EXPECT_THROW(ReadDischargeBlock("/nonexistent/block.h5"), Error);
}

}  // namespace
}  // namespace bpm

namespace bpm {
namespace {

// The run reports the scene's time-step limits, and a step above the recommended one is warned
// about (in metrics.json and through the log) before the first step.
TEST(DischargeRun, ReportsTheTimeStepLimitsAndWarnsAboveTheRecommendedStep) {
  DischargeOptions o = Small(1, 2e-4);
  std::vector<std::string> lines;
  o.log = [&](const std::string& l) { lines.push_back(l); };
  const DischargeSummary ok = RunDischarge(o);
  ASSERT_GT(ok.time_step.recommended, 0.0);
  EXPECT_LE(o.dt, ok.time_step.recommended) << "the paper's 2e-6 s is inside the limits";
  EXPECT_TRUE(ok.warnings.empty());
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines[0].find("Rayleigh"), std::string::npos) << lines[0];
  const nlohmann::json j = ok.ToJson();
  EXPECT_DOUBLE_EQ(j["time_step"]["recommended_s"].get<double>(), ok.time_step.recommended);

  o.dt = 1.5 * ok.time_step.recommended;
  lines.clear();
  const DischargeSummary big = RunDischarge(o);
  ASSERT_EQ(big.warnings.size(), 1u);
  EXPECT_NE(big.warnings[0].find("exceeds the recommended"), std::string::npos) << big.warnings[0];
  EXPECT_EQ(big.ToJson()["warnings"].size(), 1u);
  EXPECT_NE(lines.back().find("warning"), std::string::npos);
}

}  // namespace
}  // namespace bpm

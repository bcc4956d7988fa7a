// Discharge scene and short runs: wheel motion, block placement, mass bookkeeping, determinism.
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

#include "bond_model/error.h"
#include "discharge/discharge_run.h"

namespace bpm {
namespace {

const std::string kBlock = std::string(BPMCAL_SOURCE_DIR) + "/experiments_data/block_seed1.h5";

DischargeOptions Small(int blocks, double duration) {
  DischargeOptions o;
  o.block_file = kBlock;
  o.blocks = blocks;
  o.duration = duration;
  o.threads = 1;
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
  DischargeOptions o = Small(2, 0.05);
  const DischargeSummary s = RunDischarge(o);
  EXPECT_EQ(s.census.total(), s.spheres);
  EXPECT_EQ(s.census.landed, static_cast<int>(s.landings.size()));
  EXPECT_GT(s.block_mass, 0.0);
  EXPECT_LE(s.landed_mass + s.removed_mass, s.block_mass * (1 + 1e-12));
  EXPECT_GE(s.broken_bond_fraction, 0.0);
  EXPECT_LE(s.broken_bond_fraction, 1.0);
  EXPECT_FALSE(s.samples.empty());
}

TEST(DischargeRun, WritesTheRunFolder) {
  DischargeOptions o = Small(2, 0.02);
  o.output_interval = 0.01;
  o.out_dir = std::filesystem::path(BPMCAL_TEST_TMP) / "discharge_run_folder";
  RunDischarge(o);
  for (const char* f : {"metrics.json", "mass_flow.csv", "mass_flow.svg", "broken_bonds.csv",
                        "zone_masses.csv", "zone_masses.svg", "run.h5", "run.xdmf",
                        "manifest.json"}) {
    EXPECT_TRUE(std::filesystem::exists(o.out_dir / f)) << f;
  }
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
  EXPECT_THROW(ReadDischargeBlock("/nonexistent/block.h5"), Error);
}

}  // namespace
}  // namespace bpm

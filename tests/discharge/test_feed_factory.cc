// The feed factory (discharge/run/feed_factory.h): items created when due, never overlapping
// what is in play, waiting while the region is full, every sphere counted.
#include <gtest/gtest.h>

#include "discharge/run/discharge_run.h"
#include "paper/defaults.h"
#include "util/error.h"

namespace bpm {
namespace {

const std::string kBlock = std::string(BPMCAL_SOURCE_DIR) + "/experiments_data/block_seed1.h5";

// Spheres of different items (blocks are groups >= 0, each fill granule its own item) that
// overlap; the bonded spheres of one block may.
int OverlapsBetweenItems(const Simulation& sim) {
  const Particles& p = sim.particles();
  int n = 0;
  for (int i = 0; i < p.size(); ++i) {
    if (!p.active[i]) continue;
    for (int j = i + 1; j < p.size(); ++j) {
      if (!p.active[j] || (p.group[i] >= 0 && p.group[i] == p.group[j])) continue;
      const double s = p.radius[i] + p.radius[j];
      n += (p.x[i] - p.x[j]).squaredNorm() < s * s ? 1 : 0;
    }
  }
  return n;
}

TEST(FeedFactory, CreatesTheFillAndTheBlocksWhenDueWithoutOverlapAtTheFeedSpeed) {
  DischargeOptions o;
  o.block_file = kBlock;
  o.blocks = 2;
  o.threads = 1;
  o.feed.fill_mass = 2e-3;   // 272 granules of 7.4 mg
  o.feed.fill_time = 0.02;   // due over the first 20 ms (0.1 kg/s)
  o.feed.block_time = 0.01;
  DischargeScene sc = BuildDischargeScene(o, ReadDischargeBlock(kBlock));
  Simulation& sim = *sc.sim;
  std::vector<std::uint8_t> state = sc.initial_state;
  const int n = sim.particles().size();
  ASSERT_EQ(sc.feed.items(), 2 + (n - sc.block_spheres));
  EXPECT_EQ(sc.feed.waiting(state), sc.feed.items());
  double first_block = -1.0;
  int tries_that_created = 0;
  sc.feed.Create(sim, &state);
  while (sim.time() < 0.03) {
    sim.Step();
    const double t = sim.time();
    const int made = sc.feed.Create(sim, &state);
    if (made == 0) continue;
    ++tries_that_created;
    ASSERT_EQ(OverlapsBetweenItems(sim), 0) << "t = " << t;
    if (first_block < 0.0 && state[0] == kInPlay) {
      first_block = t;
      EXPECT_DOUBLE_EQ(sim.particles().v[0].z(), -o.block_drop_speed);
      EXPECT_GT(sim.particles().x[0].z(), o.discharger.top_z);
    }
    // Nothing is created before it is due: the fill's k-th granule at k m / rate.
    int fill_in = 0;
    for (int i = sc.block_spheres; i < n; ++i) fill_in += state[i] != kWaiting ? 1 : 0;
    const int fill = n - sc.block_spheres;
    EXPECT_LE(fill_in, static_cast<int>(t / o.feed.fill_time * (fill - 1)) + 1) << "t = " << t;
  }
  EXPECT_GE(tries_that_created, 10);
  EXPECT_GE(first_block, o.feed.block_time);
  EXPECT_LT(first_block, o.feed.block_time + o.feed.check_interval + 1e-9);
  EXPECT_EQ(sc.feed.waiting(state), 0);
  for (int i = 0; i < n; ++i) EXPECT_EQ(sim.particles().active[i], state[i] == kInPlay) << i;
  EXPECT_EQ(sim.broken_bond_count(), 0) << "blocks are created stress-free and intact";
}

TEST(FeedFactory, AnItemWaitsWhileTheRegionIsFullAndIsCreatedWhenItClears) {
  Simulation sim(paper::Materials(), SimulationOptions{});
  FeedRegion region;
  region.lo = Vec3(0.0, 0.0, 0.0);
  region.hi = Vec3(0.01, 0.01, 0.01);
  FeedFactory f(region, 0.6, /*check_steps=*/1, /*attempts=*/50, /*seed=*/7);
  ParticleSpec plug;  // fills the whole region
  plug.radius = 0.02;
  plug.position = Vec3(0.005, 0.005, 0.005);
  plug.fixed = true;
  sim.AddParticle(plug);
  ParticleSpec g;
  g.radius = 0.001;
  g.position = Vec3(0.005, 0.005, 0.005);
  const int k = sim.AddParticle(g);
  sim.Deactivate(k);
  f.Add(0.0, k, {Vec3::Zero()}, {g.radius});
  std::vector<std::uint8_t> state = {kInPlay, kWaiting};
  EXPECT_EQ(f.Create(sim, &state), 0);
  EXPECT_EQ(state[1], kWaiting);
  EXPECT_FALSE(sim.particles().active[k]);
  sim.Deactivate(0);
  state[0] = kRemoved;
  EXPECT_EQ(f.Create(sim, &state), 1);
  EXPECT_EQ(state[1], kInPlay);
  EXPECT_TRUE(sim.particles().active[k]);
  const Vec3 x = sim.particles().x[k];
  EXPECT_TRUE((x.array() >= 0.001 - 1e-15).all() && (x.array() <= 0.009 + 1e-15).all()) << x;
  EXPECT_DOUBLE_EQ(sim.particles().v[k].z(), -0.6);
}

TEST(FeedFactory, RefusesAFillTheBoxCannotHoldAndNamesTheUnit) {
  DischargeOptions o;
  o.block_file = kBlock;
  o.feed.fill_mass = 100.0;  // 100 kg: meant 100 g
  try {
    BuildDischargeScene(o, ReadDischargeBlock(kBlock));
    FAIL() << "expected a refusal";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kInput);
    EXPECT_NE(std::string(e.what()).find("--fill-mass is in grams"), std::string::npos) << e.what();
  }
  o.feed.fill_mass = -1e-3;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("fill mass"), std::string::npos) << why;
}

TEST(FeedFactory, OneAndTwoThreadsCreateAndMoveTheSameBits) {
  DischargeOptions o;
  o.block_file = kBlock;
  o.blocks = 3;  // 546 block spheres + 136 fill: above kParallelMin
  o.feed.fill_mass = 1e-3;
  o.feed.fill_time = 0.005;
  o.feed.block_time = 0.002;
  o.duration = 0.01;
  o.snapshots = 0;
  o.threads = 1;
  const DischargeSummary a = RunDischarge(o);
  o.threads = 2;
  const DischargeSummary b = RunDischarge(o);
  EXPECT_EQ(a.census.waiting, 0);
  EXPECT_EQ(a.census.in_discharger, b.census.in_discharger);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k)
    EXPECT_EQ(a.samples[k].wheel_torque, b.samples[k].wheel_torque) << k;
}

TEST(FeedHash, GivesUniformsInTheUnitIntervalThatDependOnEveryArgument) {
  double u[3], v[3];
  HashUniforms(1, 2, 3, 4, u);
  for (double x : u) EXPECT_TRUE(x >= 0.0 && x < 1.0);
  for (int arg = 0; arg < 4; ++arg) {
    HashUniforms(1 + (arg == 0), 2 + (arg == 1), 3 + (arg == 2), 4 + (arg == 3), v);
    EXPECT_NE(u[0], v[0]) << arg;
  }
}

}  // namespace
}  // namespace bpm

// The thread governor (bond_model/step/thread_governor.h) against machines modelled by their
// steps per second on each team size: it keeps all threads on an idle machine and pays little
// for its trials there, drops to one thread when another program makes two slower than one,
// finds the change when the load comes mid-run; and a run whose team size it changes gives the
// bits of a one-thread run.
#include <gtest/gtest.h>

#include <omp.h>

#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <vector>

#include "bond_model/step/run_loop.h"
#include "bond_model/step/thread_governor.h"

namespace bpm {
namespace {

// Steps a modelled machine for `seconds` of wall time: `rate(threads, t)` steps/s. Returns the
// wall seconds spent on each team size (index = threads).
struct Drive {
  std::vector<double> seconds_on;
  int kept_at_end = 0;
};

Drive RunModel(ThreadGovernorOptions o, double seconds,
               const std::function<double(int, double)>& rate) {
  ThreadGovernor g(o);
  Drive d;
  d.seconds_on.assign(o.max_threads + 1, 0.0);
  double t = 0;
  long long steps = 0;
  while (t < seconds) {
    const double dt = 1.0 / rate(g.threads(), t);
    d.seconds_on[g.threads()] += dt;
    t += dt;
    g.Tick(++steps, t);
  }
  d.kept_at_end = g.kept();
  return d;
}

double Idle(int threads, double) { return threads == 2 ? 3161.0 : 1760.0; }  // benchmarks.md
double Busy(int threads, double) { return threads == 2 ? 727.0 : 1733.0; }

TEST(ThreadGovernor, OnAnIdleMachineItKeepsAllThreadsAndTrialsCostUnderOnePercent) {
  ThreadGovernorOptions o;
  o.max_threads = 2;
  const Drive d = RunModel(o, 600.0, Idle);
  EXPECT_EQ(d.kept_at_end, 2);
  // Steps lost to the one-thread trials: time on 1 thread x (1 - 1760 / 3161).
  const double lost = d.seconds_on[1] * (1.0 - 1760.0 / 3161.0) / 600.0;
  EXPECT_LT(lost, 0.01) << d.seconds_on[1] << " s of 600 on one thread";
  EXPECT_GT(d.seconds_on[1], 0.0);  // it did try
}

TEST(ThreadGovernor, WhenTwoThreadsAreSlowerThanOneItDropsToOneAtTheFirstTrial) {
  ThreadGovernorOptions o;
  o.max_threads = 2;
  const Drive d = RunModel(o, 120.0, Busy);
  EXPECT_EQ(d.kept_at_end, 1);
  // The first trial comes after first_wait_windows windows (+ settling): about 4.5 s on two.
  EXPECT_LT(d.seconds_on[2], (o.first_wait_windows + 2) * o.window_s + 3 * o.window_s);
}

TEST(ThreadGovernor, ALoadThatComesMidRunIsFoundWithinTheLongestWait) {
  ThreadGovernorOptions o;
  o.max_threads = 2;
  // Idle for 100 s (the waits grow to their longest), then busy.
  const auto rate = [](int threads, double t) { return t < 100.0 ? Idle(threads, t) : Busy(threads, t); };
  ThreadGovernor g(o);
  double t = 0, found = -1;
  long long steps = 0;
  while (t < 300.0) {
    t += 1.0 / rate(g.threads(), t);
    g.Tick(++steps, t);
    if (t > 100.0 && found < 0 && g.kept() == 1) found = t;
  }
  ASSERT_GT(found, 0.0);
  EXPECT_LT(found - 100.0, (o.max_wait_windows + 3) * o.window_s);
  EXPECT_EQ(g.kept(), 1);
}

TEST(ThreadGovernor, GoesBackUpWhenTheLoadLeaves) {
  ThreadGovernorOptions o;
  o.max_threads = 2;
  const auto rate = [](int threads, double t) { return t < 30.0 ? Busy(threads, t) : Idle(threads, t); };
  EXPECT_EQ(RunModel(o, 200.0, rate).kept_at_end, 2);
}

TEST(ThreadGovernor, OneThreadAllowedIsNeverChanged) {
  ThreadGovernorOptions o;
  o.max_threads = 1;
  const Drive d = RunModel(o, 60.0, Busy);
  EXPECT_EQ(d.kept_at_end, 1);
  EXPECT_DOUBLE_EQ(d.seconds_on[1], [&] { double s = 0; for (double x : d.seconds_on) s += x; return s; }());
}

TEST(ThreadGovernor, WithManyThreadsItTriesHalfAndDouble) {
  ThreadGovernorOptions o;
  o.max_threads = 8;
  // Best at 4 (8 oversubscribes the machine): it settles there from 8.
  const auto rate = [](int threads, double) {
    return threads == 1 ? 1000.0 : threads == 2 ? 1800.0 : threads == 4 ? 3000.0 : 1500.0;
  };
  EXPECT_EQ(RunModel(o, 300.0, rate).kept_at_end, 4);
}

// A falling lattice over a floor: more spheres than kParallelMin, so the passes run in parallel.
std::unique_ptr<Simulation> Lattice() {
  MaterialTable m;
  m.AddMaterial({"urea", 1320.0, 8.55e7, 0.25});
  Interaction in;
  in.material_a = in.material_b = "urea";
  in.restitution = 0.3;
  in.static_friction = 0.4;
  m.SetInteraction(in);
  SimulationOptions so;
  so.dt = 2e-6;
  auto sim = std::make_unique<Simulation>(m, so);
  const double r = 1.1e-3, sp = 2.05 * r;
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 10; ++i) {
        ParticleSpec p;
        p.radius = r;
        p.position = Vec3((i + 0.5) * sp, (j + 0.5) * sp + 0.1 * r * (k % 2), r + k * sp);
        p.velocity = Vec3(0.01 * (i - 4), 0.02 * (j - 4), -0.5);
        sim->AddParticle(p);
      }
  Wall floor;
  floor.name = "floor";
  sim->AddWall(floor);
  return sim;
}

TEST(ThreadGovernor, ARunWhoseTeamSizeChangesGivesTheBitsOfAOneThreadRun) {
  const int steps = 3000;
  omp_set_num_threads(1);
  auto ref = Lattice();
  for (int k = 0; k < steps; ++k) ref->Step();

  auto sim = Lattice();
  sim->mutable_options().threads = 2;
  RunLoopOptions lo;
  lo.total_steps = steps;
  lo.governor.window_s = 0.0;  // a window every 32 steps, a trial every other window
  lo.governor.min_window_steps = 32;
  lo.governor.first_wait_windows = 1;
  lo.governor.max_wait_windows = 1;
  lo.governor.settle_steps = 0;
  RunLoop loop(sim.get(), lo, {});
  loop.Start();
  loop.Run();
  EXPECT_GT(loop.governor().trials(), 10);
  for (int i = 0; i < ref->particles().size(); ++i) {
    ASSERT_EQ(std::memcmp(&ref->particles().x[i], &sim->particles().x[i], sizeof(Vec3)), 0) << i;
    ASSERT_EQ(std::memcmp(&ref->particles().v[i], &sim->particles().v[i], sizeof(Vec3)), 0) << i;
  }
  omp_set_num_threads(1);
}

}  // namespace
}  // namespace bpm

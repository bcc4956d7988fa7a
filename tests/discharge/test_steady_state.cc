// The steady-state detector (discharge/run/steady_state.h) on synthetic flow series whose
// transient is known, and the steady zones on synthetic landings.
#include <gtest/gtest.h>

#include <cmath>

#include "discharge/run/steady_state.h"

namespace bpm {
namespace {

// A deterministic +-5 % wiggle (no random stream: the test is the same on every machine).
double Wiggle(int k) { return 0.05 * std::sin(1.7 * k) * std::cos(0.37 * k); }

TEST(MserTruncation, CutsARampThenPlateauNearTheEndOfTheRamp) {
  // 0.05 s samples over 10 s: the flow climbs linearly to 1 over 2 s, then stays at 1 +- 5 %.
  std::vector<double> x;
  for (int k = 0; k < 200; ++k) {
    const double t = 0.05 * (k + 1);
    x.push_back(std::min(1.0, t / 2.0) * (1.0 + Wiggle(k)));
  }
  const MserCut cut = MserTruncation(x);
  ASSERT_TRUE(cut.settled);
  EXPECT_GE(cut.start, 25);  // at least 1.25 s of the 2 s ramp is cut
  EXPECT_LE(cut.start, 50);  // and nothing much of the plateau
  EXPECT_NEAR(cut.mean, 1.0, 0.02);
}

TEST(MserTruncation, KeepsAStationarySeriesWhole) {
  std::vector<double> x;
  for (int k = 0; k < 100; ++k) x.push_back(2.0 + Wiggle(k));
  const MserCut cut = MserTruncation(x);
  ASSERT_TRUE(cut.settled);
  EXPECT_LE(cut.start, 10);
}

TEST(MserTruncation, FindsNoSteadyStateInARampThatNeverEnds) {
  std::vector<double> x;
  for (int k = 0; k < 200; ++k) x.push_back(0.01 * k * (1.0 + Wiggle(k)));
  EXPECT_FALSE(MserTruncation(x).settled);
}

TEST(MserTruncation, NeedsFourBatches) {
  EXPECT_FALSE(MserTruncation(std::vector<double>(19, 1.0)).settled);
  EXPECT_TRUE(MserTruncation(std::vector<double>(20, 1.0)).settled);
}

TEST(SteadyDischarge, GivesTheMassPerRevolutionAndTheCvOfZonesLaidAfterTheTransient) {
  // 10 s at 21 r/min; the flow ramps up over 1 s to 2 g/s; granules of 0.01 g land at the
  // flow's pace under the outlet (ground coordinate v t).
  const double v = 0.75, rpm = 21.0, q = 2e-3, m = 1e-5;
  std::vector<double> time, flow;
  std::vector<GroundLanding> landings;
  double due = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double t0 = 0.05 * k, t1 = 0.05 * (k + 1);
    const double f = q * std::min(1.0, t1 / 1.0);
    double landed = 0.0;
    for (due = std::max(due, t0); due < t1; due += m / f) {
      landings.push_back({due, v * due, m});
      landed += m;
    }
    time.push_back(t1);
    flow.push_back(landed / 0.05);
  }
  ZoneLayout zones;  // 10 zones of 0.2 m from 0
  const SteadyDischarge s = FindSteadyDischarge(time, flow, landings, zones, v, rpm);
  ASSERT_TRUE(s.reached) << s.note;
  EXPECT_GE(s.start_time, 0.5);
  EXPECT_LE(s.start_time, 1.5);
  EXPECT_NEAR(s.mass_per_revolution, q * 60.0 / rpm, 0.02 * q * 60.0 / rpm);
  ASSERT_TRUE(s.zones_laid) << s.note;
  EXPECT_GE(s.zone_start, v * s.start_time - 1e-12);
  EXPECT_NEAR(std::fmod(s.zone_start + 1e-9, 0.2), 0.0, 1e-6);  // on the zone grid
  ASSERT_EQ(s.zone_masses.size(), 10u);
  EXPECT_LT(s.cv_percent, 2.0);  // steady, even landings: nearly equal zones
}

TEST(SteadyDischarge, SaysWhyWhenTheZonesDoNotFitTheSteadyGround) {
  std::vector<double> time, flow;
  for (int k = 0; k < 60; ++k) {  // 3 s: 2.25 m of ground, less than 2 m after any transient
    time.push_back(0.05 * (k + 1));
    flow.push_back(k < 20 ? 0.0 : 1e-3);
  }
  const SteadyDischarge s = FindSteadyDischarge(time, flow, {}, ZoneLayout{}, 0.75, 60.0);
  ASSERT_TRUE(s.reached) << s.note;
  EXPECT_FALSE(s.zones_laid);
  EXPECT_TRUE(std::isnan(s.cv_percent));
  EXPECT_NE(s.note.find("do not fit"), std::string::npos) << s.note;
}

}  // namespace
}  // namespace bpm

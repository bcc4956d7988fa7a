// The discharge run folder's plots (discharge/run/discharge_plots.h): a run in which nothing has
// landed says so, with the time it reached, instead of drawing axes around nothing.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "discharge/run/discharge_plots.h"

namespace bpm {
namespace {

DischargeSummary ShortRun() {
  DischargeSummary s;
  for (double t : {0.01, 0.02}) s.samples.push_back({t, 0.0, 0.0, 0, 0.0, 0.0});
  s.zone_masses.assign(3, 0.0);
  return s;
}

// No tick labels at all, so neither an ASCII "-1" nor a typographic "−1" can appear.
void ExpectNoTicks(const std::string& svg) {
  EXPECT_EQ(svg.find("tick\""), std::string::npos) << svg;
  EXPECT_EQ(svg.find(">-1<"), std::string::npos);
  EXPECT_EQ(svg.find(">\u22121<"), std::string::npos);
}

TEST(DischargePlots, MassFlowBeforeAnyLandingSaysNothingLandedAndWhen) {
  const std::string svg = MassFlowFigure(ShortRun()).ToSvg();
  EXPECT_NE(svg.find("no granule has landed on the ground yet (t = 0.02 s)"), std::string::npos)
      << svg;
  ExpectNoTicks(svg);
}

TEST(DischargePlots, ZoneMassesBeforeAnyLandingSaysNothingLandedAndWhen) {
  const std::string svg = ZoneMassFigure(ShortRun(), ZoneLayout{3, 0.2, 0.0}).ToSvg();
  EXPECT_NE(svg.find("no granule has landed on the ground yet (t = 0.02 s)"), std::string::npos)
      << svg;
  ExpectNoTicks(svg);
}

TEST(DischargePlots, ZoneMassesWithEveryLandingOutsideTheZonesSaysWhere) {
  DischargeSummary s = ShortRun();
  s.landings.push_back({0.015, -0.05, 1e-4});
  const std::string svg = ZoneMassFigure(s, ZoneLayout{3, 0.2, 0.0}).ToSvg();
  EXPECT_NE(svg.find("none of the 1 landings lies in the statistics zones (0 to 0.6 m)"),
            std::string::npos)
      << svg;
  ExpectNoTicks(svg);
}

TEST(DischargePlots, LandedMassIsPlottedWithoutANote) {
  DischargeSummary s = ShortRun();
  s.landings.push_back({0.015, 0.1, 1e-4});
  s.samples[1].mass_flow = 0.01;
  s.zone_masses[0] = 1e-4;
  const std::string flow = MassFlowFigure(s).ToSvg(), zones = ZoneMassFigure(s, {3, 0.2, 0.0}).ToSvg();
  EXPECT_NE(flow.find("<polyline"), std::string::npos);
  EXPECT_NE(zones.find("class=\"bar\""), std::string::npos);
  EXPECT_EQ(flow.find("no granule"), std::string::npos);
  EXPECT_EQ(zones.find("none of the"), std::string::npos);
}

}  // namespace
}  // namespace bpm

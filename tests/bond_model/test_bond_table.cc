// The [bonds] table: the writer and the reader share one field table, so whatever is written
// reads back to the same parameters, and each field is checked by name and unit.
#include <gtest/gtest.h>

#include <string>

#include "bond_model/io/bond_table.h"
#include "bond_model/step/simulation.h"
#include "paper/defaults.h"
#include "util/error.h"
#include "util/toml_reader.h"

namespace bpm {
namespace {

BondParameters ReadBack(const BondParameters& b) {
  const toml::table root = ParseTomlString(BondTableToml(b), "written.toml");
  return ReadBondTable(*root.get("bonds")->as_table(), "written.toml");
}

void ExpectSame(const BondParameters& a, const BondParameters& b) {
  for (const BondField& f : kBondFields) EXPECT_EQ(a.*f.member, b.*f.member) << f.key;
  EXPECT_EQ(a.breakable, b.breakable);
}

TEST(BondTable, WhatIsWrittenReadsBackToTheSameParameters) {
  BondParameters b;
  b.normal_stiffness_per_area = 1.234567891e9;
  b.critical_shear_stress = 7.5e4;
  b.contact_radius = 1.2e-3;
  b.contact_radius_scale = 1.05;
  b.creation_time = 0.01;
  b.breakable = false;
  ExpectSame(ReadBack(b), b);
  b.disk_scale = 0.8;  // the scale, not the radius, is written and read
  b.disk_radius = 0.0;
  ExpectSame(ReadBack(b), b);
}

TEST(BondTable, DefaultsAreLeftOutOfTheWrittenTable) {
  const std::string text = BondTableToml(BondParameters{});
  EXPECT_EQ(text.find("creation_time"), std::string::npos) << text;
  EXPECT_EQ(text.find("breakable"), std::string::npos) << text;
  EXPECT_NE(text.find("disk_radius = 0.0025"), std::string::npos) << text;
}

TEST(BondTable, EveryRequiredFieldIsNamedWhenMissing) {
  for (const BondField& f : kBondFields) {
    if (f.presence != BondFieldPresence::kRequired) continue;
    std::string text = BondTableToml(BondParameters{});
    const std::size_t at = text.find(f.key);
    text.erase(at, text.find('\n', at) - at + 1);
    const toml::table root = ParseTomlString(text, "short.toml");
    try {
      ReadBondTable(*root.get("bonds")->as_table(), "short.toml");
      ADD_FAILURE() << f.key << ": no error";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(f.key), std::string::npos) << e.what();
    }
  }
}

TEST(BondParametersValid, NamesTheFieldItsBoundAndUnit) {
  BondParameters b;
  std::string why;
  EXPECT_TRUE(BondParametersValid(b, &why)) << why;
  b.critical_normal_stress = 0.0;
  EXPECT_FALSE(BondParametersValid(b, &why));
  EXPECT_EQ(why, "bonds.critical_normal_stress must be > 0 Pa");
  b = BondParameters{};
  b.creation_time = -1.0;
  EXPECT_FALSE(BondParametersValid(b, &why));
  EXPECT_EQ(why, "bonds.creation_time must be >= 0 s");
}

TEST(DiskRadiusSlip, NamesAMillimetreWrittenAsAMetreEitherWayAndPassesThePapersBond) {
  const double r = 1.1005e-3;  // the paper's granule radius
  EXPECT_EQ(DiskRadiusSlip(2.5e-3, r, r), "");  // Table 1: 2.27 x
  const std::string mm_as_m = DiskRadiusSlip(2.5, r, r);
  EXPECT_NE(mm_as_m.find("mm written as m"), std::string::npos) << mm_as_m;
  EXPECT_NE(mm_as_m.find("0.0025"), std::string::npos) << mm_as_m;
  const std::string m_as_mm = DiskRadiusSlip(2.5e-6, r, r);
  EXPECT_NE(m_as_mm.find("m written as mm"), std::string::npos) << m_as_mm;
}

TEST(Simulation, AddBondRefusesADiskRadiusInTheWrongUnit) {
  SimulationOptions o;
  o.bonds.disk_radius = 2.5;  // mm typed where metres belong
  Simulation sim(paper::Materials(), o);
  ParticleSpec a, b;
  a.radius = b.radius = 1.1e-3;
  b.position = Vec3(2.2e-3, 0.0, 0.0);
  sim.AddParticle(a);
  sim.AddParticle(b);
  try {
    sim.AddBond(0, 1);
    FAIL() << "expected an input error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kInput);
    EXPECT_NE(std::string(e.what()).find("disk_radius"), std::string::npos) << e.what();
  }
}

TEST(BondParametersJson, HoldsEveryFieldAndBreakable) {
  const nlohmann::json j = BondParametersJson(BondParameters{});
  for (const BondField& f : kBondFields) EXPECT_TRUE(j.contains(f.key)) << f.key;
  EXPECT_EQ(j.at("breakable"), true);
}

}  // namespace
}  // namespace bpm

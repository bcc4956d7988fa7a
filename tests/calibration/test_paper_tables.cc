// The paper's tables shipped as TOML in experiments_data/ agree with the compiled defaults
// (paper/defaults.h) and load through the scene reader unchanged.
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <fstream>
#include <sstream>
#include <string>

#include "bond_model/io/scene.h"
#include "paper/defaults.h"
#include "../support/file_text.h"

namespace bpm {
namespace {

const std::string kDir = BPMCAL_SOURCE_DIR "/experiments_data/";

using bpm::testing::ReadAll;

double Num(const toml::table& t, const char* key) {
  const auto v = t[key].value<double>();
  EXPECT_TRUE(v.has_value()) << key;
  return v.value_or(-1.0);
}

TEST(PaperTables, Table1MatchesTheCompiledBondDefaults) {
  const toml::table root = toml::parse_file(kDir + "table1_bond_parameters.toml");
  const toml::table& b = *root["bonds"].as_table();
  const BondParameters want = paper::Table1Bonds();
  EXPECT_EQ(Num(b, "normal_stiffness_per_area"), want.normal_stiffness_per_area);
  EXPECT_EQ(Num(b, "shear_stiffness_per_area"), want.shear_stiffness_per_area);
  EXPECT_EQ(Num(b, "critical_normal_stress"), want.critical_normal_stress);
  EXPECT_EQ(Num(b, "critical_shear_stress"), want.critical_shear_stress);
  EXPECT_EQ(Num(b, "disk_radius"), want.disk_radius);
  EXPECT_EQ(b.size(), 5u);
}

TEST(PaperTables, Table2MatchesTheCompiledInteractions) {
  const toml::table root = toml::parse_file(kDir + "table2_interactions.toml");
  const toml::array& rows = *root["interaction"].as_array();
  const Interaction want[] = {paper::UreaUrea(), paper::UreaPla(), paper::UreaGround()};
  ASSERT_EQ(rows.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const toml::table& t = *rows[k].as_table();
    EXPECT_EQ(*t["materials"][0].value<std::string>(), want[k].material_a);
    EXPECT_EQ(*t["materials"][1].value<std::string>(), want[k].material_b);
    EXPECT_EQ(Num(t, "restitution"), want[k].restitution) << k;
    EXPECT_EQ(Num(t, "static_friction"), want[k].static_friction) << k;
    EXPECT_EQ(Num(t, "rolling_friction"), want[k].rolling_friction) << k;
  }
}

TEST(PaperTables, MaterialsMatchTheCompiledMaterialsAndGranule) {
  const toml::table root = toml::parse_file(kDir + "materials.toml");
  const toml::array& mats = *root["material"].as_array();
  const Material want[] = {paper::Urea(), paper::Pla()};
  ASSERT_EQ(mats.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const toml::table& t = *mats[k].as_table();
    EXPECT_EQ(*t["name"].value<std::string>(), want[k].name);
    EXPECT_EQ(Num(t, "density"), want[k].density);
    EXPECT_EQ(Num(t, "youngs_modulus"), want[k].youngs_modulus);
    EXPECT_EQ(Num(t, "poisson_ratio"), want[k].poisson_ratio);
  }
  const toml::table& g = *root["granule"].as_table();
  EXPECT_EQ(Num(g, "diameter"), paper::kGranuleDiameter);
  // D = cbrt(L W T) (Eq. 4) and sphericity D / L (Eq. 5), to the printed digits.
  const double lwt = Num(g, "mean_length") * Num(g, "mean_width") * Num(g, "mean_thickness");
  EXPECT_NEAR(std::cbrt(lwt), Num(g, "diameter"), 0.5e-6);
  EXPECT_NEAR(Num(g, "diameter") / Num(g, "mean_length"), Num(g, "sphericity"), 0.5e-4);
}

TEST(PaperTables, FilesLoadThroughTheSceneReader) {
  std::string materials = ReadAll(kDir + "materials.toml");
  materials = materials.substr(0, materials.find("\n[granule]") + 1);  // scenes skip [granule]
  const std::string scene =
      "[simulation]\ndt = 2e-6\nduration = 1e-3\n" + materials +
      "[[material]]\nname = \"ground\"\ndensity = 1240.0\nyoungs_modulus = 1.3e9\n"
      "poisson_ratio = 0.43\n" +
      ReadAll(kDir + "table2_interactions.toml") + ReadAll(kDir + "table1_bond_parameters.toml") +
      "[[particle]]\nmaterial = \"urea\"\nradius = 1.1005e-3\nposition = [0.0, 0.0, 0.01]\n";
  const Scene s = LoadSceneFromString(scene, "paper_tables.toml");
  EXPECT_TRUE(s.has_bonds);
  EXPECT_EQ(s.options.bonds.disk_radius, 2.5e-3);
  EXPECT_EQ(s.options.bonds.critical_shear_stress, 8e4);
  EXPECT_EQ(s.materials.size(), 3);
}

}  // namespace
}  // namespace bpm

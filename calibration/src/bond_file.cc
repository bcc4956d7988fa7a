#include "calibration/bond_file.h"

#include <sstream>

#include "bond_model/atomic_file.h"
#include "bond_model/error.h"
#include "bond_model/toml_reader.h"

namespace bpm {

BondParameters ReadBondFile(const std::string& path) {
  const toml::table root = ParseTomlFile(path);
  const toml::table* t = root["bonds"].as_table();
  if (!t) ThrowInputAt(path, 1, "[bonds]", "required table is missing");
  TomlTableReader r(*t, path, "[bonds]");
  BondParameters b;
  b.normal_stiffness_per_area = r.RequiredNumber("normal_stiffness_per_area");
  r.RequirePositive("normal_stiffness_per_area", b.normal_stiffness_per_area);
  b.shear_stiffness_per_area = r.RequiredNumber("shear_stiffness_per_area");
  r.RequirePositive("shear_stiffness_per_area", b.shear_stiffness_per_area);
  b.critical_normal_stress = r.RequiredNumber("critical_normal_stress");
  r.RequirePositive("critical_normal_stress", b.critical_normal_stress);
  b.critical_shear_stress = r.RequiredNumber("critical_shear_stress");
  r.RequirePositive("critical_shear_stress", b.critical_shear_stress);
  const bool has_r = r.Has("disk_radius"), has_s = r.Has("disk_scale");
  if (has_r == has_s) r.Fail("disk_radius", "give exactly one of disk_radius (m) or disk_scale");
  b.disk_radius = r.Number("disk_radius", 0.0);
  b.disk_scale = r.Number("disk_scale", 0.0);
  if (has_r) r.RequirePositive("disk_radius", b.disk_radius);
  if (has_s) r.RequirePositive("disk_scale", b.disk_scale);
  b.contact_radius_scale = r.Number("contact_radius_scale", 1.0);
  if (b.contact_radius_scale < 1.0) r.Fail("contact_radius_scale", "must be >= 1");
  b.contact_radius = r.Number("contact_radius", 0.0);
  b.creation_time = r.Number("creation_time", 0.0);
  b.breakable = r.Bool("breakable", true);
  r.Finish();
  return b;
}

std::string BondTable(const BondParameters& b) {
  std::ostringstream s;
  s.precision(9);
  s << "[bonds]\n"
    << "normal_stiffness_per_area = " << b.normal_stiffness_per_area << "  # N/m^3\n"
    << "shear_stiffness_per_area = " << b.shear_stiffness_per_area << "  # N/m^3\n"
    << "critical_normal_stress = " << b.critical_normal_stress << "  # Pa\n"
    << "critical_shear_stress = " << b.critical_shear_stress << "  # Pa\n";
  if (b.disk_scale > 0.0) s << "disk_scale = " << b.disk_scale << "  # x smaller radius\n";
  else s << "disk_radius = " << b.disk_radius << "  # m\n";
  return s.str();
}

void WriteBondFile(const std::string& path, const BondParameters& b,
                   const std::string& header_comment, const std::string& extra_toml) {
  std::string text;
  std::istringstream lines(header_comment);
  for (std::string line; std::getline(lines, line);) text += "# " + line + "\n";
  text += BondTable(b);
  if (!extra_toml.empty()) text += "\n" + extra_toml;
  WriteTextAtomically(path, text);
}

}  // namespace bpm

#include "bond_model/bond_table.h"

#include "bond_model/error.h"
#include "bond_model/toml_reader.h"

namespace bpm {

BondParameters ReadBondTable(const toml::table& t, const std::string& file) {
  TomlTableReader r(t, file, "[bonds]");
  BondParameters b;
  b.creation_time = r.Number("creation_time", 0.0);
  r.RequireNonNegative("creation_time", b.creation_time);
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
  b.contact_radius = r.Number("contact_radius", 0.0);
  r.RequireNonNegative("contact_radius", b.contact_radius);
  b.contact_radius_scale = r.Number("contact_radius_scale", 1.0);
  if (b.contact_radius_scale < 1.0) r.Fail("contact_radius_scale", "must be >= 1");
  b.breakable = r.Bool("breakable", true);
  r.Finish();
  return b;
}

BondParameters ReadBondFile(const std::string& path) {
  const toml::table root = ParseTomlFile(path);
  const toml::node* n = root.get("bonds");
  if (!n || !n->as_table()) ThrowInputAt(path, 1, "[bonds]", "required table is missing");
  return ReadBondTable(*n->as_table(), path);
}

}  // namespace bpm

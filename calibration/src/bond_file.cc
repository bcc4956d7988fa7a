#include "calibration/bond_file.h"

#include <sstream>

#include "bond_model/atomic_file.h"
#include "bond_model/error.h"
#include "bond_model/toml_reader.h"

namespace bpm {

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

#include "bond_model/io/bond_table.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "util/atomic_file.h"
#include "util/error.h"
#include "util/toml_reader.h"

namespace bpm {
namespace {

// The shortest of 9 to 17 significant digits that reads back to v exactly: the short form for
// values people type, every bit for fitted ones.
std::string ExactNumber(double v) {
  char buf[32];
  for (int digits = 9; digits < 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) return buf;
  }
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The field's value as it would be written, or false when the writer leaves it out.
bool Written(const BondField& f, const BondParameters& b) {
  const double v = b.*f.member;
  switch (f.presence) {
    case BondFieldPresence::kRequired:
      return true;
    case BondFieldPresence::kDiskRadius:  // the one in use: disk_scale wins when positive
      return (f.member == &BondParameters::disk_scale) == (b.disk_scale > 0.0);
    case BondFieldPresence::kOptional:
      return v != BondParameters{}.*f.member;
  }
  return true;
}

}  // namespace

BondParameters ReadBondTable(const toml::table& t, const std::string& file) {
  // Unknown keys first: a misspelt disk_radius would otherwise be reported as a missing one.
  for (const auto& [k, node] : t) {
    const std::string key(k.str());
    bool known = key == kBondBreakableKey;
    for (const BondField& f : kBondFields) known = known || key == f.key;
    if (!known)
      ThrowInputAt(file, static_cast<int>(node.source().begin.line), "[bonds] " + key,
                   "unknown key");
  }
  TomlTableReader r(t, file, "[bonds]");
  int disk_fields_given = 0;
  for (const BondField& f : kBondFields)
    if (f.presence == BondFieldPresence::kDiskRadius && r.Has(f.key)) ++disk_fields_given;
  if (disk_fields_given != 1)
    r.Fail("disk_radius", "give exactly one of disk_radius (m) or disk_scale");
  BondParameters b;
  for (const BondField& f : kBondFields) {
    double& v = b.*f.member;
    if (f.presence == BondFieldPresence::kRequired) {
      v = r.RequiredNumber(f.key);
    } else if (f.presence == BondFieldPresence::kDiskRadius) {
      if (!r.Has(f.key)) {
        v = 0.0;  // the other one is given
        continue;
      }
      v = r.RequiredNumber(f.key);
    } else {
      v = r.Number(f.key, v);
    }
    switch (f.bound) {
      case BondFieldBound::kPositive:
        r.RequirePositive(f.key, v);
        break;
      case BondFieldBound::kNonNegative:
        r.RequireNonNegative(f.key, v);
        break;
      case BondFieldBound::kAtLeastOne:
        if (!WithinBound(f.bound, v)) r.Fail(f.key, "must be >= 1");
        break;
    }
  }
  b.breakable = r.Bool(kBondBreakableKey, true);
  r.Finish();
  return b;
}

BondParameters ReadBondFile(const std::string& path) {
  const toml::table root = ParseTomlFile(path);
  const toml::node* n = root.get("bonds");
  if (!n || !n->as_table()) ThrowInputAt(path, 1, "[bonds]", "required table is missing");
  return ReadBondTable(*n->as_table(), path);
}

std::string BondTableToml(const BondParameters& b) {
  std::ostringstream s;
  s << "[bonds]\n";
  for (const BondField& f : kBondFields) {
    if (!Written(f, b)) continue;
    s << f.key << " = " << ExactNumber(b.*f.member);
    if (f.member == &BondParameters::disk_scale) s << "  # x smaller radius\n";
    else s << "  # " << f.unit << "\n";
  }
  if (!b.breakable) s << kBondBreakableKey << " = false\n";
  return s.str();
}

void WriteBondFile(const std::string& path, const BondParameters& b,
                   const std::string& header_comment, const std::string& extra_toml) {
  std::string text;
  std::istringstream lines(header_comment);
  for (std::string line; std::getline(lines, line);) text += "# " + line + "\n";
  text += BondTableToml(b);
  if (!extra_toml.empty()) text += "\n" + extra_toml;
  WriteTextAtomically(path, text);
}

nlohmann::json BondParametersJson(const BondParameters& b) {
  nlohmann::json j = nlohmann::json::object();
  for (const BondField& f : kBondFields) j[f.key] = b.*f.member;
  j[kBondBreakableKey] = b.breakable;
  return j;
}

}  // namespace bpm

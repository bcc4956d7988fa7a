// ValidateCalibration(): read a calibrated.toml or a report.json strictly, print it beside
// Table 1 (validate.h).
#include "calibration/fit/validate.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "bond_model/io/bond_table.h"
#include "calibration/fit/bond_parameter_space.h"
#include "paper/defaults.h"
#include "util/error.h"
#include "util/toml_reader.h"

namespace bpm {
namespace {

// What the file says of one parameter.
struct Entry {
  double value = std::nan("");
  bool fitted = false;                 // listed among the fitted parameters
  std::optional<double> std_error;     // SI; none: not fitted, or fitted without an error bar
  std::optional<bool> determined;      // when the file says
};
using Entries = std::map<BondParam, Entry>;

std::string KnownNames() {
  std::string s;
  for (BondParam p : kAllBondParams) s += std::string(s.empty() ? "" : ", ") + Name(p);
  return s;
}

BondParam ParamOrFail(const std::string& file, const std::string& where, const std::string& name) {
  const auto p = ParseBondParam(name);
  if (!p || name != Name(*p))
    ThrowInput(file + ": " + where + ": unknown bond parameter '" + name + "' (expected one of " +
               KnownNames() + ")");
  return *p;
}

// report.json: "bonds" (all five values), "parameters" (the fitted ones: name, std_error as a
// number or null, determined) and "fixed" (names of the parameters held at their start).
Entries ReadReportJson(const std::string& path) {
  std::ifstream in(path);
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    ThrowInput(path + ": not valid JSON: " + e.what());
  }
  if (!j.is_object() || !j.contains("bonds") || !j["bonds"].is_object())
    ThrowInput(path + ": no \"bonds\" object (expected a report.json written by bpmcal calibrate)");
  Entries out;
  for (auto& [k, v] : j["bonds"].items()) {
    const BondParam p = ParamOrFail(path, "bonds." + k, k);
    if (!v.is_number()) ThrowInput(path + ": bonds." + k + ": expected a number (SI), got " + v.dump());
    out[p].value = v.get<double>();
  }
  for (BondParam p : kAllBondParams)
    if (!out.count(p)) ThrowInput(path + ": bonds." + Name(p) + ": missing (expected all five bond parameters)");
  if (j.contains("parameters")) {
    if (!j["parameters"].is_array()) ThrowInput(path + ": parameters: expected an array");
    int k = 0;
    for (const auto& e : j["parameters"]) {
      const std::string where = "parameters[" + std::to_string(k++) + "]";
      if (!e.is_object() || !e.contains("name") || !e["name"].is_string())
        ThrowInput(path + ": " + where + ": expected an object with a \"name\"");
      const BondParam p = ParamOrFail(path, where + ".name", e["name"].get<std::string>());
      Entry& en = out[p];
      en.fitted = true;
      if (e.contains("std_error")) {
        const auto& se = e["std_error"];
        if (se.is_number()) en.std_error = se.get<double>();
        else if (!se.is_null())
          ThrowInput(path + ": " + where + ".std_error: expected a number or null, got " + se.dump());
      }
      if (e.contains("determined")) {
        if (!e["determined"].is_boolean())
          ThrowInput(path + ": " + where + ".determined: expected true or false, got " +
                     e["determined"].dump());
        en.determined = e["determined"].get<bool>();
      }
    }
  }
  if (j.contains("fixed")) {
    if (!j["fixed"].is_array()) ThrowInput(path + ": fixed: expected an array of parameter names");
    for (const auto& f : j["fixed"]) {
      if (!f.is_string()) ThrowInput(path + ": fixed: expected parameter names, got " + f.dump());
      const BondParam p = ParamOrFail(path, "fixed", f.get<std::string>());
      if (out[p].fitted)
        ThrowInput(path + ": fixed: " + Name(p) + " is also listed among the fitted parameters");
    }
  }
  return out;
}

// calibrated.toml: [bonds] by the strict bond reader; [calibration]: final_cost, evaluations,
// rms_relative_residual, NAME_std_error per fitted parameter, fixed and not_determined (arrays
// of names), as calibration_report.cc writes them.
Entries ReadCalibratedToml(const std::string& path) {
  const toml::table root = ParseTomlFile(path);
  for (const auto& [k, v] : root)
    if (k.str() != "bonds" && k.str() != "calibration")
      ThrowInputAt(path, static_cast<int>(v.source().begin.line), std::string(k.str()),
                   "unknown top-level key or table (expected [bonds] and [calibration])");
  const BondParameters read = ReadBondFile(path);
  Entries out;
  for (BondParam p : kAllBondParams) out[p].value = Get(read, p);
  const toml::node* n = root.get("calibration");
  if (!n) return out;  // a plain [bonds] file: nothing was fitted by it
  const toml::table* c = n->as_table();
  if (!c) ThrowInputAt(path, static_cast<int>(n->source().begin.line), "calibration",
                       "expected a table [calibration]");
  std::set<std::string> known = {"final_cost", "evaluations", "rms_relative_residual", "fixed",
                                 "not_determined"};
  for (BondParam p : kAllBondParams) known.insert(std::string(Name(p)) + "_std_error");
  for (const auto& [k, v] : *c) {
    const std::string key(k.str());
    if (known.count(key)) continue;
    std::string expected;
    for (const auto& q : known) expected += (expected.empty() ? "" : ", ") + q;
    ThrowInputAt(path, static_cast<int>(v.source().begin.line), "[calibration] " + key,
                 "unknown key (expected one of " + expected + ")");
  }
  TomlTableReader r(*c, path, "[calibration]");
  for (BondParam p : kAllBondParams) {
    const std::string key = std::string(Name(p)) + "_std_error";
    if (!r.Has(key)) continue;
    out[p].fitted = true;
    // inf or nan (a parameter whose error is not estimable) is a fitted one without an error bar.
    const toml::node* v = c->get(key);
    std::optional<double> se = v->value_exact<double>();
    if (!se)
      if (auto i = v->value_exact<int64_t>()) se = static_cast<double>(*i);
    if (!se) r.Fail(key, "expected a number (the standard error in SI units, or inf/nan)");
    if (std::isfinite(*se)) out[p].std_error = *se;
  }
  for (const auto& name : r.StringArray("fixed")) {
    const BondParam p = ParamOrFail(path, "[calibration] fixed", name);
    if (out[p].fitted) r.Fail("fixed", std::string(Name(p)) + " also has a standard error (fitted)");
  }
  for (const auto& name : r.StringArray("not_determined")) {
    const BondParam p = ParamOrFail(path, "[calibration] not_determined", name);
    if (!out[p].fitted) r.Fail("not_determined", std::string(Name(p)) + " was not fitted");
    out[p].determined = false;
  }
  // A file that lists the undetermined ones: every other fitted parameter is determined. (An
  // older calibrated.toml without the list says it only in a comment: status unknown.)
  if (r.Has("not_determined"))
    for (auto& [p, e] : out)
      if (e.fitted && !e.determined) e.determined = true;
  return out;
}

}  // namespace

std::string ValidateCalibration(const std::string& path) {
  if (!std::filesystem::exists(path)) ThrowInput(path + ": file not found");
  if (std::filesystem::is_directory(path))
    ThrowInput(path + ": is a folder (expected its calibrated.toml or report.json)");
  const Entries entries = std::filesystem::path(path).extension() == ".json"
                              ? ReadReportJson(path)
                              : ReadCalibratedToml(path);
  const BondParameters t1 = paper::Table1Bonds();
  std::ostringstream s;
  s << "parameter                      Table 1      calibrated   rel.diff    std.error   |diff|/se   "
       "status\n";
  for (BondParam p : kAllBondParams) {
    const Entry& e = entries.at(p);
    const double ref = Get(t1, p);
    char line[260];
    const double rel = 100.0 * (e.value - ref) / ref;
    if (!e.fitted) {  // not fitted: kept at its start value; no error bar to show
      std::snprintf(line, sizeof line, "%-28s %11.4g %12.4g %+9.2f %%  %10s  %9s   %s\n", Name(p),
                    ref, e.value, rel, "-", "-", "fixed (not fitted)");
    } else {
      const std::string status = !e.determined.has_value() ? "fitted"
                                 : *e.determined          ? "fitted, determined"
                                                          : "fitted, NOT determined";
      if (e.std_error && *e.std_error > 0.0)
        std::snprintf(line, sizeof line, "%-28s %11.4g %12.4g %+9.2f %%  %10.3g  %9.2f   %s\n",
                      Name(p), ref, e.value, rel, *e.std_error,
                      std::abs(e.value - ref) / *e.std_error, status.c_str());
      else
        std::snprintf(line, sizeof line, "%-28s %11.4g %12.4g %+9.2f %%  %10s  %9s   %s\n",
                      Name(p), ref, e.value, rel, "none", "-",
                      (status + " (no error bar: not estimable)").c_str());
    }
    s << line;
  }
  return s.str();
}

}  // namespace bpm

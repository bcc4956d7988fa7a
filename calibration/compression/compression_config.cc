#include "calibration/compression/compression_config.h"

#include "util/error.h"
#include "util/toml_reader.h"

namespace bpm {

CompressionOptions ReadCompressionConfig(const std::string& path,
                                         const std::vector<std::string>& also_known) {
  return ParseCompressionConfig(ParseTomlFile(path), path, also_known);
}

CompressionOptions ParseCompressionConfig(const toml::table& root, const std::string& path,
                                          const std::vector<std::string>& also_known) {
  std::vector<std::string> known = kCompressionConfigTables;
  known.insert(known.end(), also_known.begin(), also_known.end());
  RequireKnownTopLevel(root, path, known);
  CompressionOptions o;
  // No [compression] table reads as an empty one: the same defaults (accelerated, 5 mm/min).
  const toml::table empty;
  const toml::table* t = root["compression"].as_table();
  TomlTableReader r(t ? *t : empty, path, "[compression]");
  const std::string method = r.String("method", "accelerated");
  if (method == "explicit") o.method = CompressionMethod::kExplicit;
  else if (method == "accelerated") o.method = CompressionMethod::kAccelerated;
  else if (method == "quasistatic") o.method = CompressionMethod::kQuasiStatic;
  else r.Fail("method", "expected \"explicit\", \"accelerated\" or \"quasistatic\", got \"" +
                            method + "\"");
  const double speed_mm_per_min = r.Number("speed_mm_per_min", 5.0);
  r.RequirePositive("speed_mm_per_min", speed_mm_per_min);
  o.platen_speed = speed_mm_per_min * 1e-3 / 60.0;
  o.speed_factor = r.Number("speed_factor", method == "accelerated" ? kDefaultSpeedFactor : 1.0);
  if (o.speed_factor < 1.0) r.Fail("speed_factor", "must be >= 1");
  o.density_scale = r.Number("density_scale", 1.0);
  if (o.density_scale < 1.0) r.Fail("density_scale", "must be >= 1");
  o.platen_material = r.String("platen", "steel");
  if (o.platen_material != "steel" && o.platen_material != "pla")
    r.Fail("platen", "expected \"steel\" or \"pla\"");
  const double trigger_g = r.Number("trigger_force_g", 5.0);
  r.RequireNonNegative("trigger_force_g", trigger_g);
  o.trigger_force = trigger_g * 9.80665e-3;
  const double max_displacement_mm = r.Number("max_displacement_mm", 2.0);
  r.RequirePositive("max_displacement_mm", max_displacement_mm);
  o.max_displacement = max_displacement_mm * 1e-3;
  o.drop_fraction = r.Number("drop_fraction", 0.0);
  r.RequireRange("drop_fraction", o.drop_fraction, 0.0, 1.0, false, true);
  const double sample_mm = r.Number("sample_displacement_mm", 0.005);
  r.RequirePositive("sample_displacement_mm", sample_mm);
  o.sample_displacement = sample_mm * 1e-3;
  o.dt = r.Number("dt", 2e-6);
  const std::string rolling = r.String("rolling_model", "type_a");
  if (!RollingModelFromName(rolling, &o.rolling_model))
    r.Fail("rolling_model", RollingModelChoices() + ", got \"" + rolling + "\"");
  r.RequirePositive("dt", o.dt);
  o.quasistatic_rolling_eps = r.Number("quasistatic_rolling_eps", o.quasistatic_rolling_eps);
  r.RequirePositive("quasistatic_rolling_eps", o.quasistatic_rolling_eps);
  o.threads = r.IntegerInRange("threads", 0, 0, 4096);  // 0: OpenMP default
  o.gravity = r.Bool("gravity", true);
  r.Finish();
  return o;
}

}  // namespace bpm

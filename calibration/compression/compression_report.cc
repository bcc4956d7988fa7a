#include "calibration/compression/compression_report.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bond_model/io/bond_table.h"
#include "bond_model/io/hdf5_file.h"
#include "bond_model/io/hdf5_io.h"
#include "bond_model/io/run_h5_layout.h"
#include "calibration/fit/calibrate.h"
#include "calibration/fit/staged_fit.h"
#include "calibration/instrument/delimited_text.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/partial_file.h"
#include "util/plot_export.h"
#include "util/svg_plot.h"
#include "util/version.h"

namespace bpm {
namespace {

std::string CurveCsv(const CompressionResult& r) {
  std::ostringstream s;
  s.precision(9);
  s << "time_s,displacement_mm,force_N\n";
  for (std::size_t k = 0; k < r.time_s.size(); ++k)
    s << r.time_s[k] << "," << r.displacement_m[k] * 1e3 << "," << r.force_N[k] << "\n";
  return s.str();
}

// run.h5 in the layout every command shares (docs/output.md): frame 0 is the block as the test
// starts from it, /timeseries the force-time curve, /bonds the block's bonds, /compression the
// figures of summary.json that do not depend on the wall clock (the file of a rerun or a resumed
// run has the same bytes).
void WriteRunH5(const std::filesystem::path& path, const Block& block, const CompressionOptions& o,
                const CompressionResult& r, const std::optional<CompressionResult>& half) {
  h5::QuietErrors();
  WriteAtomically(path, [&](const std::filesystem::path& tmp) {
    H5Call(path, [&] {
      h5::WritableFile f(tmp, H5F_ACC_TRUNC);
      WriteRunH5Root(f, "compress", o.dt);
      const int n = block.size();
      std::vector<long long> id(n);
      for (int i = 0; i < n; ++i) id[i] = i;
      std::vector<long long> rows;
      for (const auto& b : block.bonds) rows.insert(rows.end(), {b[0], b[1]});
      const std::vector<std::size_t> pairs_shape = {block.bonds.size(), 2};
      std::vector<double> x;
      for (const Vec3& p : block.positions) x.insert(x.end(), {p.x(), p.y(), p.z()});
      std::vector<RunH5Table> t;
      t.push_back(RunH5Table::IntColumn("/frames/000000/id", id, "1"));
      RunH5Table position = RunH5Table::Column("/frames/000000/position", x, "m");
      position.shape = {static_cast<std::size_t>(n), 3};
      t.push_back(std::move(position));
      t.push_back(RunH5Table::Column("/frames/000000/radius", block.radii, "m"));
      t.push_back(RunH5Table::IntColumn("/frames/000000/vertex_index", id, "1"));
      RunH5Table intact = RunH5Table::IntColumn("/frames/000000/intact_bonds", rows, "1");
      intact.shape = pairs_shape;
      t.push_back(std::move(intact));
      t.push_back(RunH5Table::Column("/timeseries/time", r.time_s, "s"));
      t.push_back(RunH5Table::Column("/timeseries/displacement", r.displacement_m, "m"));
      t.push_back(RunH5Table::Column("/timeseries/force", r.force_N, "N"));
      RunH5Table pairs = RunH5Table::IntColumn("/bonds/pairs", rows, "1");
      pairs.shape = pairs_shape;
      t.push_back(std::move(pairs));
      t.push_back(RunH5Table::Scalar("/compression/peak_force", r.peak_force, "N"));
      t.push_back(RunH5Table::Scalar("/compression/time_at_peak", r.time_at_peak, "s"));
      t.push_back(
          RunH5Table::Scalar("/compression/displacement_at_peak", r.displacement_at_peak, "m"));
      t.push_back(
          RunH5Table::Scalar("/compression/initial_stiffness", r.initial_stiffness, "N/m"));
      t.push_back(RunH5Table::IntScalar("/compression/bonds_formed", r.bonds_formed, "1"));
      t.push_back(RunH5Table::IntScalar("/compression/bonds_broken", r.bonds_broken, "1"));
      t.push_back(RunH5Table::IntScalar("/compression/steps", r.steps, "1"));
      t.push_back(RunH5Table::Scalar("/compression/inertial_number_at_peak",
                                     r.max_inertial_number, "1"));
      t.push_back(RunH5Table::Scalar("/compression/platen_speed", o.platen_speed, "m/s"));
      t.push_back(RunH5Table::Scalar("/compression/simulated_platen_speed", o.SimulatedSpeed(),
                                     "m/s"));
      t.push_back(RunH5Table::Scalar("/compression/trigger_force", o.trigger_force, "N"));
      if (half) {
        t.push_back(RunH5Table::Column("/compression/half_speed/time", half->time_s, "s"));
        t.push_back(
            RunH5Table::Column("/compression/half_speed/displacement", half->displacement_m, "m"));
        t.push_back(RunH5Table::Column("/compression/half_speed/force", half->force_N, "N"));
      }
      WriteRunH5Tables(f, t);
      {
        const H5::Group frame = f->openGroup("/frames/000000");
        h5::SetAttribute(frame, "time", 0.0);
        h5::SetAttribute(frame, "step", 0LL);
      }
      MarkRunH5Complete(f, 1);
      f.Close();
    });
  });
}

// summary.json's "test": the kind and, in mm, the sizes of its fixtures.
nlohmann::json TestJson(const TextureTest& t) {
  nlohmann::json j = {{"kind", TextureTestName(t.kind)}};
  if (t.kind == TextureTestKind::kPunch) {
    j["probe_diameter_mm"] = t.probe_diameter * 1e3;
    j["probe_facets"] = t.segments;
  }
  if (t.kind == TextureTestKind::kBend) {
    j["span_mm"] = t.span * 1e3;
    j["knife_edge_radius_mm"] = t.knife_radius * 1e3;
    j["support_radius_mm"] = t.support_radius * 1e3;
    j["settle_time_s"] = t.settle_time;
  }
  return j;
}

std::string TestTitle(TextureTestKind kind) {
  switch (kind) {
    case TextureTestKind::kPunch: return "Punch test";
    case TextureTestKind::kBend: return "Three-point bend";
    default: return "Uniaxial compression";
  }
}

// force_time.svg: the force against time from the trigger, and the half-speed check's curve.
plot::Figure ForceTimeFigure(const CompressionOptions& o, const CompressionResult& r,
                             const std::optional<CompressionResult>& half) {
  plot::Figure fig(TestTitle(o.test.kind) + " (" + r.method + ")", "Time (s)", "Force (N)");
  fig.AddLine("simulated", r.time_s, r.force_N);
  if (half)
    fig.AddSeries({"half speed", half->time_s, half->force_N, plot::Style::kLine, "", true});
  return fig;
}

// force_distance.svg: the same force against the platen's (probe's, knife's) travel from the
// trigger, in mm, as a texture analyser shows a test.
plot::Figure ForceDistanceFigure(const CompressionOptions& o, const CompressionResult& r,
                                 const std::optional<CompressionResult>& half) {
  auto mm = [](const std::vector<double>& m) {
    std::vector<double> out(m.size());
    for (std::size_t k = 0; k < m.size(); ++k) out[k] = m[k] * 1e3;
    return out;
  };
  plot::Figure fig(TestTitle(o.test.kind) + " (" + r.method + ")", "Displacement (mm)",
                   "Force (N)");
  fig.AddLine("simulated", mm(r.displacement_m), r.force_N);
  if (half)
    fig.AddSeries({"half speed", mm(half->displacement_m), half->force_N, plot::Style::kLine, "",
                   true});
  return fig;
}

}  // namespace

void WriteCompressionOutputs(const std::string& dir, const Block& block, const BondParameters& bonds,
                             const CompressionOptions& o, const CompressionResult& r,
                             const std::optional<CompressionResult>& half) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path d(dir);
  // Each file is written as <name>.partial and all get their final names only once every one is
  // complete, summary.json last: a failure (a full disk) leaves .partial files only, and no file
  // of an earlier run in the folder beside them.
  const std::filesystem::path csv = d / "force_time.csv", summary = d / "summary.json",
                              h5 = d / "run.h5", svg = d / "force_time.svg",
                              distance_svg = d / "force_distance.svg";
  std::vector<std::filesystem::path> outputs{csv, h5};
  for (const auto& plot : {svg, distance_svg})
    for (const auto& p : plot::PlotFiles(plot)) outputs.push_back(p);
  outputs.push_back(summary);
  // summary.json first. Reverse iterators, not std::views::reverse: clang 14 (the sanitizer
  // build) cannot compile GCC 12's <ranges>.
  for (auto it = outputs.rbegin(); it != outputs.rend(); ++it) {
    const std::filesystem::path& p = *it;
    std::error_code ec;
    std::filesystem::remove(p, ec);
    if (ec) ThrowIo("cannot remove the earlier output " + p.string() + ": " + ec.message());
  }
  WriteTextAtomically(PartialPath(csv), CurveCsv(r));
  nlohmann::json j;
  j["bpmcal_version"] = std::string(kVersion) + " " + kGitHash;
  j["method"] = r.method;
  j["peak_force_N"] = r.peak_force;
  j["time_at_peak_s"] = r.time_at_peak;
  j["displacement_at_peak_mm"] = r.displacement_at_peak * 1e3;
  j["initial_stiffness_N_per_m"] = r.initial_stiffness;
  j["bonds_formed"] = r.bonds_formed;
  j["bonds_broken"] = r.bonds_broken;
  j["wall_time_s"] = r.wall_time;
  j["steps"] = r.steps;
  j["platen_speed_mm_per_min"] = o.platen_speed * 60e3;
  j["simulated_platen_speed_m_per_s"] = o.SimulatedSpeed();
  j["speed_factor"] = o.method == CompressionMethod::kAccelerated ? o.speed_factor : 1.0;
  j["density_scale"] = o.method == CompressionMethod::kAccelerated ? o.density_scale : 1.0;
  j["inertial_number_at_peak"] = r.max_inertial_number;
  j["trigger_force_N"] = o.trigger_force;
  j["test"] = TestJson(o.test);
  j["block"] = {{"granules", block.size()}, {"seed", block.options.seed},
                {"height_mm", block.height() * 1e3}, {"stats", block.stats.Report()}};
  j["bonds"] = BondTableToml(bonds);
  j["warnings"] = r.warnings;
  if (half) {
    const CurveDifference diff = CompareCurves(r, *half);
    j["rate_check"] = {{"half_speed_factor", o.speed_factor / 2},
                       {"rms_difference_before_peak_of_peak", diff.rms_before_peak},
                       {"peak_difference", diff.peak}};
  }
  WriteTextAtomically(PartialPath(summary), j.dump(2) + "\n");
  WriteRunH5(PartialPath(h5), block, o, r, half);
  plot::SavePlotFiles(ForceTimeFigure(o, r, half).ToSvg(), svg, /*as_partial=*/true);
  plot::SavePlotFiles(ForceDistanceFigure(o, r, half).ToSvg(), distance_svg, /*as_partial=*/true);
  for (const auto& p : outputs) RenameOrThrow(PartialPath(p), p);
}

CompressionResult ReadCompressionRun(const std::string& dir) {
  const std::filesystem::path d(dir);
  const std::string csv = (d / "force_time.csv").string();
  const TextLines text = DecodeText(ReadFileBytes(csv), csv);
  CompressionResult r;
  if (text.lines.empty() || text.lines[0] != "time_s,displacement_mm,force_N")
    ThrowInputAt(csv, 1, "header", "expected time_s,displacement_mm,force_N");
  for (std::size_t k = 1; k < text.lines.size(); ++k) {
    if (text.lines[k].empty()) continue;
    const auto f = SplitFields(text.lines[k], ',');
    if (f.size() != 3) ThrowInputAt(csv, k + 1, "row", "expected 3 comma-separated numbers");
    double v[3];
    for (int c = 0; c < 3; ++c) {
      std::size_t used = 0;
      try {
        v[c] = std::stod(f[c].text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != f[c].text.size() || !std::isfinite(v[c]))
        ThrowInputAt(csv, k + 1, c == 0 ? "time_s" : c == 1 ? "displacement_mm" : "force_N",
                     "expected a number, got \"" + f[c].text + "\"");
    }
    r.time_s.push_back(v[0]);
    r.displacement_m.push_back(v[1] * 1e-3);
    r.force_N.push_back(v[2]);
    if (v[2] > r.peak_force) {
      r.peak_force = v[2];
      r.time_at_peak = v[0];
      r.displacement_at_peak = v[1] * 1e-3;
    }
  }
  if (r.force_N.size() < 2) ThrowInputAt(csv, 2, "rows", "expected at least two points");
  const std::string js = (d / "summary.json").string();
  try {
    const nlohmann::json j = nlohmann::json::parse(ReadFileBytes(js));
    r.method = j.value("method", std::string());
    r.wall_time = j.value("wall_time_s", 0.0);
    r.steps = j.value("steps", 0LL);
  } catch (const nlohmann::json::exception& e) {
    ThrowInputAt(js, 1, "summary", std::string("not valid JSON: ") + e.what());
  }
  return r;
}

std::string WriteReferenceComparison(const std::string& dir, const std::string& reference_dir,
                                     const CompressionResult& ref, const CompressionResult& r) {
  const CurveDifference d = CompareCurves(ref, r);
  nlohmann::json j;
  j["reference"] = reference_dir;
  j["reference_method"] = ref.method;
  j["method"] = r.method;
  j["rms_difference_before_peak_of_peak"] = d.rms_before_peak;
  j["peak_difference"] = d.peak;
  j["peak_ratio"] = ref.peak_force > 0 ? r.peak_force / ref.peak_force : 0.0;
  j["reference_peak_N"] = ref.peak_force;
  j["peak_N"] = r.peak_force;
  j["reference_wall_time_s"] = ref.wall_time;
  j["wall_time_s"] = r.wall_time;
  j["wall_time_ratio"] = r.wall_time > 0 ? ref.wall_time / r.wall_time : 0.0;
  j["reference_steps"] = ref.steps;
  j["steps"] = r.steps;
  // The first fracture (the staged calibration's strength feature, staged_fit.h: 5-sample moving
  // average, 10 % drop): the peak of a test that ends at the break, as a texture analyser's
  // break detection does; the full-curve peak above comes from the crushing after it.
  const CalibrationOptions staged;  // its defaults, as FindDefaultStrengthFeature takes them
  const StrengthFeature fa = FindDefaultStrengthFeature(ref.force_N);
  const StrengthFeature fb = FindDefaultStrengthFeature(r.force_N);
  const bool both = fa.fracture && fb.fracture && fa.force > 0;
  nlohmann::json ff;
  ff["moving_average_samples"] = staged.peak_window;
  ff["drop_fraction"] = staged.fracture_drop;
  ff["reference_found"] = fa.fracture;
  ff["found"] = fb.fracture;
  if (fa.fracture) {
    ff["reference_force_N"] = fa.force;
    ff["reference_displacement_mm"] = ref.displacement_m[fa.index] * 1e3;
  }
  if (fb.fracture) {
    ff["force_N"] = fb.force;
    ff["displacement_mm"] = r.displacement_m[fb.index] * 1e3;
  }
  if (both) {
    ff["force_ratio"] = fb.force / fa.force;
    ff["rms_difference_before_of_fracture"] =
        RmsDifferenceUpTo(ref, r, ref.displacement_m[fa.index]) / fa.force;
  }
  j["first_fracture"] = ff;
  WriteTextAtomically(std::filesystem::path(dir) / "comparison.json", j.dump(2) + "\n");
  std::ostringstream s;
  s.precision(4);
  s << "compress: vs " << ref.method << " reference: RMS difference before peak "
    << 100 * d.rms_before_peak << " % of peak, peak ratio " << j["peak_ratio"].get<double>()
    << ", wall time " << j["wall_time_ratio"].get<double>() << "x faster\n";
  if (both)
    s << "compress: first fracture " << fb.force << " N at " << ff["displacement_mm"].get<double>()
      << " mm vs " << fa.force << " N at " << ff["reference_displacement_mm"].get<double>()
      << " mm (ratio " << ff["force_ratio"].get<double>() << "), RMS difference before it "
      << 100 * ff["rms_difference_before_of_fracture"].get<double>() << " % of it\n";
  else
    s << "compress: first fracture not found in " << (fa.fracture ? "this run" : "the reference") << "\n";
  return s.str();
}

std::string CompressionBrief(const CompressionResult& r, const std::optional<CompressionResult>& half) {
  std::ostringstream s;
  s.precision(4);
  s << "compress: method " << r.method << ", peak " << r.peak_force << " N at t = " << r.time_at_peak
    << " s (d = " << r.displacement_at_peak * 1e3 << " mm), initial stiffness "
    << r.initial_stiffness << " N/m, bonds broken " << r.bonds_broken << " / " << r.bonds_formed
    << ", " << r.steps << " steps in " << r.wall_time << " s\n";
  s << "compress: inertial number at peak " << r.max_inertial_number << "\n";
  for (const auto& w : r.warnings) s << "compress: warning: " << w << "\n";
  if (half) {
    const CurveDifference d = CompareCurves(r, *half);
    s << "compress: rate check vs half speed: RMS difference before peak " << 100 * d.rms_before_peak
      << " % of peak, peak difference " << 100 * d.peak << " %\n";
  }
  return s.str();
}

}  // namespace bpm

#include "calibration/instrument/import_folder.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "calibration/instrument/curve_ops.h"
#include "calibration/instrument/path_kind.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/plot_export.h"
#include "util/svg_plot.h"
#include "util/version.h"

namespace bpm {
namespace {

// The columns of curves.csv (after "test") and of each <test>.csv: SI, the unit in the name.
constexpr const char* kCurveColumns = "time_s,displacement_m,force_N";

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v == 0.0 ? 0.0 : v);  // no "-0" after a sign flip
  return buf;
}

// A CSV field, quoted when it holds a comma, a quote or a line break.
std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string Row(const ForceCurve& c, std::size_t i) {
  const std::string d = c.displacement_m.empty() ? "" : Num(c.displacement_m[i]);
  return Num(c.time_s[i]) + "," + d + "," + Num(c.force_N[i]);
}

std::string AllCurvesCsv(const std::vector<ForceCurve>& curves) {
  std::ostringstream out;
  out << "test," << kCurveColumns << "\n";
  for (const ForceCurve& c : curves)
    for (std::size_t i = 0; i < c.time_s.size(); ++i)
      out << CsvField(c.name) << ',' << Row(c, i) << '\n';
  return out.str();
}

std::string OneCurveCsv(const ForceCurve& c) {
  std::ostringstream out;
  out << kCurveColumns << "\n";
  for (std::size_t i = 0; i < c.time_s.size(); ++i) out << Row(c, i) << '\n';
  return out.str();
}

nlohmann::json TestJson(const ForceCurve& c, const TestInfo& t, const std::string& file) {
  const Peak p = FindPeak(c);
  nlohmann::json peak = {{"force_N", p.force_N}, {"time_s", p.time_s}, {"row", p.index + 1}};
  peak["displacement_m"] =
      std::isnan(p.displacement_m) ? nlohmann::json(nullptr) : nlohmann::json(p.displacement_m);
  return {{"name", t.name},
          {"file", file},
          {"rows", t.rows},
          {"first_line", t.first_line},
          {"last_line", t.last_line},
          {"units_in_file",
           {{"force", t.force_unit},
            {"distance",
             t.distance_unit.empty() ? nlohmann::json(nullptr) : nlohmann::json(t.distance_unit)},
            {"time", t.time_unit},
            {"from", t.units_from}}},
          {"has_displacement", !c.displacement_m.empty()},
          {"duration_s", c.time_s.back() - c.time_s.front()},
          {"peak", peak}};
}

nlohmann::json ImportJson(const ImportResult& r, const std::vector<std::string>& files,
                          const nlohmann::json& manifest) {
  const ImportSummary& s = r.summary;
  nlohmann::json tests = nlohmann::json::array();
  int rows = 0;
  for (std::size_t k = 0; k < r.curves.size(); ++k) {
    tests.push_back(TestJson(r.curves[k], s.tests[k], files[k]));
    rows += s.tests[k].rows;
  }
  nlohmann::json j = {{"source_file", s.file},
                      {"format", s.format},
                      {"delimiter", s.delimiter},
                      {"decimal_comma", s.decimal_comma},
                      {"utf8_bom", s.had_bom},
                      {"crlf", s.crlf},
                      {"header_line", s.header_line},
                      {"sign_flipped", s.sign_flipped},
                      {"rows", rows},
                      {"test_count", r.curves.size()},
                      {"output_units", {{"time", "s"}, {"displacement", "m"}, {"force", "N"}}},
                      {"tests", tests},
                      {"header_lines", s.header_lines},
                      {"notes", s.notes},
                      {"warnings", s.warnings},
                      {"windows1252_lines", s.windows1252_lines},
                      {"bpmcal_version", kVersion}};
  if (!manifest.empty()) j["manifest"] = manifest;
  return j;
}

// For the plot only: at most 2 * kPlotBuckets points per curve, keeping the smallest and the
// largest force of each bucket of samples (in time order), so peaks and drops stay visible.
constexpr std::size_t kPlotBuckets = 2000;

void Downsample(const ForceCurve& c, std::vector<double>* t, std::vector<double>* f) {
  const std::size_t n = c.time_s.size();
  if (n <= 2 * kPlotBuckets) {
    *t = c.time_s;
    *f = c.force_N;
    return;
  }
  for (std::size_t b = 0; b < kPlotBuckets; ++b) {
    const std::size_t lo = b * n / kPlotBuckets, hi = (b + 1) * n / kPlotBuckets;
    std::size_t i_min = lo, i_max = lo;
    for (std::size_t i = lo; i < hi; ++i) {
      if (c.force_N[i] < c.force_N[i_min]) i_min = i;
      if (c.force_N[i] > c.force_N[i_max]) i_max = i;
    }
    for (std::size_t i : {std::min(i_min, i_max), std::max(i_min, i_max)}) {
      if (!t->empty() && t->back() == c.time_s[i]) continue;
      t->push_back(c.time_s[i]);
      f->push_back(c.force_N[i]);
    }
  }
}

std::string CurvesSvg(const ImportResult& r) {
  plot::Figure f("Force against time: " + std::filesystem::path(r.summary.file).filename().string(),
                 "Time (s)", "Force (N)");
  for (const ForceCurve& c : r.curves) {
    std::vector<double> t, force;
    Downsample(c, &t, &force);
    f.AddLine(c.name, std::move(t), std::move(force));
  }
  return f.ToSvg();
}

}  // namespace

std::string SafeFileStem(const std::string& test_name) {
  std::string s;
  for (unsigned char c : test_name) {
    const bool keep = std::isalnum(c) || c == '.' || c == '-' || c == '_';
    if (keep)
      s += static_cast<char>(c);
    else if (s.empty() || s.back() != '_')
      s += '_';
  }
  while (!s.empty() && (s.front() == '.' || s.front() == '_')) s.erase(0, 1);
  while (!s.empty() && s.back() == '_') s.pop_back();
  if (s.empty()) s = "test";
  if (s == "curves" || s == "import") s += "_test";
  return s;
}

std::vector<FolderFile> BuildImportFolder(const ImportResult& result,
                                          const nlohmann::json& manifest) {
  if (result.curves.size() != result.summary.tests.size())
    throw Error(ErrorCategory::kInternal, "import folder: curves and test summaries differ");
  std::vector<FolderFile> files;
  std::vector<std::string> names;
  std::set<std::string> used;
  for (const ForceCurve& c : result.curves) {
    ValidateCurve(c);
    const std::string stem = SafeFileStem(c.name);
    std::string name = stem + ".csv";
    for (int k = 2; used.count(name); ++k) name = stem + "_" + std::to_string(k) + ".csv";
    used.insert(name);
    names.push_back(name);
    files.push_back({name, OneCurveCsv(c)});
  }
  files.insert(files.begin(), {"curves.csv", AllCurvesCsv(result.curves)});
  files.push_back({"import.json", ImportJson(result, names, manifest).dump(2) + "\n"});
  const std::string svg = CurvesSvg(result);
  files.push_back({"curves.svg", svg});
  if (plot::ImageExportAvailable()) {  // the same drawing as PNG and PDF (util/plot_export.h)
    files.push_back({"curves.png", plot::RenderSvg(svg, plot::ImageFormat::kPng, "curves.png")});
    files.push_back({"curves.pdf", plot::RenderSvg(svg, plot::ImageFormat::kPdf, "curves.pdf")});
  }
  return files;
}

void CheckImportFolderPath(const std::filesystem::path& dir) {
  const PathKind kind = KindOfPath(dir);
  if (kind != PathKind::kMissing && kind != PathKind::kDirectory)
    ThrowInputAt(dir.string(), 0, "",
                 "is " + DescribePathKind(kind) +
                     "; expected a folder (new or existing) to write the import into");
}

namespace {

// Each file replaced atomically in an existing folder; on a failure the files this call added
// are removed again, so a failed import adds nothing to the folder.
void WriteIntoFolder(const std::vector<FolderFile>& files, const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> added;
  try {
    for (const FolderFile& f : files) {
      const std::filesystem::path path = dir / f.name;
      const bool existed = std::filesystem::exists(path);
      WriteTextAtomically(path, f.content);
      if (!existed) added.push_back(path);
    }
  } catch (...) {
    std::error_code ec;
    for (const auto& path : added) std::filesystem::remove(path, ec);
    throw;
  }
}

}  // namespace

void WriteImportFolder(const std::vector<FolderFile>& files, const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  CheckImportFolderPath(dir);
  if (fs::is_directory(dir, ec)) {
    try {
      WriteIntoFolder(files, dir);
    } catch (const fs::filesystem_error& e) {
      ThrowIo("cannot write the import folder " + dir.string() + ": " + e.what());
    }
    return;
  }
  fs::path tmp = dir;
  tmp += ".tmp." + std::to_string(::getpid());
  try {
    fs::remove_all(tmp);
    fs::create_directories(tmp);
    for (const FolderFile& f : files) WriteTextAtomically(tmp / f.name, f.content);
    fs::rename(tmp, dir);
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(tmp, ec);
    ThrowIo("cannot write the import folder " + dir.string() + ": " + e.what());
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
}

}  // namespace bpm

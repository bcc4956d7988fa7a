#include "bond_model/io/run_output.h"

#include <omp.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "bond_model/io/hdf5_io.h"
#include "bond_model/io/run_h5_writer.h"
#include "bond_model/io/run_writer_csv.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/partial_file.h"

namespace bpm {
namespace {

constexpr const char* kParticlesCsv = "particles.csv";
constexpr const char* kWallsCsv = "walls.csv";
constexpr const char* kRunH5 = "run.h5";
constexpr const char* kRunXdmf = "run.xdmf";
constexpr const char* kSummary = "summary.json";
constexpr const char* kManifest = "manifest.json";

// HDF5-safe, unique group names for the walls: the name with every character outside
// [A-Za-z0-9_.-] replaced by '_', "wall<k>" when empty, "_<k>" appended to repeats.
std::vector<std::string> WallKeys(const std::vector<Wall>& walls) {
  std::vector<std::string> keys;
  for (std::size_t k = 0; k < walls.size(); ++k) {
    std::string key = walls[k].name.empty() ? "wall" + std::to_string(k) : walls[k].name;
    for (char& c : key)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') c = '_';
    if (key == "." || key == "..") key = "wall" + std::to_string(k);
    if (std::find(keys.begin(), keys.end(), key) != keys.end())
      key.append("_").append(std::to_string(k));
    keys.push_back(key);
  }
  return keys;
}

const char* ModeName(BondFailure mode) {
  switch (mode) {
    case BondFailure::kTensionBending:
      return "tension_bending";
    case BondFailure::kShearTwist:
      return "shear_twist";
    default:
      return "none";
  }
}

void AppendVec(std::string* line, const Vec3& v) {
  for (int c = 0; c < 3; ++c) line->append(",").append(FormatDouble(v[c]));
}

// Pretty JSON; invalid UTF-8 (a command-line argument, a file name) is replaced, not fatal.
std::string DumpJson(const nlohmann::json& j) {
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

nlohmann::json FiniteOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

nlohmann::json TimeStepJson(const Simulation& sim) {
  const TimeStepReport r = sim.TimeStepLimits();
  return {{"dt_s", sim.options().dt},
          {"rayleigh_s", FiniteOrNull(r.rayleigh)},
          {"hertz_s", FiniteOrNull(r.hertz < 1e299 ? r.hertz : INFINITY)},
          {"bond_s", FiniteOrNull(r.bond < 1e299 ? r.bond : INFINITY)},
          {"recommended_s", FiniteOrNull(r.recommended)},
          {"bond_network_s", FiniteOrNull(r.bond_network)},
          {"reference_speed_m_s", r.reference_speed},
          {"report", r.Report(sim.options().dt)}};
}

nlohmann::json ManifestForRun(const Manifest& manifest, const Simulation& sim) {
  Manifest m = manifest;
  if (m.dt == 0.0) m.dt = sim.options().dt;
  if (m.threads == 0)
    m.threads = sim.options().threads > 0 ? sim.options().threads : omp_get_max_threads();
  return ManifestToJson(m);
}

}  // namespace

const std::vector<std::string>& RunOutputFileNames() {
  static const std::vector<std::string> names = {
      kManifest, kParticlesCsv, kWallsCsv, kBrokenBondsCsv, kRunH5, kRunXdmf, kSummary};
  return names;
}

bool RunWriterOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (out_dir.empty()) return fail("out_dir is empty");
  if (!(output_interval > 0.0) || !std::isfinite(output_interval))
    return fail("output_interval must be > 0 s, got " + std::to_string(output_interval));
  if (xdmf && !hdf5) return fail("xdmf output needs hdf5 output");
  return true;
}

RunWriter::RunWriter(RunWriterOptions options) : options_(std::move(options)) {}
RunWriter::~RunWriter() = default;

void RunWriter::RemoveStaleOutputs() const {
  for (const std::string& name : RunOutputFileNames()) {
    std::error_code ec;
    std::filesystem::remove(options_.out_dir / name, ec);
    if (!ec) std::filesystem::remove(PartialPath(options_.out_dir / name), ec);
    if (ec)
      ThrowIo("cannot remove the earlier output " + name + " in " + options_.out_dir.string() +
              ": " + ec.message());
  }
}

void RunWriter::Begin(const Simulation& sim, const Manifest& manifest) {
  if (begun_) throw Error(ErrorCategory::kInternal, "RunWriter::Begin called twice");
  std::string why;
  if (!options_.IsValid(&why)) ThrowInput("run output: " + why);
  std::error_code ec;
  std::filesystem::create_directories(options_.out_dir, ec);
  if (ec)
    ThrowIo("cannot create the run folder " + options_.out_dir.string() + ": " + ec.message());
  RemoveStaleOutputs();
  WriteTextAtomically(Path(kManifest), DumpJson(ManifestForRun(manifest, sim)));
  OpenOutputs(sim);
  start_ = std::chrono::steady_clock::now();
  begun_ = true;
  WriteNewBreakage(sim);
  WriteFrame(sim);
}

void RunWriter::OpenOutputs(const Simulation& sim) {
  for (std::size_t k = 0; k < sim.walls().size(); ++k)
    wall_names_.push_back(sim.walls()[k].name.empty() ? "wall" + std::to_string(k)
                                                      : sim.walls()[k].name);
  csv_ = std::make_unique<Csv>();
  if (options_.particles_csv)
    csv_->particles.Open(Path(kParticlesCsv), "time_s,id,x,y,z,vx,vy,vz,wx,wy,wz");
  csv_->walls.Open(Path(kWallsCsv), "time_s,wall,fx,fy,fz,tx,ty,tz");
  if (options_.broken_bonds_csv) csv_->broken.Open(Path(kBrokenBondsCsv), BrokenBondsCsvHeader());
  if (!options_.hdf5) return;
  h5::QuietErrors();
  H5Call(PartialPath(Path(kRunH5)), [&] {
    h5_ = std::make_unique<RunH5Writer>(PartialPath(Path(kRunH5)), sim, options_.command,
                                        WallKeys(sim.walls()), options_.wall_meshes);
  });
}

bool RunWriter::MaybeWrite(const Simulation& sim) {
  if (!begun_ || finished_)
    throw Error(ErrorCategory::kInternal, "RunWriter::MaybeWrite outside Begin/Finish");
  WriteNewBreakage(sim);
  if (sim.time() + 0.5 * sim.options().dt < next_time_) return false;
  WriteFrame(sim);
  return true;
}

void RunWriter::WriteFrame(const Simulation& sim) {
  if (h5_) {
    H5Call(PartialPath(Path(kRunH5)), [&] {
      frames_.push_back(h5_->WriteFrame(frames_written(), sim));
      h5_->AppendSeries(sim);
    });
  } else {
    frames_.push_back({sim.time(), "", sim.particles().size(), {}});
  }
  if (csv_->particles.is_open()) WriteParticleRows(sim);
  WriteWallRows(sim);
  last_frame_step_ = sim.step_count();
  const double interval = options_.output_interval;
  next_time_ = (std::floor((sim.time() + 0.5 * sim.options().dt) / interval) + 1.0) * interval;
}

void RunWriter::WriteParticleRows(const Simulation& sim) {
  const Particles& p = sim.particles();
  const std::string t = FormatDouble(sim.time());
  std::string line;
  for (int i = 0; i < p.size(); ++i) {
    if (!p.active[i]) continue;
    line = t + "," + std::to_string(i);
    AppendVec(&line, p.x[i]);
    AppendVec(&line, p.v[i]);
    AppendVec(&line, p.w[i]);
    csv_->particles.WriteLine(line);
  }
}

void RunWriter::WriteWallRows(const Simulation& sim) {
  const std::string t = FormatDouble(sim.time());
  for (std::size_t k = 0; k < sim.wall_loads().size(); ++k) {
    std::string line = t + "," + CsvField(wall_names_[k]);
    AppendVec(&line, sim.wall_loads()[k].force);
    AppendVec(&line, sim.wall_loads()[k].torque);
    csv_->walls.WriteLine(line);
  }
}

std::string BrokenBondsCsvHeader() { return "time_s,bond,i,j,x,y,z,mode,sigma_pa,tau_pa"; }

std::string BrokenBondsCsvRow(const BreakageEvent& e) {
  std::string line = FormatDouble(e.time) + "," + std::to_string(e.bond) + "," +
                     std::to_string(e.i) + "," + std::to_string(e.j);
  AppendVec(&line, e.position);
  line += std::string(",") + ModeName(e.mode) + "," + FormatDouble(e.sigma) + "," +
          FormatDouble(e.tau);
  return line;
}

void RunWriter::WriteNewBreakage(const Simulation& sim) {
  const auto& log = sim.breakage_log();
  if (!csv_->broken.is_open()) {
    breakage_written_ = log.size();
    return;
  }
  for (; breakage_written_ < log.size(); ++breakage_written_) {
    csv_->broken.WriteLine(BrokenBondsCsvRow(log[breakage_written_]));
  }
}

nlohmann::json RunWriter::Summary(const Simulation& sim) const {
  int active = 0;
  for (std::uint8_t a : sim.particles().active) active += a ? 1 : 0;
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return {{"time_s", sim.time()},
          {"steps", sim.step_count()},
          {"particles", {{"total", sim.particles().size()}, {"active", active}}},
          {"bonds", {{"formed", sim.bonds().size()}, {"broken", sim.broken_bond_count()}}},
          {"contacts", sim.contact_count()},
          {"kinetic_energy_j", sim.kinetic_energy()},
          {"bond_energy_j", sim.bond_energy()},
          {"frames", frames_written()},
          {"output_interval_s", options_.output_interval},
          {"wall_time_s", wall_s},
          {"time_step", TimeStepJson(sim)}};
}

void RunWriter::Finish(const Simulation& sim, const nlohmann::json& summary_extra,
                       const std::vector<RunH5Table>& h5_extra) {
  if (!begun_ || finished_)
    throw Error(ErrorCategory::kInternal, "RunWriter::Finish without Begin, or twice");
  if (!summary_extra.is_null() && !summary_extra.is_object())
    ThrowInput("run output: summary_extra must be a JSON object");
  WriteNewBreakage(sim);
  if (options_.final_frame && sim.step_count() != last_frame_step_) WriteFrame(sim);
  if (h5_) {
    H5Call(PartialPath(Path(kRunH5)), [&] { h5_->Finish(sim, frames_written(), h5_extra); });
    h5_.reset();
    RenameOrThrow(PartialPath(Path(kRunH5)), Path(kRunH5));
  }
  if (csv_->particles.is_open()) csv_->particles.Commit();
  csv_->walls.Commit();
  if (csv_->broken.is_open()) csv_->broken.Commit();
  if (options_.xdmf) WriteTextAtomically(Path(kRunXdmf), XdmfDocument(kRunH5, frames_));
  nlohmann::json summary = Summary(sim);
  if (summary_extra.is_object()) summary.update(summary_extra, /*merge_objects=*/true);
  WriteTextAtomically(Path(kSummary), DumpJson(summary));
  finished_ = true;
}

}  // namespace bpm

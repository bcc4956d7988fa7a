// The run folder of an engine run: RunWriter records a Simulation as it advances.
//
//   manifest.json      what produced the run (written by Begin)
//   particles.csv      time_s,id,x,y,z,vx,vy,vz,wx,wy,wz; one row per active sphere per frame
//   walls.csv          time_s,wall,fx,fy,fz,tx,ty,tz; one row per wall per frame
//   broken_bonds.csv   time_s,bond,i,j,x,y,z,mode,sigma_pa,tau_pa; one row per broken bond
//   run.h5, run.xdmf   frames, bonds, breakage, wall loads, time series; ParaView sidecar
//   summary.json       end state, wall time, time-step report (written last, by Finish)
//
// Nothing half-written carries a final name: every file is written as "<name>.partial" and
// renamed by Finish (summary.json last), so a run that dies leaves only .partial files, which the
// next Begin in the same folder removes. Layout of every file: docs/output.md.
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bond_model/io/run_h5_table.h"
#include "bond_model/io/xdmf.h"
#include "bond_model/step/simulation.h"
#include "util/manifest.h"

namespace bpm {

struct RunWriterOptions {
  std::filesystem::path out_dir = "run";  // the run folder; created when missing
  std::string command = "simulate";       // the bpmcal subcommand: run.h5's root `command`
  double output_interval = 0.01;          // s of simulated time between frames, > 0
  bool particles_csv = true;              // particles.csv (rows = spheres x frames: can get big)
  bool broken_bonds_csv = true;           // broken_bonds.csv (off where a run writes its own)
  bool hdf5 = true;                       // run.h5
  bool xdmf = true;                       // run.xdmf (needs hdf5)
  bool wall_meshes = true;                // mesh walls per frame in run.h5 and run.xdmf
  bool final_frame = true;                // Finish writes the end state when it is not a frame

  bool IsValid(std::string* error) const;
};

class RunH5Writer;

class RunWriter {
 public:
  explicit RunWriter(RunWriterOptions options);
  ~RunWriter();  // without Finish: closes what is open; only .partial names are left behind
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;

  // Creates the folder, removes outputs of an earlier run there, writes manifest.json (dt and
  // threads filled from the simulation when the manifest leaves them 0) and frame 0.
  // Throws kInput on invalid options, kIo when the folder or a file cannot be written.
  void Begin(const Simulation& sim, const Manifest& manifest);
  // Writes a frame when sim.time() has reached the next output time (within half a time step);
  // returns whether it did. Records new breakage events on every call. Call after every step.
  bool MaybeWrite(const Simulation& sim);
  // Writes the final frame (see options), bonds, summary; renames every file to its final name.
  // `h5_extra`: the caller's own datasets for run.h5 (discharge: /discharge), each with its unit.
  void Finish(const Simulation& sim,
              const nlohmann::json& summary_extra = nlohmann::json::object(),
              const std::vector<RunH5Table>& h5_extra = {});

  // Checkpoints (run_output_checkpoint.cc): SaveCheckpoint flushes every output and puts the
  // writer's state under "writer.*" and a copy of run.h5.partial into `checkpoint_dir`. Resume
  // replaces Begin for a run carried on from such a checkpoint: it cuts the .partial files of the
  // out folder back to their size at the checkpoint and appends from there.
  void SaveCheckpoint(CheckpointData* c, const std::filesystem::path& checkpoint_dir);
  void Resume(const Simulation& sim, const CheckpointData& c,
              const std::filesystem::path& checkpoint_dir);

  int frames_written() const { return static_cast<int>(frames_.size()); }
  double next_output_time() const { return next_time_; }
  const RunWriterOptions& options() const { return options_; }

 private:
  void RemoveStaleOutputs() const;
  void OpenOutputs(const Simulation& sim);
  void WriteFrame(const Simulation& sim);
  void WriteParticleRows(const Simulation& sim);
  void WriteWallRows(const Simulation& sim);
  void WriteNewBreakage(const Simulation& sim);
  nlohmann::json Summary(const Simulation& sim) const;
  std::filesystem::path Path(const char* name) const { return options_.out_dir / name; }

  struct Csv;  // the three CSV outputs
  RunWriterOptions options_;
  std::unique_ptr<Csv> csv_;
  std::unique_ptr<RunH5Writer> h5_;
  std::vector<std::string> wall_names_;  // for walls.csv (name, or "wall<k>" when empty)
  std::vector<XdmfFrame> frames_;
  std::size_t breakage_written_ = 0;
  double next_time_ = 0.0;          // s
  long long last_frame_step_ = -1;  // step of the last frame written
  bool begun_ = false, finished_ = false;
  std::chrono::steady_clock::time_point start_;
};

// The file names RunWriter writes (without the .partial suffix).
const std::vector<std::string>& RunOutputFileNames();

// The per-bond breakage log, broken_bonds.csv, of every run folder (simulate, compress,
// discharge): its header and one event's row.
inline constexpr const char* kBrokenBondsCsv = "broken_bonds.csv";
std::string BrokenBondsCsvHeader();
std::string BrokenBondsCsvRow(const BreakageEvent& e);

}  // namespace bpm

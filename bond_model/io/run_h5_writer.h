// Internal: writes run.h5 (layout in docs/output.md) for RunWriter. Frames go to disk as they
// come (flushed after each); bonds, breakage, wall loads and time series are written by Finish,
// which also sets the root attribute `complete` = 1. The file is created under a temporary name;
// renaming it is RunWriter's job.
#pragma once

#include <H5Cpp.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bond_model/io/hdf5_file.h"
#include "bond_model/io/run_h5_table.h"
#include "bond_model/io/xdmf.h"
#include "bond_model/step/simulation.h"

namespace bpm {

class CheckpointData;

class RunH5Writer {
 public:
  // Creates (truncates) `path`; writes the root attributes (`command`: the bpmcal subcommand).
  // `wall_keys` are the HDF5-safe, unique group names of the walls (same order as sim.walls()).
  RunH5Writer(const std::filesystem::path& path, const Simulation& sim, const std::string& command,
              std::vector<std::string> wall_keys, bool wall_meshes);
  // Writes /frames/<index as 6 digits>; returns what the XDMF sidecar needs to point at it.
  XdmfFrame WriteFrame(int index, const Simulation& sim);
  // Appends one row to the wall-load and time-series tables (kept in memory until Finish).
  void AppendSeries(const Simulation& sim);
  // Writes /bonds, /breakage, /walls, /timeseries, the caller's `extra` datasets, `frame_count`,
  // `complete`; closes the file.
  void Finish(const Simulation& sim, int frame_count, const std::vector<RunH5Table>& extra);

  // Checkpoints (run_output_checkpoint.cc): Flush writes everything to disk; SaveState/Resume
  // carry what is kept in memory. The resuming constructor opens an existing file for writing.
  struct ResumeTag {};
  RunH5Writer(const std::filesystem::path& path, ResumeTag, std::vector<std::string> wall_keys,
              bool wall_meshes, std::size_t wall_count);
  void Flush();
  // Close, then Open again for writing: from then on the library's state is what the file's
  // bytes say, exactly as in a run resumed from a copy of those bytes.
  void Close();
  void Open(const std::filesystem::path& path);
  void SaveState(CheckpointData* c) const;
  void RestoreState(const CheckpointData& c);

 private:
  XdmfMesh WriteWallMesh(const H5::Group& frame, const std::string& frame_name, int k,
                         const Simulation& sim);
  void WriteVertexIndex(const H5::Group& frame, const std::string& frame_name, std::size_t n);
  long long WriteIntactBonds(const H5::Group& frame, const std::string& frame_name,
                             std::vector<int> rows);
  void WriteBonds(const Simulation& sim);
  void WriteBreakage(const Simulation& sim);
  void WriteWalls(const Simulation& sim);
  void WriteTimeSeries();

  h5::WritableFile file_;
  std::vector<std::string> wall_keys_;
  bool wall_meshes_;
  std::vector<std::string> static_wall_vertices_;  // per wall: first frame's vertices, if static
  std::string vertex_index_;  // the last vertex_index dataset written (shared while N is equal)
  std::size_t vertex_index_size_ = 0;
  std::string intact_bonds_;           // the last intact_bonds dataset written (shared while equal)
  std::vector<int> intact_bond_rows_;  // its content
  // Series, one entry per output step.
  std::vector<double> time_, kinetic_energy_, bond_energy_;
  std::vector<int> contacts_, broken_bonds_;
  std::vector<Vec3> wall_force_, wall_torque_;  // T x W, row-major
};

// "000042": the group name of frame 42 under /frames.
std::string FrameName(int index);

}  // namespace bpm

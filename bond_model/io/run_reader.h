// Reading a finished run file (run.h5, written by RunWriter; layout in docs/output.md): the list
// of frames and the spheres of one frame, for tests and post-processing tools. Unfinished files
// are refused: a ".partial" name, or no root attribute `complete` (which RunWriter::Finish sets).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "util/vec.h"

namespace bpm {

struct RunFrameInfo {
  int index = 0;       // frame number, /frames/<index as 6 digits>
  double time = 0.0;   // s
  long long step = 0;  // engine step of the frame
  int particles = 0;   // active spheres in the frame
};

struct RunFrame {
  RunFrameInfo info;
  std::vector<int> id;                 // particle index in the simulation
  std::vector<Vec3> position;          // m
  std::vector<Vec3> velocity;          // m/s (empty in compress's run.h5: the block at rest)
  std::vector<Vec3> angular_velocity;  // rad/s (empty as velocity)
  std::vector<double> radius;          // m
};

// Frames in order. Throws bpm::Error kInput for a missing, unfinished or non-HDF5 file.
std::vector<RunFrameInfo> ListFrames(const std::filesystem::path& run_h5);
// One frame (0-based, as ListFrames numbers them). Throws kInput as ListFrames, and for an index
// out of range.
RunFrame ReadRunFrame(const std::filesystem::path& run_h5, int frame_index);
// Shape of a dataset (absolute HDF5 path, e.g. "/frames/000000/position") in a finished run
// file; empty when there is no such dataset. For tools and tests that check references into it.
std::vector<std::size_t> RunDatasetShape(const std::filesystem::path& run_h5,
                                         const std::string& dataset);

}  // namespace bpm

#include "bond_model/io/run_reader.h"

#include <algorithm>

#include "bond_model/io/hdf5_io.h"
#include "util/error.h"

namespace bpm {
namespace {

// Opens a finished run file read-only, or throws kInput saying why it is not one.
H5::H5File OpenFinished(const std::filesystem::path& path) {
  const std::string name = path.string();
  if (path.extension() == ".partial")
    ThrowInput(name + ": an unfinished run file (.partial): its run never reached Finish");
  if (!std::filesystem::is_regular_file(path)) ThrowInput(name + ": no such run file");
  h5::QuietErrors();
  H5::H5File file;
  try {
    if (H5Fis_hdf5(name.c_str()) <= 0) ThrowInput(name + ": not an HDF5 file");
    file.openFile(name, H5F_ACC_RDONLY);
  } catch (const H5::Exception& e) {
    ThrowInput(name + ": cannot open as HDF5 (truncated?): " + e.getDetailMsg());
  }
  if (!file.attrExists("complete") || h5::ReadIntAttribute(file, "complete") != 1)
    ThrowInput(name +
               ": an unfinished run file (no 'complete' attribute): its run never "
               "reached Finish");
  return file;
}

// Runs a read; an H5::Exception (a dataset missing or of the wrong shape) becomes kInput.
template <class F>
auto H5Read(const std::filesystem::path& path, const F& read) {
  try {
    return read();
  } catch (const H5::Exception& e) {
    ThrowInput(path.string() + ": not a bpmcal run file as expected: " + e.getFuncName() + ": " +
               e.getDetailMsg());
  }
}

std::vector<std::string> FrameNames(const H5::H5File& file) {
  H5::Group frames = file.openGroup("/frames");
  std::vector<std::string> names;
  for (hsize_t k = 0; k < frames.getNumObjs(); ++k) {
    names.push_back(frames.getObjnameByIdx(k));
    if (names.back().empty() || names.back().find_first_not_of("0123456789") != std::string::npos)
      ThrowInput(file.getFileName() + ": unexpected group /frames/" + names.back() +
                 " (frames are named by 6 digits)");
  }
  std::sort(names.begin(), names.end());
  return names;
}

RunFrameInfo Info(const H5::H5File& file, const std::string& name) {
  H5::Group g = file.openGroup("/frames/" + name);
  RunFrameInfo info;
  info.index = std::stoi(name);
  info.time = h5::ReadDoubleAttribute(g, "time");
  info.step = h5::ReadIntAttribute(g, "step");
  info.particles = static_cast<int>(h5::Shape(g.openDataSet("id")).at(0));
  return info;
}

}  // namespace

std::vector<RunFrameInfo> ListFrames(const std::filesystem::path& run_h5) {
  H5::H5File file = OpenFinished(run_h5);
  return H5Read(run_h5, [&] {
    std::vector<RunFrameInfo> out;
    for (const std::string& name : FrameNames(file)) out.push_back(Info(file, name));
    return out;
  });
}

RunFrame ReadRunFrame(const std::filesystem::path& run_h5, int frame_index) {
  H5::H5File file = OpenFinished(run_h5);
  return H5Read(run_h5, [&] {
    const std::vector<std::string> names = FrameNames(file);
    if (frame_index < 0 || frame_index >= static_cast<int>(names.size()))
      ThrowInput(run_h5.string() + ": no frame " + std::to_string(frame_index) + " (the file has " +
                 std::to_string(names.size()) + ")");
    RunFrame frame;
    frame.info = Info(file, names[frame_index]);
    H5::Group g = file.openGroup("/frames/" + names[frame_index]);
    frame.id = h5::ReadInts(g, "id");
    frame.position = h5::ReadVec3s(g, "position");
    // compress's frame 0 is the block as built, which has no velocities.
    if (g.nameExists("velocity")) frame.velocity = h5::ReadVec3s(g, "velocity");
    if (g.nameExists("angular_velocity"))
      frame.angular_velocity = h5::ReadVec3s(g, "angular_velocity");
    frame.radius = h5::ReadDoubles(g, "radius");
    return frame;
  });
}

std::vector<std::size_t> RunDatasetShape(const std::filesystem::path& run_h5,
                                         const std::string& dataset) {
  H5::H5File file = OpenFinished(run_h5);
  return H5Read(run_h5, [&] {
    std::vector<std::size_t> shape;
    // Each link along the path must exist before the next is asked for.
    for (std::size_t p = dataset.find('/', 1);; p = dataset.find('/', p + 1)) {
      if (!file.nameExists(dataset.substr(0, p))) return shape;
      if (p == std::string::npos) break;
    }
    if (file.childObjType(dataset) != H5O_TYPE_DATASET) return shape;
    for (hsize_t d : h5::Shape(file.openDataSet(dataset))) shape.push_back(d);
    return shape;
  });
}

}  // namespace bpm

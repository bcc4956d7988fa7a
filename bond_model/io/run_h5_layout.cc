#include "bond_model/io/run_h5_layout.h"

#include <numeric>

#include "bond_model/io/hdf5_io.h"
#include "util/error.h"
#include "util/manifest.h"
#include "util/version.h"

namespace bpm {

RunH5Table RunH5Table::Column(std::string path, std::vector<double> v, std::string units) {
  RunH5Table t;
  t.path = std::move(path);
  t.shape = {v.size()};
  t.values = std::move(v);
  t.units = std::move(units);
  return t;
}

RunH5Table RunH5Table::IntColumn(std::string path, std::vector<long long> v, std::string units) {
  RunH5Table t;
  t.path = std::move(path);
  t.integer = true;
  t.shape = {v.size()};
  t.integers = std::move(v);
  t.units = std::move(units);
  return t;
}

RunH5Table RunH5Table::Scalar(std::string path, double v, std::string units) {
  RunH5Table t = Column(std::move(path), {v}, std::move(units));
  t.shape.clear();
  return t;
}

RunH5Table RunH5Table::IntScalar(std::string path, long long v, std::string units) {
  RunH5Table t = IntColumn(std::move(path), {v}, std::move(units));
  t.shape.clear();
  return t;
}

void WriteRunH5Root(const H5::H5File& file, const std::string& command, double dt) {
  h5::SetAttribute(file, "format", std::string("bpmcal-run"));
  h5::SetAttribute(file, "format_version", kRunH5FormatVersion);
  h5::SetAttribute(file, "command", command);
  h5::SetAttribute(file, "version", std::string(kVersion));
  h5::SetAttribute(file, "git_hash", std::string(kGitHash));
  h5::SetAttribute(file, "dt", dt);
  h5::SetAttribute(file, "units", std::string(kUnitsNote));
}

void MarkRunH5Complete(const H5::H5File& file, long long frame_count) {
  h5::SetAttribute(file, "frame_count", frame_count);
  h5::SetAttribute(file, "complete", 1LL);
}

void WriteRunH5Table(const H5::H5File& file, const RunH5Table& t) {
  if (t.path.size() < 2 || t.path[0] != '/' || t.path.back() == '/')
    throw Error(ErrorCategory::kInternal, "run.h5: bad dataset path '" + t.path + "'");
  for (std::size_t p = t.path.find('/', 1); p != std::string::npos; p = t.path.find('/', p + 1))
    if (!file.nameExists(t.path.substr(0, p))) h5::CreateGroup(file, t.path.substr(0, p));
  const std::size_t slash = t.path.rfind('/');
  const H5::Group g = file.openGroup(slash == 0 ? "/" : t.path.substr(0, slash));
  const std::string name = t.path.substr(slash + 1);
  const std::vector<hsize_t> dims(t.shape.begin(), t.shape.end());
  if (t.integer)
    h5::WriteInt64s(g, name, t.integers, dims, t.units);
  else
    h5::WriteDoubles(g, name, t.values, dims, t.units);
  if (!t.meaning.empty()) h5::SetAttribute(g.openDataSet(name), "meaning", t.meaning);
}

void WriteRunH5Tables(const H5::H5File& file, const std::vector<RunH5Table>& tables) {
  for (const RunH5Table& t : tables) WriteRunH5Table(file, t);
}

}  // namespace bpm

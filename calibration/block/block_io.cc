// Block files (HDF5). Layout:
//   /            attributes: format = "bpmcal-block", version, count, seed, diameter (m),
//                mould (m, 3), contact_radius_scale, and the stats
//   /positions   N x 3 float64 (m)     /radii  N float64 (m)     /bonds  M x 2 int32
#include <H5Cpp.h>

#include <filesystem>

#include "bond_model/io/hdf5_file.h"
#include "bond_model/io/hdf5_io.h"
#include "calibration/block/block.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/version.h"

namespace bpm {
namespace {

void WriteDoubleAttr(const H5::H5Object& o, const std::string& name, const std::vector<double>& v) {
  const hsize_t n = v.size();
  H5::DataSpace space(1, &n);
  o.createAttribute(name, H5::PredType::NATIVE_DOUBLE, space).write(H5::PredType::NATIVE_DOUBLE, v.data());
}

void WriteStringAttr(const H5::H5Object& o, const std::string& name, const std::string& v) {
  H5::StrType t(H5::PredType::C_S1, v.size() + 1);
  o.createAttribute(name, t, H5::DataSpace(H5S_SCALAR)).write(t, v.c_str());
}

std::vector<double> ReadDoubleAttr(const H5::H5Object& o, const std::string& name) {
  H5::Attribute a = o.openAttribute(name);
  std::vector<double> v(a.getSpace().getSimpleExtentNpoints());
  a.read(H5::PredType::NATIVE_DOUBLE, v.data());
  return v;
}

std::string ReadStringAttr(const H5::H5Object& o, const std::string& name) {
  H5::Attribute a = o.openAttribute(name);
  std::string s;
  a.read(a.getStrType(), s);
  // WriteStringAttr stores the terminating NUL; cut the string there (what s.c_str() did).
  if (const auto nul = s.find('\0'); nul != std::string::npos) s.resize(nul);
  return s;
}

template <class T>
void WriteMatrix(const H5::H5File& f, const std::string& name, const T* data, hsize_t rows,
                 hsize_t cols, const H5::PredType& type) {
  hsize_t dims[2] = {rows, cols};
  H5::DataSpace space(cols == 1 ? 1 : 2, dims);
  // Without modification times: the same block saved at another moment gives the same bytes.
  H5::DSetCreatPropList timeless;
  H5Pset_obj_track_times(timeless.getId(), false);
  f.createDataSet(name, type, space, timeless).write(data, type);
}

}  // namespace

// The file is closed explicitly inside the write: a close that fails (a full disk) is then an
// error before the rename, not a destructor's message after it (hdf5_file.h).
void SaveBlock(const Block& b, const std::string& path) {
  h5::QuietErrors();
  WriteAtomically(path, [&](const std::filesystem::path& tmp) {
    H5Call(path, [&] {
      h5::WritableFile f(tmp, H5F_ACC_TRUNC);
      WriteStringAttr(f, "format", "bpmcal-block");
      WriteStringAttr(f, "bpmcal_version", std::string(kVersion) + " " + kGitHash);
      const BlockOptions& o = b.options;
      const BlockStats& s = b.stats;
      WriteDoubleAttr(f, "count", {static_cast<double>(b.size())});
      WriteDoubleAttr(f, "seed", {static_cast<double>(o.seed)});
      WriteDoubleAttr(f, "diameter", {o.diameter});
      WriteDoubleAttr(f, "mould", {o.mould.x(), o.mould.y(), o.mould.z()});
      WriteDoubleAttr(f, "contact_radius_scale", {o.contact_radius_scale});
      WriteDoubleAttr(f, "dt", {o.dt});
      WriteDoubleAttr(f, "envelope", {s.envelope.x(), s.envelope.y(), s.envelope.z()});
      WriteDoubleAttr(f, "stats", {s.solid_fraction_mould, s.solid_fraction_envelope,
                                   s.mean_coordination, s.mean_bonds_per_sphere,
                                   static_cast<double>(s.centres_above_mould), s.settle_time});
      std::vector<double> pos;
      for (const Vec3& p : b.positions) pos.insert(pos.end(), {p.x(), p.y(), p.z()});
      WriteMatrix(f, "positions", pos.data(), b.size(), 3, H5::PredType::NATIVE_DOUBLE);
      WriteMatrix(f, "radii", b.radii.data(), b.size(), 1, H5::PredType::NATIVE_DOUBLE);
      std::vector<int> bonds;
      for (const auto& q : b.bonds) bonds.insert(bonds.end(), {q[0], q[1]});
      if (!b.bonds.empty())
        WriteMatrix(f, "bonds", bonds.data(), b.bonds.size(), 2, H5::PredType::NATIVE_INT);
      WriteStringAttr(f, "complete", "yes");
      f.Close();
    });
  });
}

Block LoadBlock(const std::string& path) {
  if (!std::filesystem::exists(path)) ThrowInput(path + ": block file not found");
  H5::Exception::dontPrint();
  Block b;
  try {
    H5::H5File f(path, H5F_ACC_RDONLY);
    if (!f.attrExists("format") || ReadStringAttr(f, "format") != "bpmcal-block")
      ThrowInput(path + ": not a bpmcal block file (attribute format != \"bpmcal-block\")");
    if (!f.attrExists("complete"))
      ThrowInput(path + ": block file is incomplete (written by a run that did not finish)");
    b.options.seed = static_cast<std::uint64_t>(ReadDoubleAttr(f, "seed")[0]);
    b.options.diameter = ReadDoubleAttr(f, "diameter")[0];
    const auto m = ReadDoubleAttr(f, "mould");
    b.options.mould = Vec3(m[0], m[1], m[2]);
    b.options.contact_radius_scale = ReadDoubleAttr(f, "contact_radius_scale")[0];
    b.options.dt = ReadDoubleAttr(f, "dt")[0];
    const auto e = ReadDoubleAttr(f, "envelope");
    b.stats.envelope = Vec3(e[0], e[1], e[2]);
    const auto s = ReadDoubleAttr(f, "stats");
    b.stats.solid_fraction_mould = s[0];
    b.stats.solid_fraction_envelope = s[1];
    b.stats.mean_coordination = s[2];
    b.stats.mean_bonds_per_sphere = s[3];
    b.stats.centres_above_mould = static_cast<int>(s[4]);
    b.stats.settle_time = s[5];
    H5::DataSet pos = f.openDataSet("positions");
    hsize_t dims[2] = {0, 0};
    pos.getSpace().getSimpleExtentDims(dims);
    if (dims[1] != 3) ThrowInput(path + ": /positions must be N x 3");
    std::vector<double> x(dims[0] * 3);
    pos.read(x.data(), H5::PredType::NATIVE_DOUBLE);
    b.radii.resize(dims[0]);
    H5::DataSet rad = f.openDataSet("radii");
    if (rad.getSpace().getSimpleExtentNpoints() != static_cast<hssize_t>(dims[0]))
      ThrowInput(path + ": /radii and /positions differ in length");
    rad.read(b.radii.data(), H5::PredType::NATIVE_DOUBLE);
    for (hsize_t i = 0; i < dims[0]; ++i) b.positions.emplace_back(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
    b.options.count = static_cast<int>(dims[0]);
    if (f.nameExists("bonds")) {
      H5::DataSet bd = f.openDataSet("bonds");
      std::vector<int> q(bd.getSpace().getSimpleExtentNpoints());
      bd.read(q.data(), H5::PredType::NATIVE_INT);
      for (std::size_t k = 0; k + 1 < q.size(); k += 2) {
        if (q[k] < 0 || q[k + 1] < 0 || q[k] >= b.size() || q[k + 1] >= b.size() || q[k] == q[k + 1])
          ThrowInput(path + ": /bonds row " + std::to_string(k / 2) + " names an invalid particle");
        b.bonds.push_back({q[k], q[k + 1]});
      }
    }
    for (double r : b.radii)
      if (!(r > 0.0)) ThrowInput(path + ": /radii holds a non-positive radius");
  } catch (const H5::Exception& e) {
    ThrowInput(path + ": cannot read block file: " + e.getDetailMsg());
  }
  b.stats.bonds = static_cast<int>(b.bonds.size());
  return b;
}

}  // namespace bpm

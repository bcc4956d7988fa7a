// Internal: small typed helpers over the HDF5 C++ API for the run file (run.h5). Whole datasets
// are written in one call; attributes are scalars or string lists. Not a public header: H5Cpp.h
// stays out of the library's interface.
#pragma once

#include <H5Cpp.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "util/error.h"
#include "util/vec.h"

namespace bpm {

// Runs an HDF5 action; an H5::Exception becomes bpm::Error kIo naming the file.
template <class F>
void H5Call(const std::filesystem::path& file, const F& action) {
  try {
    action();
  } catch (const H5::Exception& e) {
    ThrowIo("cannot write " + file.string() + ": " + e.getFuncName() + ": " + e.getDetailMsg());
  }
}

}  // namespace bpm

namespace bpm::h5 {

// Turns off HDF5's own error printing: failures arrive as H5::Exception and are rethrown by the
// callers as bpm::Error with a message of ours.
void QuietErrors();

// Object-creation property lists without modification times, so that the same data written at
// another moment gives the same bytes (HDF5 stores times by default).
H5::DSetCreatPropList TimelessDatasetProperties();
// A group created without modification times (see above).
H5::Group CreateGroup(const H5::H5Location& parent, const std::string& name);

// A contiguous dataset of the given shape (product of dims == data.size()) with the string
// attribute `units` (SI, "1" for dimensionless: counts, indices, codes, fractions), so that a
// reader of the file needs no other document to know what a number means.
void WriteDoubles(const H5::Group& g, const std::string& name, const std::vector<double>& data,
                  const std::vector<hsize_t>& dims, const std::string& units);
void WriteInts(const H5::Group& g, const std::string& name, const std::vector<int>& data,
               const std::vector<hsize_t>& dims, const std::string& units);
void WriteInt64s(const H5::Group& g, const std::string& name, const std::vector<long long>& data,
                 const std::vector<hsize_t>& dims, const std::string& units);
void WriteBytes(const H5::Group& g, const std::string& name, const std::vector<std::uint8_t>& data,
                const std::vector<hsize_t>& dims, const std::string& units);
// N x 3 doubles.
void WriteVec3s(const H5::Group& g, const std::string& name, const std::vector<Vec3>& data,
                const std::string& units);
// 1-D convenience.
inline void WriteDoubles(const H5::Group& g, const std::string& name,
                         const std::vector<double>& data, const std::string& units) {
  WriteDoubles(g, name, data, {data.size()}, units);
}
inline void WriteInts(const H5::Group& g, const std::string& name, const std::vector<int>& data,
                      const std::string& units) {
  WriteInts(g, name, data, {data.size()}, units);
}

void SetAttribute(const H5::H5Object& obj, const std::string& name, double value);
void SetAttribute(const H5::H5Object& obj, const std::string& name, long long value);
void SetAttribute(const H5::H5Object& obj, const std::string& name, const std::string& value);
void SetAttribute(const H5::H5Object& obj, const std::string& name,
                  const std::vector<std::string>& values);

double ReadDoubleAttribute(const H5::H5Object& obj, const std::string& name);
long long ReadIntAttribute(const H5::H5Object& obj, const std::string& name);
std::string ReadStringAttribute(const H5::H5Object& obj, const std::string& name);

// Shape of a dataset.
std::vector<hsize_t> Shape(const H5::DataSet& ds);
// Whole dataset, converted to the memory type; `dims` receives the shape when not null.
std::vector<double> ReadDoubles(const H5::Group& g, const std::string& name,
                                std::vector<hsize_t>* dims = nullptr);
std::vector<int> ReadInts(const H5::Group& g, const std::string& name,
                          std::vector<hsize_t>* dims = nullptr);
std::vector<Vec3> ReadVec3s(const H5::Group& g, const std::string& name);

// Hard link: `target` (absolute path of an existing object) also appears as `link`.
void HardLink(const H5::H5File& file, const std::string& target, const std::string& link);

}  // namespace bpm::h5

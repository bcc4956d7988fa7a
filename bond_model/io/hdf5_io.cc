#include "bond_model/io/hdf5_io.h"

#include <numeric>

#include "util/error.h"

namespace bpm::h5 {
namespace {

template <class T>
const H5::PredType& NativeType();
template <>
const H5::PredType& NativeType<double>() {
  return H5::PredType::NATIVE_DOUBLE;
}
template <>
const H5::PredType& NativeType<int>() {
  return H5::PredType::NATIVE_INT;
}
template <>
const H5::PredType& NativeType<long long>() {
  return H5::PredType::NATIVE_LLONG;
}
template <>
const H5::PredType& NativeType<std::uint8_t>() {
  return H5::PredType::NATIVE_UINT8;
}

hsize_t Elements(const std::vector<hsize_t>& dims) {
  return std::accumulate(dims.begin(), dims.end(), hsize_t{1}, std::multiplies<hsize_t>());
}

template <class T>
void Write(const H5::Group& g, const std::string& name, const std::vector<T>& data,
           const std::vector<hsize_t>& dims, const std::string& units) {
  if (Elements(dims) != data.size())
    throw Error(ErrorCategory::kInternal, "hdf5: shape of '" + name + "' does not match its data");
  if (units.empty())
    throw Error(ErrorCategory::kInternal, "hdf5: dataset '" + name + "' written without a unit");
  H5::DataSpace space(static_cast<int>(dims.size()), dims.data());
  H5::DataSet ds = g.createDataSet(name, NativeType<T>(), space, TimelessDatasetProperties());
  if (!data.empty()) ds.write(data.data(), NativeType<T>());
  SetAttribute(ds, "units", units);
  // Closed here, where a failure (a full disk) throws, not in the destructor, which would print.
  ds.close();
}

template <class T>
std::vector<T> Read(const H5::Group& g, const std::string& name, std::vector<hsize_t>* dims) {
  H5::DataSet ds = g.openDataSet(name);
  const std::vector<hsize_t> shape = Shape(ds);
  std::vector<T> data(Elements(shape));
  if (!data.empty()) ds.read(data.data(), NativeType<T>());
  if (dims) *dims = shape;
  return data;
}

template <class T>
void SetScalar(const H5::H5Object& obj, const std::string& name, const T& value) {
  if (obj.attrExists(name)) obj.removeAttr(name);
  H5::Attribute a = obj.createAttribute(name, NativeType<T>(), H5::DataSpace(H5S_SCALAR));
  a.write(NativeType<T>(), &value);
  a.close();
}

template <class T>
T ReadScalar(const H5::H5Object& obj, const std::string& name) {
  T value{};
  obj.openAttribute(name).read(NativeType<T>(), &value);
  return value;
}

}  // namespace

void QuietErrors() { H5::Exception::dontPrint(); }

H5::DSetCreatPropList TimelessDatasetProperties() {
  H5::DSetCreatPropList plist;
  H5Pset_obj_track_times(plist.getId(), false);
  return plist;
}

H5::Group CreateGroup(const H5::H5Location& parent, const std::string& name) {
  const hid_t gcpl = H5Pcreate(H5P_GROUP_CREATE);
  H5Pset_obj_track_times(gcpl, false);
  const hid_t id = H5Gcreate2(parent.getId(), name.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT);
  H5Pclose(gcpl);
  if (id < 0) throw H5::GroupIException("CreateGroup", "cannot create group " + name);
  H5::Group g(id);
  // The C++ wrapper may take its own reference to the id: keep exactly one, owned by g.
  if (H5Iget_ref(id) > 1) H5Idec_ref(id);
  return g;
}

void WriteDoubles(const H5::Group& g, const std::string& name, const std::vector<double>& data,
                  const std::vector<hsize_t>& dims, const std::string& units) {
  Write(g, name, data, dims, units);
}
void WriteInts(const H5::Group& g, const std::string& name, const std::vector<int>& data,
               const std::vector<hsize_t>& dims, const std::string& units) {
  Write(g, name, data, dims, units);
}
void WriteInt64s(const H5::Group& g, const std::string& name, const std::vector<long long>& data,
                 const std::vector<hsize_t>& dims, const std::string& units) {
  Write(g, name, data, dims, units);
}
void WriteBytes(const H5::Group& g, const std::string& name, const std::vector<std::uint8_t>& data,
                const std::vector<hsize_t>& dims, const std::string& units) {
  Write(g, name, data, dims, units);
}

void WriteVec3s(const H5::Group& g, const std::string& name, const std::vector<Vec3>& data,
                const std::string& units) {
  std::vector<double> flat;
  flat.reserve(3 * data.size());
  for (const Vec3& v : data) flat.insert(flat.end(), {v.x(), v.y(), v.z()});
  Write(g, name, flat, {data.size(), 3}, units);
}

void SetAttribute(const H5::H5Object& obj, const std::string& name, double value) {
  SetScalar(obj, name, value);
}
void SetAttribute(const H5::H5Object& obj, const std::string& name, long long value) {
  SetScalar(obj, name, value);
}

void SetAttribute(const H5::H5Object& obj, const std::string& name, const std::string& value) {
  if (obj.attrExists(name)) obj.removeAttr(name);
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  type.setCset(H5T_CSET_UTF8);
  H5::Attribute a = obj.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  a.write(type, value);
  a.close();
}

void SetAttribute(const H5::H5Object& obj, const std::string& name,
                  const std::vector<std::string>& values) {
  if (obj.attrExists(name)) obj.removeAttr(name);
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  type.setCset(H5T_CSET_UTF8);
  const hsize_t n = values.size();
  H5::Attribute a = obj.createAttribute(name, type, H5::DataSpace(1, &n));
  std::vector<const char*> ptrs;
  ptrs.reserve(values.size());
  for (const std::string& s : values) ptrs.push_back(s.c_str());
  if (!ptrs.empty()) a.write(type, ptrs.data());
  a.close();
}

double ReadDoubleAttribute(const H5::H5Object& obj, const std::string& name) {
  return ReadScalar<double>(obj, name);
}
long long ReadIntAttribute(const H5::H5Object& obj, const std::string& name) {
  return ReadScalar<long long>(obj, name);
}
std::string ReadStringAttribute(const H5::H5Object& obj, const std::string& name) {
  H5::Attribute a = obj.openAttribute(name);
  std::string value;
  a.read(a.getStrType(), value);
  return value;
}

std::vector<hsize_t> Shape(const H5::DataSet& ds) {
  H5::DataSpace space = ds.getSpace();
  std::vector<hsize_t> dims(static_cast<std::size_t>(space.getSimpleExtentNdims()));
  if (!dims.empty()) space.getSimpleExtentDims(dims.data());
  return dims;
}

std::vector<double> ReadDoubles(const H5::Group& g, const std::string& name,
                                std::vector<hsize_t>* dims) {
  return Read<double>(g, name, dims);
}
std::vector<int> ReadInts(const H5::Group& g, const std::string& name, std::vector<hsize_t>* dims) {
  return Read<int>(g, name, dims);
}

std::vector<Vec3> ReadVec3s(const H5::Group& g, const std::string& name) {
  std::vector<hsize_t> dims;
  const std::vector<double> flat = Read<double>(g, name, &dims);
  if (dims.size() != 2 || dims[1] != 3) ThrowInput("hdf5 dataset '" + name + "' is not N x 3");
  std::vector<Vec3> out(dims[0]);
  for (std::size_t k = 0; k < out.size(); ++k)
    out[k] = Vec3(flat[3 * k], flat[3 * k + 1], flat[3 * k + 2]);
  return out;
}

void HardLink(const H5::H5File& file, const std::string& target, const std::string& link) {
  if (H5Lcreate_hard(file.getId(), target.c_str(), file.getId(), link.c_str(), H5P_DEFAULT,
                     H5P_DEFAULT) < 0)
    ThrowIo("hdf5: cannot link " + link + " to " + target);
}

}  // namespace bpm::h5

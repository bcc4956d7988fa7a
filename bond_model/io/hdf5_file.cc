#include "bond_model/io/hdf5_file.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "bond_model/io/hdf5_exit.h"
#include "bond_model/io/hdf5_io.h"

namespace bpm {
namespace {

std::atomic<bool>& CloseFailedFlag() {
  static std::atomic<bool> failed{false};
  return failed;
}

}  // namespace

bool Hdf5CloseFailed() { return CloseFailedFlag().load(); }
void NoteHdf5CloseFailed() { CloseFailedFlag().store(true); }

int EndProcess(int code) {
  if (!Hdf5CloseFailed()) return code;
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(code);
}

namespace h5 {

WritableFile::~WritableFile() { CloseOnce(); }

void WritableFile::Open(const std::filesystem::path& path, unsigned flags) {
  if (is_open()) throw H5::FileIException("WritableFile::Open", "a file is open already");
  QuietErrors();
  const std::string name = path.string();
  id_ = flags == H5F_ACC_RDWR ? H5Fopen(name.c_str(), H5F_ACC_RDWR, H5P_DEFAULT)
                              : H5Fcreate(name.c_str(), flags, H5P_DEFAULT, H5P_DEFAULT);
  if (id_ < 0) {
    id_ = -1;
    throw H5::FileIException(flags == H5F_ACC_RDWR ? "H5Fopen" : "H5Fcreate",
                             "cannot open " + name + " for writing");
  }
  file_.emplace(id_);  // takes a reference of its own
}

bool WritableFile::CloseOnce() {
  if (!is_open()) return true;
  file_.reset();  // drops the C++ API's reference: never the last one, so it cannot fail
  const bool ok = H5Fclose(id_) >= 0;
  id_ = -1;
  if (!ok) NoteHdf5CloseFailed();
  return ok;
}

void WritableFile::Close() {
  if (!CloseOnce()) throw H5::FileIException("H5Fclose", "H5Fclose failed");
}

}  // namespace h5
}  // namespace bpm

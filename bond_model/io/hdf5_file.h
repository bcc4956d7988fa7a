// Internal: an HDF5 file open for writing that survives a failed write (a full disk). HDF5 1.10
// cannot close such a file: H5Fclose fails, frees the file's state but leaves its id registered,
// and the library's clean-up at process exit then dereferences it and crashes (HDFGroup/hdf5
// #2291, fixed in 1.14.1); a second H5Fclose on the id crashes at once. So the id is closed
// exactly once, by Close() or the destructor, while the C++ API works on a second reference to it
// (whose release never closes the file), and a failed close is recorded for
// bpm::EndProcess (hdf5_exit.h), which then leaves without that clean-up.
#pragma once

#include <H5Cpp.h>

#include <filesystem>
#include <optional>

namespace bpm::h5 {

class WritableFile {
 public:
  WritableFile() = default;
  // flags: H5F_ACC_TRUNC (create or truncate) or H5F_ACC_RDWR (open an existing file). Throws
  // H5::FileIException when the file cannot be created or opened.
  WritableFile(const std::filesystem::path& path, unsigned flags) { Open(path, flags); }
  ~WritableFile();  // closes when open; a failure is recorded, never thrown
  WritableFile(const WritableFile&) = delete;
  WritableFile& operator=(const WritableFile&) = delete;

  void Open(const std::filesystem::path& path, unsigned flags);
  // Closes the file (writing what HDF5 still holds). Throws H5::FileIException when that fails;
  // the file counts as closed either way.
  void Close();
  bool is_open() const { return id_ >= 0; }

  const H5::H5File& operator*() const { return *file_; }
  const H5::H5File* operator->() const { return &*file_; }
  operator const H5::H5File&() const { return *file_; }  // NOLINT(google-explicit-constructor)

 private:
  // Returns whether the close succeeded.
  bool CloseOnce();
  hid_t id_ = -1;                   // the file, owned here
  std::optional<H5::H5File> file_;  // a second reference to id_ for the C++ API
};

}  // namespace bpm::h5

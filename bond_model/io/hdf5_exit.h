// How a program that wrote HDF5 files ends: after a file failed to close (a write failed, e.g.
// the disk is full; bond_model/io/hdf5_file.h) the HDF5 library's own clean-up at exit would
// crash, so the process must leave without it.
#pragma once

namespace bpm {

// True once an HDF5 file written by bpmcal could not be closed.
bool Hdf5CloseFailed();
// Records that (called by h5::WritableFile).
void NoteHdf5CloseFailed();

// Returns `code` for main to return; but when an HDF5 file could not be closed, flushes stdout
// and stderr and ends the process here with `code`, skipping the clean-up at exit.
int EndProcess(int code);

}  // namespace bpm

// Internal: the parts of run.h5 that every command's file shares (docs/output.md, "run.h5"):
// the root attributes, the end marker, and datasets given as RunH5Table. RunH5Writer (simulate,
// discharge) and the compression report (compress) write their files through these, so one
// reader reads all three.
#pragma once

#include <H5Cpp.h>

#include <string>
#include <vector>

#include "bond_model/io/run_h5_table.h"

namespace bpm {

// format_version of run.h5: 2 since every dataset carries `units` and compress writes the
// common layout.
inline constexpr long long kRunH5FormatVersion = 2;

// Root attributes: format = "bpmcal-run", format_version, command (the bpmcal subcommand that
// wrote it: "simulate", "compress", "discharge"), version, git_hash, dt (s), units.
void WriteRunH5Root(const H5::H5File& file, const std::string& command, double dt);
// frame_count and, last, complete = 1: a reader refuses a file without it.
void MarkRunH5Complete(const H5::H5File& file, long long frame_count);
// Writes `table` at its path, creating the groups above it (without modification times).
void WriteRunH5Table(const H5::H5File& file, const RunH5Table& table);
void WriteRunH5Tables(const H5::H5File& file, const std::vector<RunH5Table>& tables);

}  // namespace bpm

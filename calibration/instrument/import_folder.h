// The folder that `bpmcal import` writes from an instrument export (instrument_reader.h):
//
//   curves.csv    test,time_s,displacement_m,force_N   every test, one row per sample, in SI
//   <test>.csv    time_s,displacement_m,force_N        one file per test (name made file-safe)
//   import.json   what was read: format, delimiter, units, rows, tests, peak per test (SI),
//                 notes, warnings, the lines read as Windows-1252, and the manifest (version,
//                 command line, input file and its SHA-256)
//   curves.svg    force against time, one series per test (a long curve is drawn from the
//                 minimum and maximum force of 2000 buckets, so peaks stay visible)
//   curves.png, curves.pdf  the same drawing (util/plot_export.h; not without librsvg/cairo)
//
// Every file is built in memory first, so a failure leaves nothing behind; a new folder is
// written under a temporary name and renamed into place when complete.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "calibration/instrument/instrument_reader.h"

namespace bpm {

struct FolderFile {
  std::string name;     // file name inside the folder
  std::string content;  // complete file content
};

// A file-safe stem for a test name: letters, digits, '.', '-' and '_' kept, anything else '_';
// never empty, never "curves" or "import" (those get a "_test" suffix).
std::string SafeFileStem(const std::string& test_name);

// Every output file of the folder. `manifest` (util/manifest.h, as JSON) goes into
// import.json under "manifest"; pass an empty object to leave it out.
std::vector<FolderFile> BuildImportFolder(const ImportResult& result,
                                          const nlohmann::json& manifest);

// Throws kInput, saying what dir is, when it exists and is not a folder.
void CheckImportFolderPath(const std::filesystem::path& dir);

// Writes the files into dir. A missing dir is built as "<dir>.tmp.<pid>" and renamed to dir at
// the end; in an existing folder each file is replaced atomically, and a failure removes the
// files it added. Throws kInput when dir exists but is not a folder (CheckImportFolderPath),
// kIo when the file system refuses.
void WriteImportFolder(const std::vector<FolderFile>& files, const std::filesystem::path& dir);

}  // namespace bpm

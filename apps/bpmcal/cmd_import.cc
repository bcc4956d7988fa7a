// bpmcal import: read a TA.XT plus (Exponent) or Instron Bluehill export and write its force
// curves in SI as a folder (curves.csv, one <test>.csv per test, import.json, curves.svg).
// Everything is read and checked before the folder is created; on bad input nothing is written
// and the exit code is 2. The folder is locked while it is written (util/run_folder_lock.h): a
// second import or run into it is refused at once.
#include <iostream>
#include <memory>

#include "calibration/instrument/import_folder.h"
#include "calibration/instrument/instrument_reader.h"
#include "command.h"
#include "util/error.h"
#include "util/manifest.h"
#include "util/run_folder_lock.h"

namespace {

struct ImportArgs {
  std::string file;
  std::string out;
  std::string format = "auto";
  std::string sign = "auto";
  bpm::ReaderOptions reader;
};

void RunImport(ImportArgs& a) {
  a.reader.format = *bpm::ParseInstrumentFormat(a.format);
  a.reader.sign = *bpm::ParseForceSign(a.sign);
  std::string why;
  if (!a.reader.IsValid(&why)) bpm::ThrowInput(why);
  const bpm::ImportResult r = bpm::ReadInstrumentFile(a.file, a.reader);
  for (const auto& w : r.summary.warnings) std::cerr << "import: warning: " << w << "\n";
  bpm::Manifest manifest;
  manifest.command_line = bpmcal::RecordedCommandLine();
  manifest.AddInput(a.file);
  manifest.parameters = {{"format", a.format},
                         {"sign", a.sign},
                         {"force_unit", a.reader.force_unit},
                         {"distance_unit", a.reader.distance_unit},
                         {"time_unit", a.reader.time_unit}};
  const std::vector<bpm::FolderFile> files =
      bpm::BuildImportFolder(r, bpm::ManifestToJson(manifest));
  bpm::CheckImportFolderPath(a.out);  // says what --out is, where the lock says "not a folder"
  {
    const bpm::RunFolderLock lock(a.out, "import");
    bpm::WriteImportFolder(files, a.out);
  }
  std::cout << "import: " << a.file << ": " << r.summary.format << ", " << r.curves.size()
            << " test(s), " << r.summary.delimiter << " separated"
            << (r.summary.decimal_comma ? ", decimal comma" : "") << "\n";
  for (const auto& t : r.summary.tests)
    std::cout << "import:   " << t.name << ": " << t.rows << " rows, force in " << t.force_unit
              << " (" << t.units_from << ")\n";
  for (const auto& n : r.summary.notes) std::cout << "import: note: " << n << "\n";
  std::cout << "import: written " << a.out << "\n";
}

void AddImportCommand(CLI::App& app) {
  auto a = std::make_shared<ImportArgs>();
  auto* sub = app.add_subcommand(
      "import",
      "Import a TA.XT plus (Exponent) text export or an Instron Bluehill CSV: writes "
      "curves.csv, <test>.csv, import.json and curves.svg in SI units");
  sub->add_option("file", a->file, "Instrument export (text/CSV)")->required();
  sub->add_option("--out", a->out, "Output folder (created; nothing is written on bad input)")
      ->required();
  sub->add_option("--format", a->format, "Export layout")
      ->check(CLI::IsMember({"auto", "taxt", "bluehill"}))
      ->capture_default_str();
  sub->add_option("--force-unit", a->reader.force_unit,
                  "Force unit when the file gives none: g, kg, N, kN, lb, oz");
  sub->add_option("--distance-unit", a->reader.distance_unit,
                  "Distance unit when the file gives none: mm, cm, m, in");
  sub->add_option("--time-unit", a->reader.time_unit,
                  "Time unit when the file gives none: s, ms, min");
  sub->add_option("--sign", a->sign,
                  "Sign convention: auto (negate Bluehill 2/3 Load/Extension), keep, flip")
      ->check(CLI::IsMember({"auto", "keep", "flip"}))
      ->capture_default_str();
  sub->callback([a] { RunImport(*a); });
}

BPMCAL_REGISTER_COMMAND(15, AddImportCommand);

}  // namespace

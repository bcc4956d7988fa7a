// Reads force curves from the text exports of the instruments used for uniaxial compression of
// fertilizer blocks (docs/physics.md §7):
//
//   * Stable Micro Systems TA.XT plus (Exponent "export as text"): header lines, then an
//     optional row of test names, then a column header row such as
//         Force (g)<TAB>Distance (mm)<TAB>Time (sec)
//     columns in any order, several tests side by side (the triplet repeated, each test's name
//     in the row above its first column); Distance may be missing.
//   * Instron Bluehill 2/3 CSV: optional "Category : name,value" lines, a blank line, a names
//     row (Time,Extension,Load), a units row ((sec),(mm),(N)), comma separated data. Bluehill
//     reports tension positive, so Load and Extension are negated (compression positive) and
//     the summary says so; a "Compressive ..." column is kept as it is.
//   * Instron Bluehill Universal CSV: an optional "Raw Data" line, one header row with inline
//     units (Time (s),Displacement (mm),Force (N)), possibly quoted numbers with thousands
//     separators.
//
// Tab, comma or semicolon separated (detected from the header row); decimal comma with tab or
// semicolon; UTF-8 with or without BOM; LF, CR LF or CR line ends. A line outside the data rows
// that is not UTF-8 (a degree sign saved by Windows software in its code page) is read as
// Windows-1252, with a warning; a data row must be UTF-8 (ASCII, in practice). Values are converted
// to SI (instrument_units.h). A unit is never guessed: a column whose header gives no unit needs
// the unit in ReaderOptions, otherwise the read fails. Every problem throws bpm::Error kInput with
// "file:line: column N 'Title': what was found; what was expected".
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "calibration/instrument/force_curve.h"

namespace bpm {

enum class InstrumentFormat {
  kAuto,      // detect from the header rows
  kTaxt,      // TA.XT plus / Exponent text export
  kBluehill,  // Instron Bluehill 2/3 or Universal CSV
};

enum class ForceSign {
  kAuto,  // negate Bluehill 2/3 Load/Extension (tension positive there); keep everything else
  kKeep,  // take the numbers as written
  kFlip,  // negate force and distance of every format
};

struct ReaderOptions {
  InstrumentFormat format = InstrumentFormat::kAuto;  // which layout to expect
  std::string force_unit;             // g, kg, N, kN, lb, oz; used only when the file gives no unit
  std::string distance_unit;          // mm, cm, m, in; used only when the file gives no unit
  std::string time_unit;              // s, ms, min; used only when the file gives no unit
  ForceSign sign = ForceSign::kAuto;  // sign convention, see ForceSign

  // False (and *error says why) when a unit option is not a known symbol.
  bool IsValid(std::string* error) const;
};

struct TestInfo {
  std::string name;           // test name: the names row, else a Sample ID or specimen name in
                              // the metadata lines (one test only), else the file name
  std::string force_unit;     // unit the file's values were in (canonical symbol)
  std::string distance_unit;  // "" when the test has no distance column
  std::string time_unit;      // canonical symbol
  std::string units_from;     // "file", or "options" when a unit came from ReaderOptions
  int rows = 0;               // data rows read
  int first_line = 0;         // file line of the first data row
  int last_line = 0;          // file line of the last data row
};

struct ImportSummary {
  std::string file;                       // as given
  std::string format;                     // "taxt", "bluehill-2/3" or "bluehill-universal"
  std::string delimiter;                  // "tab", "comma" or "semicolon"
  bool decimal_comma = false;             // numbers used a decimal comma
  bool had_bom = false;                   // the file began with a UTF-8 BOM
  bool crlf = false;                      // CR LF (or CR) line ends
  int header_line = 0;                    // file line of the column header row
  bool sign_flipped = false;              // force (and distance) were negated
  std::vector<std::string> header_lines;  // non-empty lines above the table, as written
  std::vector<TestInfo> tests;            // one per curve, same order
  std::vector<std::string> notes;         // decisions a user should know about
  std::vector<int> windows1252_lines;     // lines that were not UTF-8, decoded as Windows-1252
  std::vector<std::string> warnings;      // "file:line: ..." things that may be wrong in the file
};

struct ImportResult {
  std::vector<ForceCurve> curves;  // SI, compression positive
  ImportSummary summary;
};

// Reads and validates a whole export. Throws bpm::Error kInput on anything it cannot read.
ImportResult ReadInstrumentFile(const std::filesystem::path& path,
                                const ReaderOptions& options = {});

// The same from the file's bytes; file_name is used in messages and for default test names.
ImportResult ParseInstrumentText(const std::string& bytes, const std::string& file_name,
                                 const ReaderOptions& options = {});

// "auto", "taxt", "bluehill" -> format; std::nullopt otherwise.
std::optional<InstrumentFormat> ParseInstrumentFormat(std::string_view name);

// "auto", "keep", "flip" -> sign; std::nullopt otherwise.
std::optional<ForceSign> ParseForceSign(std::string_view name);

}  // namespace bpm

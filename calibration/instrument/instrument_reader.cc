#include "calibration/instrument/instrument_reader.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "calibration/instrument/delimited_text.h"
#include "calibration/instrument/instrument_layout.h"
#include "calibration/instrument/instrument_units.h"
#include "util/error.h"
#include "util/text.h"

namespace bpm {
namespace {

using detail::Column;
using detail::ColumnKind;
using detail::Layout;
using detail::TestColumns;

// The values of one test as written in the file, with the file line of every row.
struct RawTest {
  std::vector<double> time, distance, force;
  std::vector<int> line;
  int ended_line = 0;  // file line where its columns first came up empty; 0: not ended
};

// The units of one test's columns.
struct TestUnits {
  UnitInfo force, distance, time;
  bool from_options = false;  // at least one came from ReaderOptions
};

// Everything one parse needs; the steps are methods so each stays short.
class Parser {
 public:
  Parser(const std::string& file, const ReaderOptions& options) : file_(file), options_(options) {}

  ImportResult Parse(const std::string& bytes);

 private:
  std::string Label(const TestColumns& t, int column) const;
  std::string NumberText(double v) const;
  UnitInfo ResolveUnit(const Column& c, Quantity q, bool* from_options) const;
  void ResolveUnits();
  void ReadRows();
  void ReadTestCells(const std::vector<Field>& fields, int line, std::size_t t);
  double Cell(const std::vector<Field>& fields, int line, const TestColumns& t, int column);
  void CheckTime(std::size_t t, int line);
  void CheckAfterTable(int end_index);
  void CheckCounts() const;
  void CheckDataRowEncoding(int line) const;
  std::string RecodedWarning() const;
  ImportResult Assemble() const;
  double Sign(const Column& c) const;

  const std::string& file_;
  const ReaderOptions& options_;
  TextLines text_;
  Layout layout_;
  DecimalStyle style_;
  std::vector<TestUnits> units_;
  std::vector<RawTest> raw_;
  std::vector<std::string> notes_;
};

std::string Parser::Label(const TestColumns& t, int column) const {
  const Column& c = layout_.columns[column];
  std::string s = "column " + std::to_string(c.field + 1) + " '" + c.title + "'";
  if (layout_.tests.size() > 1) s += " of test '" + t.name + "'";
  return s;
}

std::string Parser::NumberText(double v) const {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

UnitInfo Parser::ResolveUnit(const Column& c, Quantity q, bool* from_options) const {
  const std::string& option = q == Quantity::kForce      ? options_.force_unit
                              : q == Quantity::kDistance ? options_.distance_unit
                                                         : options_.time_unit;
  const std::string flag = "--" + QuantityName(q) + "-unit";
  const int line = (layout_.units_index >= 0 ? layout_.units_index : layout_.header_index) + 1;
  const std::string where = "column " + std::to_string(c.field + 1) + " '" + c.title + "'";
  if (c.unit.empty()) {
    if (option.empty())
      ThrowInputAt(file_, line, where,
                   "no " + QuantityName(q) +
                       " unit in the file and none given; expected the "
                       "unit in the header, e.g. 'Force (g)', or given as " +
                       flag + " (one of " + KnownUnits(q) + ")");
    *from_options = true;
    return *LookUpUnit(q, option);  // options were validated
  }
  const auto unit = LookUpUnit(q, c.unit);
  if (!unit)
    ThrowInputAt(
        file_, line, where,
        "unknown " + QuantityName(q) + " unit '" + c.unit + "'; expected one of " + KnownUnits(q));
  if (!option.empty() && LookUpUnit(q, option)->symbol != unit->symbol)
    ThrowInputAt(file_, line, where,
                 "the file says '" + c.unit + "' but " + flag + " " + option +
                     " was given; expected them to agree (leave " + flag +
                     " out to use the file's unit)");
  return *unit;
}

double Parser::Cell(const std::vector<Field>& fields, int line, const TestColumns& t, int column) {
  const Column& c = layout_.columns[column];
  return ParseNumber(fields[c.field], layout_.delimiter, style_, file_, line, Label(t, column));
}

void Parser::ReadTestCells(const std::vector<Field>& fields, int line, std::size_t t) {
  const TestColumns& g = layout_.tests[t];
  RawTest& raw = raw_[t];
  std::vector<int> cols = {g.time, g.force};
  if (g.distance >= 0) cols.push_back(g.distance);
  int empty = -1, filled = 0;
  for (int col : cols) {
    const int f = layout_.columns[col].field;
    const bool has = f < static_cast<int>(fields.size()) && !fields[f].text.empty();
    filled += has;
    if (!has && empty < 0) empty = col;
  }
  if (filled == 0) {
    if (raw.ended_line == 0) raw.ended_line = line;
    return;
  }
  if (empty >= 0) {
    const bool short_line = layout_.columns[empty].field >= static_cast<int>(fields.size());
    ThrowInputAt(file_, line, Label(g, empty),
                 short_line ? "the line has " + std::to_string(fields.size()) +
                                  " fields but the header (line " +
                                  std::to_string(layout_.header_index + 1) + ") has " +
                                  std::to_string(layout_.header_fields) +
                                  "; expected a value here (truncated line?)"
                            : std::string("empty value; expected a number (a test that has "
                                          "ended leaves all of its columns empty)"));
  }
  if (raw.ended_line != 0)
    ThrowInputAt(file_, line, Label(g, g.time),
                 "test '" + g.name + "' has values again after its rows ended on line " +
                     std::to_string(raw.ended_line) + "; expected one block of rows per test");
  raw.time.push_back(Cell(fields, line, g, g.time));
  raw.force.push_back(Cell(fields, line, g, g.force));
  if (g.distance >= 0) raw.distance.push_back(Cell(fields, line, g, g.distance));
  raw.line.push_back(line);
  CheckTime(t, line);
}

void Parser::CheckTime(std::size_t t, int line) {
  const RawTest& raw = raw_[t];
  const std::size_t n = raw.time.size();
  if (n < 2 || raw.time[n - 1] > raw.time[n - 2]) return;
  const TestColumns& g = layout_.tests[t];
  const std::string now = NumberText(raw.time[n - 1]), before = NumberText(raw.time[n - 2]);
  const std::string prev_line = std::to_string(raw.line[n - 2]);
  if (raw.time[n - 1] == raw.time[n - 2])
    ThrowInputAt(file_, line, Label(g, g.time),
                 "duplicated time " + now + " (also on line " + prev_line +
                     "); expected strictly increasing times");
  ThrowInputAt(file_, line, Label(g, g.time),
               "time goes backwards: " + now + " after " + before + " on line " + prev_line +
                   "; expected strictly increasing times");
}

bool AllEmpty(const std::vector<Field>& fields) {
  return std::all_of(fields.begin(), fields.end(), [](const Field& f) { return f.text.empty(); });
}

void Parser::ReadRows() {
  raw_.assign(layout_.tests.size(), RawTest{});
  int i = layout_.data_index;
  const int n = static_cast<int>(text_.lines.size());
  for (; i < n; ++i) {
    const std::vector<Field> fields = SplitFields(text_.lines[i], layout_.delimiter);
    if (AllEmpty(fields)) break;
    CheckDataRowEncoding(i + 1);
    for (std::size_t k = layout_.header_fields; k < fields.size(); ++k)
      if (!fields[k].text.empty())
        ThrowInputAt(file_, i + 1, "column " + std::to_string(k + 1),
                     "a value beyond the header's " + std::to_string(layout_.header_fields) +
                         " columns; expected at most as many fields as the header (line " +
                         std::to_string(layout_.header_index + 1) + ")");
    for (std::size_t t = 0; t < layout_.tests.size(); ++t) ReadTestCells(fields, i + 1, t);
  }
  CheckAfterTable(i);
}

void Parser::CheckDataRowEncoding(int line) const {
  for (const RecodedLine& r : text_.recoded)
    if (r.line == line)
      ThrowInputAt(file_, line, "encoding",
                   InvalidUtf8Message(r) +
                       " in a data row; expected UTF-8 (a line above the table may be "
                       "Windows-1252, a row of numbers may not; re-save the export as UTF-8)");
}

// One warning for all the lines read as Windows-1252 (by then none of them is a data row).
std::string Parser::RecodedWarning() const {
  const std::vector<RecodedLine>& r = text_.recoded;
  std::string which;
  if (r.size() > 1) {
    which = "lines ";
    for (std::size_t k = 0; k < r.size(); ++k)
      which += (k == 0 ? "" : k + 1 == r.size() ? " and " : ", ") + std::to_string(r[k].line);
    which += " ";
  }
  return Where(file_, r.front().line) + ": " + InvalidUtf8Message(r.front()) + ": " +
         (r.size() > 1 ? which + "were decoded" : "the line was decoded") +
         " as Windows-1252; no data row is affected (re-save the export as UTF-8 to silence this)";
}

void Parser::CheckAfterTable(int end_index) {
  const int n = static_cast<int>(text_.lines.size());
  int ignored = 0, first = 0;
  for (int j = end_index + 1; j < n; ++j) {
    const std::vector<Field> fields = SplitFields(text_.lines[j], layout_.delimiter);
    if (AllEmpty(fields)) continue;
    const bool numeric = std::all_of(fields.begin(), fields.end(), [](const Field& f) {
      return f.text.empty() || LooksLikeNumber(f.text);
    });
    if (numeric)
      ThrowInputAt(file_, j + 1, "table",
                   "data after the blank line " + std::to_string(end_index + 1) +
                       "; expected the table to be one block without blank lines");
    ++ignored;
    if (first == 0) first = j + 1;
  }
  if (ignored > 0)
    notes_.push_back(std::to_string(ignored) + " non-numeric line(s) below the table (from line " +
                     std::to_string(first) + ") not read");
}

void Parser::CheckCounts() const {
  const int first_data_line = layout_.data_index + 1;
  if (std::all_of(raw_.begin(), raw_.end(), [](const RawTest& r) { return r.time.empty(); }))
    ThrowInputAt(file_, first_data_line, "table",
                 "no data rows below the header (line " + std::to_string(layout_.header_index + 1) +
                     "); expected rows of numbers under the column header");
  for (std::size_t t = 0; t < raw_.size(); ++t) {
    const TestColumns& g = layout_.tests[t];
    if (raw_[t].time.empty())
      ThrowInputAt(file_, first_data_line, Label(g, g.time),
                   "test '" + g.name + "' has no data rows; expected at least two");
    if (raw_[t].time.size() == 1)
      ThrowInputAt(file_, raw_[t].line[0], Label(g, g.time),
                   "test '" + g.name +
                       "' has a single data row; expected at least two rows "
                       "to form a curve");
  }
}

double Parser::Sign(const Column& c) const {
  if (options_.sign == ForceSign::kKeep) return 1.0;
  if (options_.sign == ForceSign::kFlip) return -1.0;
  const bool bluehill23 = layout_.format == detail::DetectedFormat::kBluehill23;
  return bluehill23 && c.name.rfind("compressive", 0) != 0 ? -1.0 : 1.0;
}

void Parser::ResolveUnits() {
  for (const TestColumns& g : layout_.tests) {
    TestUnits u;
    bool f = false, d = false, t = false;
    u.force = ResolveUnit(layout_.columns[g.force], Quantity::kForce, &f);
    if (g.distance >= 0)
      u.distance = ResolveUnit(layout_.columns[g.distance], Quantity::kDistance, &d);
    u.time = ResolveUnit(layout_.columns[g.time], Quantity::kTime, &t);
    u.from_options = f || d || t;
    units_.push_back(u);
  }
}

ImportResult Parser::Assemble() const {
  ImportResult r;
  for (std::size_t t = 0; t < raw_.size(); ++t) {
    const TestColumns& g = layout_.tests[t];
    const TestUnits& u = units_[t];
    TestInfo info{g.name,
                  u.force.symbol,
                  g.distance >= 0 ? u.distance.symbol : "",
                  u.time.symbol,
                  u.from_options ? "options" : "file",
                  static_cast<int>(raw_[t].time.size()),
                  raw_[t].line.front(),
                  raw_[t].line.back()};
    ForceCurve c{g.name, {}, {}, {}, file_};
    const double fs = u.force.to_si * Sign(layout_.columns[g.force]);
    for (double v : raw_[t].time) c.time_s.push_back(v * u.time.to_si);
    for (double v : raw_[t].force) c.force_N.push_back(v * fs);
    if (g.distance >= 0) {
      const double ds = u.distance.to_si * Sign(layout_.columns[g.distance]);
      for (double v : raw_[t].distance) c.displacement_m.push_back(v * ds);
    }
    r.curves.push_back(std::move(c));
    r.summary.tests.push_back(info);
    r.summary.sign_flipped = r.summary.sign_flipped || fs < 0;
  }
  return r;
}

void AddSignNotes(ImportResult& r) {
  if (r.summary.sign_flipped)
    r.summary.notes.emplace_back(
        r.summary.format == "bluehill-2/3"
            ? "force and distance negated: Bluehill 2/3 reports tension positive; compression "
              "is positive here"
            : "force and distance negated as requested");
  for (const ForceCurve& c : r.curves) {
    const auto [lo, hi] = std::minmax_element(c.force_N.begin(), c.force_N.end());
    if (-*lo > *hi)
      r.summary.notes.push_back("warning: the force of test '" + c.name +
                                "' is mostly negative; compression should be positive (see the "
                                "sign option: auto, keep, flip)");
  }
}

ImportResult Parser::Parse(const std::string& bytes) {
  std::string error;
  if (!options_.IsValid(&error)) ThrowInput(error);
  text_ = DecodeText(bytes, file_, NonUtf8Lines::kWindows1252);
  layout_ = detail::FindLayout(text_.lines, file_, options_.format);
  ResolveUnits();
  ReadRows();
  CheckCounts();
  ImportResult r = Assemble();
  ImportSummary& s = r.summary;
  s.file = file_;
  s.format = detail::FormatName(layout_.format);
  s.delimiter = detail::DelimiterName(layout_.delimiter);
  s.decimal_comma = style_.first_comma_line != 0;
  s.had_bom = text_.had_bom;
  s.crlf = text_.crlf;
  s.header_line = layout_.header_index + 1;
  for (int i = 0; i < layout_.header_index; ++i)
    if (text_.lines[i].find_first_not_of(" \t,;") != std::string::npos)
      s.header_lines.push_back(text_.lines[i]);
  s.notes = layout_.notes;
  s.notes.insert(s.notes.end(), notes_.begin(), notes_.end());
  AddSignNotes(r);
  for (const RecodedLine& line : text_.recoded) s.windows1252_lines.push_back(line.line);
  if (!text_.recoded.empty()) s.warnings.push_back(RecodedWarning());
  return r;
}

}  // namespace

bool ReaderOptions::IsValid(std::string* error) const {
  const std::pair<Quantity, const std::string*> units[] = {{Quantity::kForce, &force_unit},
                                                           {Quantity::kDistance, &distance_unit},
                                                           {Quantity::kTime, &time_unit}};
  for (const auto& [q, value] : units) {
    if (value->empty() || LookUpUnit(q, *value)) continue;
    if (error)
      *error = "--" + QuantityName(q) + "-unit: unknown unit '" + *value + "'; expected one of " +
               KnownUnits(q);
    return false;
  }
  return true;
}

ImportResult ReadInstrumentFile(const std::filesystem::path& path, const ReaderOptions& options) {
  return ParseInstrumentText(ReadFileBytes(path), path.string(), options);
}

ImportResult ParseInstrumentText(const std::string& bytes, const std::string& file_name,
                                 const ReaderOptions& options) {
  return Parser(file_name, options).Parse(bytes);
}

std::optional<InstrumentFormat> ParseInstrumentFormat(std::string_view name) {
  const std::string s = Lowercase(name);
  if (s == "auto") return InstrumentFormat::kAuto;
  if (s == "taxt") return InstrumentFormat::kTaxt;
  if (s == "bluehill") return InstrumentFormat::kBluehill;
  return std::nullopt;
}

std::optional<ForceSign> ParseForceSign(std::string_view name) {
  const std::string s = Lowercase(name);
  if (s == "auto") return ForceSign::kAuto;
  if (s == "keep") return ForceSign::kKeep;
  if (s == "flip") return ForceSign::kFlip;
  return std::nullopt;
}

}  // namespace bpm

#include "calibration/instrument/instrument_layout.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>
#include <set>

#include "calibration/instrument/delimited_text.h"
#include "util/error.h"
#include "util/text.h"

namespace bpm::detail {
namespace {

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// "Force  (g)" -> name "force", unit "g"; "Time" -> name "time", unit "".
void SplitTitle(const std::string& title, std::string* name, std::string* unit) {
  *name = title;
  unit->clear();
  const char close = title.empty() ? '\0' : title.back();
  const char open = close == ')' ? '(' : close == ']' ? '[' : '\0';
  const auto at = open ? title.rfind(open) : std::string::npos;
  if (at != std::string::npos) {
    *name = title.substr(0, at);
    *unit = Trim(title.substr(at + 1, title.size() - at - 2));
  }
  std::string collapsed;
  for (char c : Lowercase(Trim(*name)))
    if (!(c == ' ' && !collapsed.empty() && collapsed.back() == ' ')) collapsed += c;
  *name = collapsed;
}

ColumnKind KindOf(const std::string& name) {
  static const std::set<std::string> kForce = {"force", "load", "compressive load",
                                               "compressive force"};
  static const std::set<std::string> kDistance = {
      "distance", "displacement", "extension", "compressive extension", "compressive displacement",
      "position"};
  static const std::set<std::string> kTime = {"time", "test time", "elapsed time"};
  if (kForce.count(name)) return ColumnKind::kForce;
  if (kDistance.count(name)) return ColumnKind::kDistance;
  if (kTime.count(name)) return ColumnKind::kTime;
  return ColumnKind::kOther;
}

struct Candidate {
  char delimiter = '\t';
  std::vector<Field> fields;
  std::vector<Column> columns;
};

std::vector<Column> RecogniseColumns(const std::vector<Field>& fields) {
  std::vector<Column> columns;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    Column c;
    c.field = static_cast<int>(i);
    c.title = fields[i].text;
    SplitTitle(c.title, &c.name, &c.unit);
    c.kind = KindOf(c.name);
    if (c.kind != ColumnKind::kOther) columns.push_back(c);
  }
  return columns;
}

// The reading of `line` as a column header row with the most recognised columns, if any
// delimiter gives at least one force and one time column.
std::optional<Candidate> HeaderCandidate(const std::string& line) {
  std::optional<Candidate> best;
  for (char d : {'\t', ';', ','}) {
    Candidate c{d, SplitFields(line, d), {}};
    c.columns = RecogniseColumns(c.fields);
    const auto has = [&](ColumnKind k) {
      return std::any_of(c.columns.begin(), c.columns.end(),
                         [k](const Column& col) { return col.kind == k; });
    };
    if (!has(ColumnKind::kForce) || !has(ColumnKind::kTime)) continue;
    if (!best || c.columns.size() > best->columns.size()) best = std::move(c);
  }
  return best;
}

bool Bracketed(const std::string& s) {
  return s.size() >= 2 &&
         ((s.front() == '(' && s.back() == ')') || (s.front() == '[' && s.back() == ']'));
}

// A Bluehill 2/3 units row under a names row without inline units: "(sec),(mm),(N)".
bool IsUnitsRow(const std::string& line, const Candidate& header) {
  for (const Column& c : header.columns)
    if (!c.unit.empty()) return false;
  const std::vector<Field> fields = SplitFields(line, header.delimiter);
  bool any = false;
  for (const Field& f : fields) {
    if (f.text.empty()) continue;
    if (!Bracketed(f.text)) return false;
    any = true;
  }
  return any;
}

bool IsRawDataLine(const std::string& line) {
  std::string s;
  for (char c : line)
    if (c != '"' && c != ',' && c != ';' && c != '\t') s += c;
  return Lowercase(Trim(s)) == "raw data";
}

bool LooksLikeDataRow(const std::string& line) {
  for (char d : {'\t', ';', ','}) {
    const auto fields = SplitFields(line, d);
    if (fields.size() >= 2 &&
        std::all_of(fields.begin(), fields.end(),
                    [](const Field& f) { return f.text.empty() || LooksLikeNumber(f.text); }) &&
        std::any_of(fields.begin(), fields.end(), [](const Field& f) { return !f.text.empty(); }))
      return true;
  }
  return false;
}

[[noreturn]] void ThrowNoHeader(const std::vector<std::string>& lines, const std::string& file) {
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (LooksLikeDataRow(lines[i]))
      ThrowInputAt(file, static_cast<int>(i) + 1, "header",
                   "a data row with no column header above it; expected a header row such as "
                   "'Force (g)<TAB>Distance (mm)<TAB>Time (sec)' (TA.XT plus) or "
                   "'Time,Extension,Load' (Bluehill)");
  ThrowInputAt(file, 1, "header",
               "no column header row found; expected a row naming the columns Force (g|kg|N|lb|"
               "oz), Distance (mm) and Time (sec)");
}

std::string ColumnLabel(const Column& c) {
  return "column " + std::to_string(c.field + 1) + " '" + c.title + "'";
}

void GroupTests(Layout& layout, const std::string& file) {
  TestColumns current;
  bool open = false;
  const auto slot = [](TestColumns& t, ColumnKind k) -> int& {
    return k == ColumnKind::kForce ? t.force : k == ColumnKind::kDistance ? t.distance : t.time;
  };
  for (std::size_t i = 0; i < layout.columns.size(); ++i) {
    const Column& c = layout.columns[i];
    if (open && slot(current, c.kind) != -1) {
      layout.tests.push_back(current);
      open = false;
    }
    if (!open) current = TestColumns{"", c.field, -1, -1, -1}, open = true;
    slot(current, c.kind) = static_cast<int>(i);
  }
  if (open) layout.tests.push_back(current);
  for (std::size_t t = 0; t < layout.tests.size(); ++t) {
    const TestColumns& g = layout.tests[t];
    if (g.force != -1 && g.time != -1) continue;
    const Column& c = layout.columns[g.force != -1 ? g.force : g.time != -1 ? g.time : g.distance];
    ThrowInputAt(file, layout.header_index + 1, ColumnLabel(c),
                 "test " + std::to_string(t + 1) + " has no " + (g.force == -1 ? "Force" : "Time") +
                     " column; expected a Force and a Time column (and optionally Distance) for "
                     "each test, side by side");
  }
}

// Names from the row above the header: each test's name in its first column, the rest of its
// columns empty or repeating the name, nothing outside the tests.
std::vector<std::string> NamesFromRow(const std::vector<std::string>& lines, const Layout& l) {
  if (l.header_index == 0 || Trim(lines[l.header_index - 1]).empty()) return {};
  const std::vector<Field> fields = SplitFields(lines[l.header_index - 1], l.delimiter);
  if (fields.size() < 2 && l.tests.size() == 1) return {};  // a plain header line
  const auto cell = [&](int i) {
    return i < static_cast<int>(fields.size()) ? fields[i].text : std::string();
  };
  for (int i = 0; i < l.tests.front().first_field; ++i)
    if (!cell(i).empty()) return {};
  std::vector<std::string> names;
  for (std::size_t t = 0; t < l.tests.size(); ++t) {
    const int begin = l.tests[t].first_field;
    const int end = t + 1 < l.tests.size() ? l.tests[t + 1].first_field
                                           : std::max<int>(begin + 1, fields.size());
    const std::string name = cell(begin);
    if (name.empty() || LooksLikeNumber(name) || HeaderCandidate(name)) return {};
    for (int i = begin + 1; i < end; ++i)
      if (!cell(i).empty() && cell(i) != name) return {};
    names.push_back(name);
  }
  return names;
}

// A metadata key in plain words: "Specimen : Specimen label" -> "specimen specimen label",
// "Sample_ID:" -> "sample id".
std::string PlainKey(const std::string& key) {
  std::string out;
  for (char c : Lowercase(key)) {
    if (c == ':' || c == '_' || c == '-' || c == '\t') c = ' ';
    if (!(c == ' ' && (out.empty() || out.back() == ' '))) out += c;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

// The key and value of a metadata line, or false: Bluehill 2/3 "Category : name,value" and
// Bluehill Universal "key","value" (quoted or not, a colon after the key or not) split into
// fields; "key: value" in one field.
bool KeyValue(const std::string& line, char delimiter, std::string* key, std::string* value) {
  std::vector<Field> fields = SplitFields(line, delimiter);
  if (fields.size() < 2 && delimiter != ',') fields = SplitFields(line, ',');
  if (fields.size() >= 2 && !fields[0].text.empty()) {
    *key = PlainKey(fields[0].text);
    *value = fields[1].text;
  } else {
    const auto colon = line.find(':');
    if (colon == std::string::npos) return false;
    *key = PlainKey(line.substr(0, colon));
    *value = Trim(line.substr(colon + 1));
  }
  return !key->empty() && !value->empty();
}

// The test's name from the metadata lines above the header: the Sample ID when there is one (the
// identifier the operator gave the test in Bluehill), else the first specimen or sample name,
// label or id ("Specimen : Specimen label,Block 1"); "" when there is none.
std::string NameFromMetadata(const std::vector<std::string>& lines, int header_index,
                             char delimiter) {
  std::string first;
  for (int i = 0; i < header_index; ++i) {
    std::string key, value;
    if (!KeyValue(lines[i], delimiter, &key, &value)) continue;
    const bool sample_id = key == "sample id" || key == "sampleid" ||
                           (key.size() > 10 && key.compare(key.size() - 10, 10, " sample id") == 0);
    if (sample_id) return value;
    const bool about_sample =
        key.find("specimen") != std::string::npos || key.find("sample") != std::string::npos;
    const bool is_name = key.find("name") != std::string::npos ||
                         key.find("label") != std::string::npos ||
                         key.find(" id") != std::string::npos;
    if (about_sample && is_name && first.empty()) first = value;
  }
  return first;
}

void NameTests(Layout& l, const std::vector<std::string>& lines, const std::string& file) {
  std::vector<std::string> names = NamesFromRow(lines, l);
  const std::string stem = std::filesystem::path(file).stem().string();
  if (names.empty() && l.tests.size() == 1) {
    const std::string meta = NameFromMetadata(lines, l.header_index, l.delimiter);
    names.push_back(meta.empty() ? (stem.empty() ? "test" : stem) : meta);
  }
  if (names.empty()) {
    for (std::size_t t = 0; t < l.tests.size(); ++t)
      names.push_back((stem.empty() ? "test" : stem) + "_" + std::to_string(t + 1));
    l.notes.push_back("no row of test names above the header; tests named " + names.front() +
                      " ... " + names.back());
  }
  std::set<std::string> used;
  for (std::size_t t = 0; t < l.tests.size(); ++t) {
    std::string name = names[t];
    for (int k = 2; used.count(name); ++k) name = names[t] + " #" + std::to_string(k);
    if (name != names[t])
      l.notes.push_back("duplicate test name '" + names[t] + "' renamed '" + name + "'");
    used.insert(name);
    l.tests[t].name = name;
  }
}

void ResolveFormat(Layout& l, const std::vector<std::string>& lines, const std::string& file,
                   InstrumentFormat wanted) {
  bool universal = false;
  for (int i = 0; i < l.header_index; ++i) universal = universal || IsRawDataLine(lines[i]);
  for (const Column& c : l.columns)
    universal = universal || (c.name != "force" && c.name != "distance" && c.name != "time");
  l.format = l.units_index >= 0 ? DetectedFormat::kBluehill23
             : universal        ? DetectedFormat::kBluehillUniversal
                                : DetectedFormat::kTaxt;
  if (wanted == InstrumentFormat::kTaxt && l.format == DetectedFormat::kBluehill23)
    ThrowInputAt(file, l.units_index + 1, "format",
                 "a Bluehill 2/3 units row; expected a TA.XT plus export (format taxt) whose "
                 "header carries the units, e.g. 'Force (g)'");
  if (wanted == InstrumentFormat::kTaxt && l.format != DetectedFormat::kTaxt) {
    l.notes.emplace_back(
        "read as a TA.XT plus export as requested (it looks like Bluehill "
        "Universal)");
    l.format = DetectedFormat::kTaxt;
  }
  if (wanted == InstrumentFormat::kBluehill && l.format == DetectedFormat::kTaxt) {
    l.notes.emplace_back("read as Bluehill Universal as requested (it looks like TA.XT plus)");
    l.format = DetectedFormat::kBluehillUniversal;
  }
}

}  // namespace

Layout FindLayout(const std::vector<std::string>& lines, const std::string& file,
                  InstrumentFormat wanted) {
  Layout l;
  std::optional<Candidate> header;
  for (std::size_t i = 0; i < lines.size() && !header; ++i) {
    header = HeaderCandidate(lines[i]);
    l.header_index = static_cast<int>(i);
  }
  if (!header) ThrowNoHeader(lines, file);
  l.delimiter = header->delimiter;
  l.header_fields = static_cast<int>(header->fields.size());
  l.columns = header->columns;
  const int next = l.header_index + 1;
  if (next < static_cast<int>(lines.size()) && IsUnitsRow(lines[next], *header)) {
    l.units_index = next;
    const std::vector<Field> units = SplitFields(lines[next], l.delimiter);
    for (Column& c : l.columns)
      if (c.field < static_cast<int>(units.size()) && Bracketed(units[c.field].text))
        c.unit = Trim(units[c.field].text.substr(1, units[c.field].text.size() - 2));
  }
  l.data_index = (l.units_index >= 0 ? l.units_index : l.header_index) + 1;
  for (std::size_t i = 0; i < header->fields.size(); ++i) {
    const bool read = std::any_of(l.columns.begin(), l.columns.end(),
                                  [&](const Column& c) { return c.field == static_cast<int>(i); });
    if (!read && !header->fields[i].text.empty()) {
      l.ignored.push_back(header->fields[i].text);
      l.notes.push_back("column " + std::to_string(i + 1) + " '" + header->fields[i].text +
                        "' is not read");
    }
  }
  GroupTests(l, file);
  ResolveFormat(l, lines, file, wanted);
  NameTests(l, lines, file);
  return l;
}

std::string FormatName(DetectedFormat format) {
  switch (format) {
    case DetectedFormat::kTaxt:
      return "taxt";
    case DetectedFormat::kBluehill23:
      return "bluehill-2/3";
    case DetectedFormat::kBluehillUniversal:
      break;
  }
  return "bluehill-universal";
}

std::string DelimiterName(char delimiter) {
  return delimiter == '\t' ? "tab" : delimiter == ';' ? "semicolon" : "comma";
}

}  // namespace bpm::detail

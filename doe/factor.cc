#include "doe/factor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "util/error.h"

namespace bpm::doe {
namespace {

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!s.empty() && s.back() == sep) parts.emplace_back();
  return parts;
}

void CheckName(const std::string& name, const std::string& spec) {
  if (name.empty()) ThrowInput("factor '" + spec + "': empty name");
  if (name.find_first_of(",\" ") != std::string::npos) {
    ThrowInput("factor '" + spec + "': the name may not hold commas, quotes or blanks");
  }
}

Factor ParseCategorical(const std::string& name, const std::string& rest, const std::string& spec) {
  Factor f;
  f.name = name;
  f.kind = FactorKind::kCategorical;
  for (const auto& label : Split(rest, ',')) {
    if (label.empty()) ThrowInput("factor '" + spec + "': empty level name");
    if (std::find(f.labels.begin(), f.labels.end(), label) != f.labels.end()) {
      // NOLINTNEXTLINE(performance-inefficient-string-concatenation): error path, runs once
      ThrowInput("factor '" + spec + "': level '" + label + "' repeated");
    }
    f.labels.push_back(label);
  }
  if (f.labels.size() < 2)
    ThrowInput("factor '" + spec + "': a categorical factor needs 2+ levels");
  f.levels = static_cast<int>(f.labels.size());
  return f;
}

double SpecNumber(const std::string& text, const std::string& what, const std::string& spec) {
  double v = 0.0;
  if (!ParseNumber(text, &v))
    ThrowInput("factor '" + spec + "': " + what + " '" + text + "' is not a number");
  return v;
}

}  // namespace

double Factor::LevelCoded(int i) const { return levels < 2 ? 0.0 : -1.0 + 2.0 * i / (levels - 1); }

double Factor::ToNatural(double coded) const {
  if (categorical()) return coded;
  return low + (coded + 1.0) * (high - low) / 2.0;
}

int Factor::NearestLevel(double coded) const {
  int best = 0;
  for (int i = 1; i < levels; ++i) {
    if (std::abs(LevelCoded(i) - coded) < std::abs(LevelCoded(best) - coded)) best = i;
  }
  return best;
}

std::string Factor::NaturalText(double coded) const {
  char buf[64];
  if (!categorical()) {
    std::snprintf(buf, sizeof buf, "%.6g", ToNatural(coded));
    return buf;
  }
  const int i = NearestLevel(coded);
  if (std::abs(LevelCoded(i) - coded) < 1e-9) return labels.at(i);
  std::snprintf(buf, sizeof buf, "%.3f", coded);
  return labels.at(i) + " (nearest level; coded " + buf + ")";
}

std::string Factor::Label() const {
  const std::string base = description.empty() ? name : description;
  // Tables spell degrees "deg" (ASCII); a plot shows the sign.
  const std::string shown = unit == "deg" || unit == "degree" || unit == "degrees" ? "\u00b0" : unit;
  return shown.empty() ? base : base + " (" + shown + ")";
}

Factor ParseFactorSpec(const std::string& spec) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos) {
    ThrowInput("factor '" + spec + "': expected NAME:LOW:HIGH[:LEVELS] or NAME:level1,level2,...");
  }
  const std::string name = spec.substr(0, colon);
  const std::string rest = spec.substr(colon + 1);
  CheckName(name, spec);
  if (rest.find(',') != std::string::npos) return ParseCategorical(name, rest, spec);
  const auto parts = Split(rest, ':');
  if (parts.size() < 2 || parts.size() > 3) {
    ThrowInput("factor '" + spec + "': expected NAME:LOW:HIGH[:LEVELS] or NAME:level1,level2,...");
  }
  Factor f;
  f.name = name;
  f.low = SpecNumber(parts[0], "LOW", spec);
  f.high = SpecNumber(parts[1], "HIGH", spec);
  if (!(f.low < f.high)) ThrowInput("factor '" + spec + "': LOW must be below HIGH");
  if (parts.size() == 3) {
    const double levels = SpecNumber(parts[2], "LEVELS", spec);
    if (levels < 2 || levels != std::floor(levels) || levels > 100) {
      ThrowInput("factor '" + spec + "': LEVELS must be a whole number from 2 to 100");
    }
    f.levels = static_cast<int>(levels);
  }
  return f;
}

namespace {

struct LevelRow {
  double coded;
  std::string value;
  std::size_t row;
};

void FinishContinuous(Factor* f, const std::vector<LevelRow>& levels, const CsvTable& t, int vcol) {
  std::map<double, double> by_coded;
  for (const auto& l : levels) by_coded[l.coded] = t.Number(l.row, vcol);
  if (!by_coded.count(-1.0) || !by_coded.count(1.0)) {
    ThrowInputAt(t.file, t.lines.at(levels.front().row), "column coded",
                 "factor " + f->name + " needs rows at coded -1 and +1");
  }
  f->low = by_coded[-1.0];
  f->high = by_coded[1.0];
  f->levels = static_cast<int>(levels.size());
  for (const auto& l : levels) {
    const double expected = f->ToNatural(l.coded);
    if (std::abs(t.Number(l.row, vcol) - expected) > 1e-9 * (1.0 + std::abs(expected))) {
      ThrowInputAt(t.file, t.lines.at(l.row), "column value",
                   "factor " + f->name + ": value at coded " + FormatNumber(l.coded) +
                       " should be " + FormatNumber(expected) + " (linear coding)");
    }
  }
}

void FinishCategorical(Factor* f, std::vector<LevelRow> levels, const CsvTable& t) {
  std::sort(levels.begin(), levels.end(),
            [](const LevelRow& a, const LevelRow& b) { return a.coded < b.coded; });
  f->kind = FactorKind::kCategorical;
  f->levels = static_cast<int>(levels.size());
  for (std::size_t i = 0; i < levels.size(); ++i) {
    if (std::abs(levels[i].coded - f->LevelCoded(static_cast<int>(i))) > 1e-9) {
      ThrowInputAt(t.file, t.lines.at(levels[i].row), "column coded",
                   "categorical factor " + f->name +
                       ": levels must be coded equally spaced "
                       "from -1 to +1");
    }
    f->labels.push_back(levels[i].value);
  }
}

}  // namespace

std::vector<Factor> FactorsFromCodingTable(const CsvTable& t) {
  const int fcol = t.RequireColumn("factor"), ccol = t.RequireColumn("coded");
  const int vcol = t.RequireColumn("value");
  const int ncol = t.ColumnIndex("name"), ucol = t.ColumnIndex("unit");
  std::vector<Factor> factors;
  std::vector<std::vector<LevelRow>> levels;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string& name = t.rows[r][fcol];
    auto it = std::find_if(factors.begin(), factors.end(),
                           [&](const Factor& f) { return f.name == name; });
    if (it == factors.end()) {
      Factor f;
      f.name = name;
      if (ncol >= 0) f.description = t.rows[r][ncol];
      if (ucol >= 0) f.unit = t.rows[r][ucol];
      factors.push_back(f);
      levels.emplace_back();
      it = factors.end() - 1;
    }
    const double coded = t.Number(r, ccol);
    if (coded < -1.0 || coded > 1.0) {
      ThrowInputAt(t.file, t.lines[r], "column coded", "coded level outside [-1, 1]");
    }
    levels[it - factors.begin()].push_back({coded, t.rows[r][vcol], r});
  }
  if (factors.empty()) ThrowInputAt(t.file, t.header_line, "", "the coding table has no rows");
  for (std::size_t i = 0; i < factors.size(); ++i) {
    const bool numeric = std::all_of(levels[i].begin(), levels[i].end(),
                                     [&](const LevelRow& l) { return t.IsNumber(l.row, vcol); });
    if (numeric) {
      FinishContinuous(&factors[i], levels[i], t, vcol);
    } else {
      FinishCategorical(&factors[i], levels[i], t);
    }
  }
  return factors;
}

std::string CodingTableCsv(const std::vector<Factor>& factors) {
  std::string out = "factor,name,unit,coded,value\n";
  for (const auto& f : factors) {
    for (int i = 0; i < f.levels; ++i) {
      const double coded = f.LevelCoded(i);
      const std::string value = f.categorical() ? f.labels.at(i) : FormatNumber(f.ToNatural(coded));
      out += CsvCell(f.name) + "," + CsvCell(f.description) + "," + CsvCell(f.unit) + "," +
             FormatNumber(coded) + "," + CsvCell(value) + "\n";
    }
  }
  return out;
}

}  // namespace bpm::doe

#include "calibration/instrument/delimited_text.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "calibration/instrument/path_kind.h"
#include "calibration/instrument/windows1252.h"
#include "util/error.h"
#include "util/text.h"

namespace bpm {
namespace {

std::string Hex(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", c);
  return buf;
}

// Length of the valid UTF-8 sequence at s[i], or 0 when it is not valid.
std::size_t Utf8SequenceLength(const std::string& s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF)
    n = 2;
  else if (c == 0xE0)
    n = 3, lo = 0xA0;
  else if (c >= 0xE1 && c <= 0xEC)
    n = 3;  // NOLINT(bugprone-branch-clone): one branch per row of the RFC 3629 table
  else if (c == 0xED)
    n = 3, hi = 0x9F;
  else if (c >= 0xEE && c <= 0xEF)
    n = 3;
  else if (c == 0xF0)
    n = 4, lo = 0x90;
  else if (c >= 0xF1 && c <= 0xF3)
    n = 4;
  else if (c == 0xF4)
    n = 4, hi = 0x8F;
  else
    return 0;
  if (i + n > s.size()) return 0;
  if (b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  return n;
}

// Every line with a byte that is not valid UTF-8 (its first such byte), in file order; throws
// at the first of them with kReject. A NUL byte is always an error: that is a binary file.
std::vector<RecodedLine> FindNonUtf8Lines(const std::string& bytes, std::size_t start,
                                          const std::string& file, NonUtf8Lines non_utf8) {
  std::vector<RecodedLine> found;
  int line = 1;  // counts LF, CR LF and bare CR line ends, as SplitLines does
  for (std::size_t i = start; i < bytes.size();) {
    const char c = bytes[i];
    if (c == '\0')
      ThrowInputAt(file, line, "encoding",
                   "binary data (NUL byte at byte offset " + std::to_string(i) +
                       "); expected a text export (TA.XT plus / Bluehill), not a binary file");
    if (c == '\n' || c == '\r') {
      if (c == '\n' || i + 1 == bytes.size() || bytes[i + 1] != '\n') ++line;
      ++i;
      continue;
    }
    const std::size_t n = Utf8SequenceLength(bytes, i);
    if (n > 0) {
      i += n;
      continue;
    }
    const RecodedLine bad{line, static_cast<unsigned char>(c), i};
    if (non_utf8 == NonUtf8Lines::kReject)
      ThrowInputAt(file, line, "encoding",
                   InvalidUtf8Message(bad) + "; expected UTF-8 text (re-save the export as UTF-8)");
    if (found.empty() || found.back().line != line) found.push_back(bad);
    ++i;
  }
  return found;
}

std::vector<std::string> SplitLines(const std::string& text, bool* crlf) {
  std::vector<std::string> lines;
  std::string current;
  *crlf = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\r' || c == '\n') {
      if (c == '\r') {
        *crlf = true;
        if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
      }
      lines.push_back(std::move(current));
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) lines.push_back(std::move(current));
  return lines;
}

std::string Trim(std::string_view s) {
  const auto not_space = [](char c) { return !std::isspace(static_cast<unsigned char>(c)); };
  const auto b = std::find_if(s.begin(), s.end(), not_space);
  const auto e = std::find_if(s.rbegin(), s.rend(), not_space).base();
  return b < e ? std::string(b, e) : std::string();
}

bool IsNanOrInf(const std::string& s) {
  std::string t = Lowercase(s);
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.erase(0, 1);
  for (const char* word : {"nan", "inf", "infinity", "1.#ind", "1.#inf", "1.#qnan", "#n/a", "n/a"})
    if (t.rfind(word, 0) == 0 && (t.size() == std::strlen(word) || t[std::strlen(word)] == '('))
      return true;
  return false;
}

bool Digit(char c) { return c >= '0' && c <= '9'; }

// Reads [eE][+-]digits at s[i]; returns the index after it, or npos when malformed.
std::size_t SkipExponent(const std::string& s, std::size_t i) {
  if (i == s.size() || (s[i] != 'e' && s[i] != 'E')) return i;
  ++i;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  const std::size_t start = i;
  while (i < s.size() && Digit(s[i])) ++i;
  return i == start ? std::string::npos : i;
}

// Plain "[+-]digits[.digits][e[+-]digits]" (or ".5"): the only form handed to from_chars.
bool IsPlainNumber(const std::string& s) {
  std::size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
  std::size_t digits = 0;
  while (i < s.size() && Digit(s[i])) ++i, ++digits;
  if (i < s.size() && s[i] == '.')
    for (++i; i < s.size() && Digit(s[i]); ++i) ++digits;
  if (digits == 0) return false;
  return SkipExponent(s, i) == s.size();
}

// "[+-]d{1,3}(,ddd)+[.digits][e...]"
bool IsThousandsGrouped(const std::string& s) {
  std::size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
  std::size_t lead = 0;
  while (i < s.size() && Digit(s[i])) ++i, ++lead;
  if (lead < 1 || lead > 3 || i == s.size() || s[i] != ',') return false;
  while (i < s.size() && s[i] == ',') {
    for (int k = 1; k <= 3; ++k)
      if (i + k >= s.size() || !Digit(s[i + k])) return false;
    i += 4;
  }
  if (i < s.size() && s[i] == '.')
    for (++i; i < s.size() && Digit(s[i]);) ++i;
  return SkipExponent(s, i) == s.size();
}

void NoteSeparator(bool comma, DecimalStyle& style, const std::string& file, int line,
                   const std::string& column) {
  int& mine = comma ? style.first_comma_line : style.first_point_line;
  const int other = comma ? style.first_point_line : style.first_comma_line;
  if (mine == 0) mine = line;
  if (other != 0)
    ThrowInputAt(file, line, column,
                 std::string("mixed decimal separators: a decimal ") + (comma ? "comma" : "point") +
                     " here, a decimal " + (comma ? "point" : "comma") + " on line " +
                     std::to_string(other) + "; expected one separator in the whole file");
}

// Rewrites the field to from_chars form, or returns "" when it cannot be a number.
std::string Canonical(const Field& field, char delimiter, DecimalStyle& style,
                      const std::string& file, int line, const std::string& column) {
  std::string s = field.text;
  const bool has_comma = s.find(',') != std::string::npos;
  const bool has_point = s.find('.') != std::string::npos;
  if (has_comma && (delimiter == ',' || has_point)) {  // thousands separators: "1,234.5"
    if (!IsThousandsGrouped(s)) return "";
    s.erase(std::remove(s.begin(), s.end(), ','), s.end());
    if (has_point) NoteSeparator(false, style, file, line, column);
    return s;
  }
  if (has_comma) {  // decimal comma, only with a tab or semicolon delimiter
    std::replace(s.begin(), s.end(), ',', '.');
    if (!IsPlainNumber(s)) return "";
    NoteSeparator(true, style, file, line, column);
    return s;
  }
  if (!IsPlainNumber(s)) return "";
  if (has_point) NoteSeparator(false, style, file, line, column);
  return s;
}

}  // namespace

std::string ReadFileBytes(const std::filesystem::path& path) {
  const PathKind kind = KindOfPath(path);
  if (kind != PathKind::kRegularFile)
    ThrowInputAt(path.string(), 0, "",
                 (kind == PathKind::kMissing ? "no such file" : "is " + DescribePathKind(kind)) +
                     "; expected an instrument text export file (TA.XT plus or Bluehill)");
  std::ifstream in(path, std::ios::binary);
  if (!in) ThrowInputAt(path.string(), 0, "", "cannot open the file for reading");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string InvalidUtf8Message(const RecodedLine& line) {
  return "invalid UTF-8 (byte " + Hex(line.byte) + " at byte offset " +
         std::to_string(line.offset) + ")";
}

TextLines DecodeText(const std::string& bytes, const std::string& file, NonUtf8Lines non_utf8) {
  TextLines out;
  if (bytes.size() >= 2 &&
      ((bytes[0] == '\xFF' && bytes[1] == '\xFE') || (bytes[0] == '\xFE' && bytes[1] == '\xFF')))
    ThrowInputAt(file, 1, "encoding",
                 "UTF-16 text; expected UTF-8 (re-save the export as UTF-8 text)");
  std::size_t start = 0;
  if (bytes.rfind("\xEF\xBB\xBF", 0) == 0) {
    out.had_bom = true;
    start = 3;
  }
  out.recoded = FindNonUtf8Lines(bytes, start, file, non_utf8);
  out.lines = SplitLines(bytes.substr(start), &out.crlf);
  for (const RecodedLine& r : out.recoded)
    out.lines[r.line - 1] = Windows1252ToUtf8(out.lines[r.line - 1]);
  const bool blank = std::all_of(out.lines.begin(), out.lines.end(),
                                 [](const std::string& l) { return Trim(l).empty(); });
  if (blank)
    ThrowInputAt(file, 1, "file",
                 "the file is empty; expected a TA.XT plus (Exponent) or Instron Bluehill export");
  return out;
}

std::vector<Field> SplitFields(std::string_view line, char delimiter) {
  std::vector<Field> fields;
  std::size_t i = 0;
  while (true) {
    Field f;
    while (i < line.size() && line[i] == ' ') ++i;
    if (i < line.size() && line[i] == '"') {
      f.quoted = true;
      for (++i; i < line.size(); ++i) {
        if (line[i] != '"') {
          f.text += line[i];
          continue;
        }
        if (i + 1 < line.size() && line[i + 1] == '"') {
          f.text += '"';
          ++i;
          continue;
        }
        ++i;
        break;
      }
      const std::size_t end = line.find(delimiter, i);
      f.text =
          Trim(f.text) + Trim(line.substr(i, end == std::string_view::npos ? line.npos : end - i));
      i = end;
    } else {
      const std::size_t end = line.find(delimiter, i);
      f.text = Trim(line.substr(i, end == std::string_view::npos ? line.npos : end - i));
      i = end;
    }
    fields.push_back(std::move(f));
    if (i == std::string_view::npos) break;
    ++i;  // past the delimiter
  }
  return fields;
}

double ParseNumber(const Field& field, char delimiter, DecimalStyle& style, const std::string& file,
                   int line, const std::string& column) {
  if (IsNanOrInf(field.text))
    ThrowInputAt(file, line, column,
                 "'" + field.text + "' (NaN or infinity); expected a finite number");
  std::string s = Canonical(field, delimiter, style, file, line, column);
  if (s.empty())
    ThrowInputAt(file, line, column,
                 "'" + field.text + "' is not a number; expected a decimal number such as 12.5" +
                     (delimiter == ',' ? "" : " or 12,5"));
  if (s[0] == '+') s.erase(0, 1);
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(value))
    ThrowInputAt(file, line, column,
                 "'" + field.text + "' is out of range; expected a finite number");
  return value;
}

bool LooksLikeNumber(std::string_view text) {
  std::string s = Trim(text);
  std::replace(s.begin(), s.end(), ',', '.');
  return IsPlainNumber(s);
}

}  // namespace bpm

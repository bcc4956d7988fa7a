// The text layer under the instrument readers: file bytes to lines (UTF-8 check, BOM, CRLF;
// Windows-1252 lines where the caller allows them), a line to fields (tab, comma or semicolon,
// CSV quotes), a field to a number (decimal comma, quoted thousands separators). Everything that
// cannot be read throws bpm::Error kInput with "file:line: field: what was expected".
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace bpm {

// A line that was not valid UTF-8 and was decoded as Windows-1252 (NonUtf8Lines::kWindows1252).
struct RecodedLine {
  int line = 0;            // 1-based file line
  unsigned char byte = 0;  // its first byte that is not valid UTF-8
  std::size_t offset = 0;  // byte offset of that byte in the file
};

struct TextLines {
  std::vector<std::string> lines;    // lines[i] is line i + 1 of the file, without its line end
  bool had_bom = false;              // the file began with a UTF-8 byte order mark
  bool crlf = false;                 // the file used CR LF (or bare CR) line ends
  std::vector<RecodedLine> recoded;  // lines decoded as Windows-1252, in file order
};

// What DecodeText does with a line that is not valid UTF-8.
enum class NonUtf8Lines {
  kReject,       // an input error at that line
  kWindows1252,  // decode the line as Windows-1252 and list it in TextLines::recoded; the
                 // caller decides whether that line may be non-UTF-8 (instrument metadata may,
                 // a data row may not: InvalidUtf8Message)
};

// Reads a whole file; a missing or unreadable file, or a path that is no regular file (a
// directory, say), is bad input (kInput) that says what the path is.
std::string ReadFileBytes(const std::filesystem::path& path);

// Checks and splits text. Rejects an empty file, NUL bytes, UTF-16 and, unless `non_utf8` says
// otherwise, invalid UTF-8 (with the line where it happens). `file` names the source in messages.
TextLines DecodeText(const std::string& bytes, const std::string& file,
                     NonUtf8Lines non_utf8 = NonUtf8Lines::kReject);

// "invalid UTF-8 (byte 0xB0 at byte offset 33)": the message of a recoded line that may not be.
std::string InvalidUtf8Message(const RecodedLine& line);

struct Field {
  std::string text;     // without surrounding quotes and spaces; "" inside quotes becomes "
  bool quoted = false;  // the field was in double quotes
};

// Splits one line on `delimiter`, honouring double quotes. An empty line gives one empty field.
std::vector<Field> SplitFields(std::string_view line, char delimiter);

// Tracks which decimal separator a file uses, so that a file mixing "1,5" and "1.5" is caught.
struct DecimalStyle {
  int first_comma_line = 0;  // first line with a decimal comma; 0: none yet
  int first_point_line = 0;  // first line with a decimal point; 0: none yet
};

// Parses a non-empty field as a finite number. With a tab or semicolon delimiter a decimal comma
// is accepted ("12,5"); in quoted fields thousands separators are accepted ("1,234.5").
// Throws kInput at file:line: field for text, NaN/inf, or mixed decimal separators.
double ParseNumber(const Field& field, char delimiter, DecimalStyle& style, const std::string& file,
                   int line, const std::string& column);

// True if the text would parse as a number under some delimiter ("12.5", "12,5", "-1e3").
bool LooksLikeNumber(std::string_view text);

}  // namespace bpm

#include "partial_file.h"

#include <charconv>

#include "bond_model/error.h"

namespace bpm {

std::filesystem::path PartialPath(const std::filesystem::path& path) {
  std::filesystem::path p = path;
  p += ".partial";
  return p;
}

void RenameOrThrow(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::error_code ec;
  std::filesystem::rename(from, to, ec);
  if (ec) ThrowIo("cannot rename " + from.string() + " to " + to.string() + ": " + ec.message());
}

void PartialTextFile::Open(const std::filesystem::path& path, const std::string& header) {
  path_ = path;
  const std::filesystem::path tmp = PartialPath(path);
  out_.open(tmp, std::ios::binary | std::ios::trunc);
  if (!out_) ThrowIo("cannot open " + tmp.string() + " for writing");
  WriteLine(header);
}

void PartialTextFile::WriteLine(const std::string& line) {
  out_ << line << '\n';
  if (!out_) ThrowIo("cannot write " + PartialPath(path_).string());
}

void PartialTextFile::Commit() {
  out_.close();
  if (!out_) ThrowIo("cannot finish writing " + PartialPath(path_).string());
  RenameOrThrow(PartialPath(path_), path_);
}

std::string FormatDouble(double value) {
  char text[64];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  return std::string(text, result.ptr);
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

}  // namespace bpm

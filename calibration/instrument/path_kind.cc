#include "calibration/instrument/path_kind.h"

namespace bpm {

PathKind KindOfPath(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status s = std::filesystem::status(path, ec);
  if (s.type() == std::filesystem::file_type::not_found) return PathKind::kMissing;
  if (ec) return PathKind::kInaccessible;
  if (std::filesystem::is_regular_file(s)) return PathKind::kRegularFile;
  if (std::filesystem::is_directory(s)) return PathKind::kDirectory;
  return PathKind::kOther;
}

std::string DescribePathKind(PathKind kind) {
  switch (kind) {
    case PathKind::kMissing:
      return "missing";
    case PathKind::kRegularFile:
      return "a regular file";
    case PathKind::kDirectory:
      return "a directory";
    case PathKind::kInaccessible:
      return "not accessible (a folder on the way to it cannot be searched)";
    case PathKind::kOther:
      break;
  }
  return "not a regular file or directory (a pipe, socket or device)";
}

}  // namespace bpm

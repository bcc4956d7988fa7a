// What a path given to `bpmcal import` is, for its messages: an export named by a folder is
// reported as "is a directory" and an output folder named by a file as "is a regular file",
// rather than as missing or as "not a folder" without saying what it is.
#pragma once

#include <filesystem>
#include <string>

namespace bpm {

enum class PathKind {
  kMissing,       // nothing there (a dangling symbolic link included)
  kRegularFile,   // a file (or a symbolic link to one)
  kDirectory,     // a folder (or a symbolic link to one)
  kOther,         // a named pipe, socket or device
  kInaccessible,  // cannot be looked at (a folder on the way to it is not searchable)
};

// The kind of what `path` names, following symbolic links.
PathKind KindOfPath(const std::filesystem::path& path);

// "a regular file", "a directory", ... : the words after "is" in a message.
std::string DescribePathKind(PathKind kind);

}  // namespace bpm

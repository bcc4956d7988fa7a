// The identity of a long run for its checkpoints: every input that changes the results, by
// name, in one canonical JSON text, hashed. A checkpoint stores its run's key and a resume
// whose key differs is refused, so a checkpoint never continues a different run.
//
//   std::string key = bpm::RunKey("compress").Add("bonds", BondParametersJson(b))
//                         .AddFile("block", block_path).Add("dt", o.dt).Digest();
//
// What goes in: every setting and file that can move a number of the results; what stays out:
// thread counts, output paths, progress and checkpoint settings (results are bitwise the same
// for any of them).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace bpm {

class RunKey {
 public:
  explicit RunKey(std::string command) : command_(std::move(command)) {}
  RunKey& Add(const std::string& name, nlohmann::json value);
  // The file's SHA-256 under `name`. Throws kIo when it cannot be read.
  RunKey& AddFile(const std::string& name, const std::filesystem::path& path);
  // "<command>:<SHA-256 of the fields' JSON, keys sorted>". Doubles are written to round-trip.
  std::string Digest() const;
  // The fields by name (the text the digest hashes), kept beside it so that a refused resume can
  // say which input differs.
  const nlohmann::json& fields() const { return fields_; }

 private:
  std::string command_;
  nlohmann::json fields_ = nlohmann::json::object();
};

}  // namespace bpm

#pragma once
// Whole-file writes that a reader never sees half done: a crash or a full disk leaves the
// previous file (or none), never a truncated one that a resumed study would take for a result.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace meniscus {

// A file that could not be written: what() is "cannot write PATH"; reason() says why (the
// system's words: "No space left on device", "Read-only file system").
class FileWriteError : public std::runtime_error {
 public:
  FileWriteError(const std::filesystem::path& path, std::string reason)
      : std::runtime_error("cannot write " + path.string()), reason_(std::move(reason)) {}
  const std::string& reason() const noexcept { return reason_; }

 private:
  std::string reason_;
};

// Writes TEXT to PATH.tmp, flushes it to the disk (fsync) and checks every step, then renames it
// over PATH (bytes as given, no newline translation). Throws FileWriteError and removes the
// temporary when any step fails. The file is created with `permissions` (less the umask) from
// its first byte, so that a secret is never readable by others, not even as the temporary.
void write_file_atomically(const std::filesystem::path& path, std::string_view text,
                           std::filesystem::perms permissions = std::filesystem::perms(0666));

// The whole file as bytes; nullopt when it cannot be opened (missing). Throws
// std::runtime_error("cannot read PATH") when it opens but reading fails.
std::optional<std::string> read_whole_file(const std::filesystem::path& path);

}  // namespace meniscus

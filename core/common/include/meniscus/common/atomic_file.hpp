#pragma once
// Whole-file writes that a reader never sees half done: a crash or a full disk leaves the
// previous file (or none), never a truncated one that a resumed study would take for a result.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace meniscus {

// Writes TEXT to PATH.tmp, flushes and checks it, then renames it over PATH (bytes as given, no
// newline translation). Throws std::runtime_error("cannot write PATH") and removes the
// temporary when any step fails.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

// The whole file as bytes; nullopt when it cannot be opened (missing). Throws
// std::runtime_error("cannot read PATH") when it opens but reading fails.
std::optional<std::string> read_whole_file(const std::filesystem::path& path);

}  // namespace meniscus

#pragma once
// Follows an export that is still being written: feed it the bytes appended to the file, and it
// returns each point once the line holding it is complete. A partial last line (or an odd byte
// of a UTF-16 file) is held back until the rest arrives. Feeding a file in any chunk sizes gives
// exactly the points that parse_export gives for the whole file.
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "meniscus/acquisition/model.hpp"
#include "meniscus/acquisition/parse.hpp"

namespace meniscus::acquisition {

struct FollowedPoint {
  std::size_t block = 0;  // index in ExportFollower::current().blocks
  Point point;
};

class ExportFollower {
 public:
  ExportFollower(std::string source, ParseOptions options = {});
  ~ExportFollower();
  ExportFollower(ExportFollower&&) noexcept;
  ExportFollower& operator=(ExportFollower&&) noexcept;

  // Appended bytes in, completed points out. Throws ParseError on fatal problems; after one,
  // every later call throws it again.
  std::vector<FollowedPoint> feed(std::string_view bytes);
  // The writer is done: flushes what is held back (a last line without its line break) and runs
  // the end-of-file checks (truncation as in ParseOptions::accept_truncated).
  std::vector<FollowedPoint> finish();

  // What is known so far: format, encoding, blocks with their columns, issues. Blocks hold no
  // points here (they are handed out by feed), but their row counters are kept up to date.
  const Export& current() const;
  std::size_t bytes_fed() const { return bytes_fed_; }

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t bytes_fed_ = 0;
};

}  // namespace meniscus::acquisition

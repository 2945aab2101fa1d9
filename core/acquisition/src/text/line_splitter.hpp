#pragma once
// Cuts decoded text into numbered lines. Only '\n' ends a line; one '\r' before it is dropped.
// A last line without its '\n' is held until more text comes, or handed out by finish().
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace meniscus::acquisition::text {

struct Line {
  std::size_t number = 0;  // 1-based
  std::string text;
  bool terminated = true;  // false for a last line that had no line break
};

class LineSplitter {
 public:
  void append(std::string_view text, std::vector<Line>& out);
  void finish(std::vector<Line>& out);
  std::size_t next_line_number() const { return next_line_; }
  std::size_t partial_size() const { return partial_.size(); }

 private:
  std::string partial_;
  std::size_t next_line_ = 1;
};

}  // namespace meniscus::acquisition::text

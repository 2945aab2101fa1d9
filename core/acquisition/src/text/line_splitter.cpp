#include "text/line_splitter.hpp"

namespace meniscus::acquisition::text {

void LineSplitter::append(std::string_view text, std::vector<Line>& out) {
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) {
      partial_.append(text.substr(start));
      return;
    }
    partial_.append(text.substr(start, end - start));
    if (!partial_.empty() && partial_.back() == '\r') partial_.pop_back();
    out.push_back(Line{next_line_++, std::move(partial_), true});
    partial_.clear();
    start = end + 1;
  }
}

void LineSplitter::finish(std::vector<Line>& out) {
  if (partial_.empty()) return;
  if (partial_.back() == '\r') partial_.pop_back();
  out.push_back(Line{next_line_++, std::move(partial_), false});
  partial_.clear();
}

}  // namespace meniscus::acquisition::text

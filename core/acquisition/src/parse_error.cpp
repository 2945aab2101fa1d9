#include "meniscus/acquisition/parse_error.hpp"

namespace meniscus::acquisition {

std::string location(const std::string& source, std::size_t line, std::size_t column) {
  std::string out = source.empty() ? std::string("<input>") : source;
  if (line != 0) {
    // Appended piece by piece: GCC 12 warns (falsely) on ":" + std::to_string(...).
    out += ':';
    out += std::to_string(line);
    if (column != 0) {
      out += ':';
      out += std::to_string(column);
    }
  }
  return out;
}

ParseError::ParseError(std::string source, std::size_t line, std::size_t column,
                       const std::string& message)
    : meniscus::InputError(location(source, line, column), message),
      source_(std::move(source)),
      line_(line),
      column_(column),
      detail_(message) {}

}  // namespace meniscus::acquisition

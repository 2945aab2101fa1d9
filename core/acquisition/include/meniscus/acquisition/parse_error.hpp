#pragma once
// The error a parser throws when it cannot go on: says where (source, line, column) and what.
#include <cstddef>
#include <string>

#include "meniscus/common/error.hpp"

namespace meniscus::acquisition {

class ParseError : public meniscus::InputError {
 public:
  // line and column are 1-based; 0 when unknown. what() reads "source:line:column: message".
  ParseError(std::string source, std::size_t line, std::size_t column, const std::string& message);

  const std::string& source() const noexcept { return source_; }
  std::size_t line() const noexcept { return line_; }
  std::size_t column() const noexcept { return column_; }
  const std::string& detail() const noexcept { return detail_; }

 private:
  std::string source_;
  std::size_t line_;
  std::size_t column_;
  std::string detail_;
};

// "source:line:column", leaving out what is unknown.
std::string location(const std::string& source, std::size_t line, std::size_t column);

}  // namespace meniscus::acquisition

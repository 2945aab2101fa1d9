#include "meniscus/acquisition/column_mapping.hpp"

#include <charconv>

#include "meniscus/acquisition/parse_error.hpp"
#include "text/cells.hpp"

namespace meniscus::acquisition {
namespace {

std::optional<std::size_t> positive_number(std::string_view text) {
  text = text::trim(text);
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc{} || end != text.data() + text.size() || value == 0) {
    return std::nullopt;
  }
  return value;
}

std::string unquote(std::string_view text) {
  text = text::trim(text);
  if (text.size() >= 2 && text.front() == '"' && text.back() == '"') {
    text = text.substr(1, text.size() - 2);
  }
  return std::string(text);
}

ColumnSelector selector(std::string_view text, const std::string& source, std::size_t line) {
  text = text::trim(text);
  ColumnSelector result;
  if (!text.empty() && text.front() == '#') {
    const auto index = positive_number(text.substr(1));
    if (!index) throw ParseError(source, line, 0, "column position must be #1, #2, ...");
    result.index = *index;
  } else {
    result.label = unquote(text);
    if (result.label.empty()) throw ParseError(source, line, 0, "empty column name");
  }
  return result;
}

char separator_named(std::string_view value, const std::string& source, std::size_t line) {
  const std::string folded = text::fold(value);
  if (folded == "tab" || folded == "\\t") return '\t';
  if (folded == "comma" || folded == ",") return ',';
  if (folded == "semicolon" || folded == ";") return ';';
  if (folded == "space") return ' ';
  if (folded == "|" || folded == "pipe") return '|';
  throw ParseError(
      source, line, 0,
      "separator must be tab, comma, semicolon, space or pipe, not '" + std::string(value) + "'");
}

char decimal_named(std::string_view value, const std::string& source, std::size_t line) {
  const std::string folded = text::fold(value);
  if (folded == "comma" || folded == ",") return ',';
  if (folded == "point" || folded == "dot" || folded == ".") return '.';
  throw ParseError(source, line, 0,
                   "decimal must be comma or point, not '" + std::string(value) + "'");
}

// A '#' after a space starts a comment, unless a digit follows: "#3" is a column position.
std::string_view without_comment(std::string_view line) {
  for (std::size_t i = line.find('#'); i != std::string_view::npos; i = line.find('#', i + 1)) {
    const bool after_space = i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t';
    const bool before_digit = i + 1 < line.size() && line[i + 1] >= '0' && line[i + 1] <= '9';
    if (after_space && !before_digit) return line.substr(0, i);
  }
  return line;
}

}  // namespace

ColumnMapping parse_column_mapping(std::string_view text, const std::string& source) {
  ColumnMapping mapping;
  std::size_t line_number = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    line = without_comment(line);
    line = text::trim(line);
    if (line.empty() || line.front() == '#') continue;
    const std::size_t equals = line.find('=');
    if (equals == std::string_view::npos) {
      throw ParseError(source, line_number, 0, "expected 'key = value'");
    }
    const std::string key = text::fold(line.substr(0, equals));
    const std::string_view value = text::trim(line.substr(equals + 1));
    if (key == "separator") {
      mapping.separator = separator_named(value, source, line_number);
    } else if (key == "decimal") {
      mapping.decimal = decimal_named(value, source, line_number);
    } else if (key == "header_line" || key == "units_line") {
      const auto n = positive_number(value);
      if (!n) throw ParseError(source, line_number, 0, key + " must be a line number (1, 2, ...)");
      (key == "header_line" ? mapping.header_line : mapping.units_line) = *n;
    } else if (key == "block_column") {
      mapping.block_column = selector(value, source, line_number);
    } else if (const auto channel = channel_from_name(key)) {
      MappedColumn column;
      column.channel = *channel;
      std::string_view where = value;
      if (!where.empty() && where.back() == ']') {
        const std::size_t open = where.rfind('[');
        if (open == std::string_view::npos) {
          throw ParseError(source, line_number, 0, "unit without its opening '['");
        }
        column.unit = std::string(text::trim(where.substr(open + 1, where.size() - open - 2)));
        where = where.substr(0, open);
      }
      column.column = selector(where, source, line_number);
      mapping.columns.push_back(std::move(column));
    } else {
      throw ParseError(source, line_number, 0,
                       "unknown key '" + key +
                           "': expected separator, decimal, header_line, units_line, "
                           "block_column or a channel name such as torque or normal_force");
    }
  }
  if (mapping.units_line != 0 && mapping.units_line == mapping.header_line) {
    throw ParseError(source, 0, 0, "units_line and header_line must differ");
  }
  return mapping;
}

}  // namespace meniscus::acquisition

#include "text/cells.hpp"

#include "meniscus/acquisition/channel.hpp"
#include "meniscus/acquisition/units.hpp"

namespace meniscus::acquisition::text {

std::vector<std::string> split_cells(std::string_view line, char separator) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(separator, start);
    if (end == std::string_view::npos) {
      cells.emplace_back(line.substr(start));
      return cells;
    }
    cells.emplace_back(line.substr(start, end - start));
    start = end + 1;
  }
}

std::string_view trim(std::string_view text) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  // A non-breaking space (U+00A0) is common around units and numbers in French exports.
  while (text.size() >= 2 && text.substr(0, 2) == "\xC2\xA0") text.remove_prefix(2);
  while (text.size() >= 2 && text.substr(text.size() - 2) == "\xC2\xA0") text.remove_suffix(2);
  return text;
}

namespace {

// ASCII folding of the two-byte UTF-8 sequences C3 80..C3 BF (Latin-1 letters).
std::string_view fold_latin1_letter(unsigned char second) {
  static constexpr std::string_view table[64] = {
      "a", "a", "a", "a", "a", "a", "ae", "c", "e", "e", "e", "e", "i", "i", "i",  "i",
      "d", "n", "o", "o", "o", "o", "o",  "x", "o", "u", "u", "u", "u", "y", "th", "ss",
      "a", "a", "a", "a", "a", "a", "ae", "c", "e", "e", "e", "e", "i", "i", "i",  "i",
      "d", "n", "o", "o", "o", "o", "o",  "/", "o", "u", "u", "u", "u", "y", "th", "y"};
  return table[(second - 0x80u) & 0x3Fu];
}

}  // namespace

std::string fold(std::string_view text) {
  text = trim(text);
  std::string out;
  out.reserve(text.size());
  bool pending_space = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == ' ' || c == '\t') {
      pending_space = !out.empty();
      continue;
    }
    if (pending_space) {
      out += ' ';
      pending_space = false;
    }
    if (c == 0xC3 && i + 1 < text.size()) {
      out += fold_latin1_letter(static_cast<unsigned char>(text[++i]));
    } else if (c == 0xC2 && i + 1 < text.size() &&
               (static_cast<unsigned char>(text[i + 1]) == 0xBA ||
                static_cast<unsigned char>(text[i + 1]) == 0xB0)) {
      out += 'o';  // º and ° in "Nº", "N°"
      ++i;
    } else if (c == 0xC2 && i + 1 < text.size() &&
               static_cast<unsigned char>(text[i + 1]) == 0xA0) {
      pending_space = !out.empty();
      ++i;
    } else if (c >= 'A' && c <= 'Z') {
      out += static_cast<char>(c - 'A' + 'a');
    } else {
      out += static_cast<char>(c);
    }
  }
  if (!out.empty() && out.back() == ':') out.pop_back();
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

bool all_empty(const std::vector<std::string>& cells) {
  for (const auto& cell : cells) {
    if (!trim(cell).empty()) return false;
  }
  return true;
}

std::string join_cells(const std::vector<std::string>& cells, std::size_t from) {
  std::string out;
  for (std::size_t i = from; i < cells.size(); ++i) {
    const std::string_view cell = trim(cells[i]);
    if (cell.empty()) continue;
    if (!out.empty()) out += ' ';
    out += cell;
  }
  return out;
}

std::string quote_cell(std::string_view cell) {
  constexpr std::size_t max_chars = 40;
  std::string out = "'";
  std::size_t shown = 0;
  for (const char ch : cell) {
    const auto c = static_cast<unsigned char>(ch);
    const bool starts_character = (c & 0xC0u) != 0x80u;  // not a UTF-8 continuation byte
    if (starts_character && shown == max_chars) {
      out += "...";
      break;
    }
    if (c < 0x20 || c == 0x7F) {
      static constexpr char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 0xF];
    } else {
      out += ch;
    }
    if (starts_character) ++shown;
  }
  out += "'";
  return out;
}

LabelAndUnit split_label_unit(std::string_view text) {
  const std::string_view whole = trim(text);
  if (whole.empty()) return {};
  const char close = whole.back();
  if (close != ')' && close != ']') return {std::string(whole), {}};
  const char open = close == ')' ? '(' : '[';
  int depth = 0;
  for (std::size_t i = whole.size(); i-- > 0;) {
    if (whole[i] == close) ++depth;
    if (whole[i] == open && --depth == 0) {
      const std::string_view label = trim(whole.substr(0, i));
      const std::string_view unit = trim(whole.substr(i + 1, whole.size() - i - 2));
      if (label.empty()) return {std::string(whole), {}};
      if (!parse_unit(unit) && channel_from_label(whole) != Channel::other) {
        return {std::string(whole), {}};
      }
      return {std::string(label), std::string(unit)};
    }
  }
  return {std::string(whole), {}};
}

char guess_separator(std::string_view line) {
  if (line.find(';') != std::string_view::npos) return ';';
  if (line.find('\t') != std::string_view::npos) return '\t';
  return ',';
}

}  // namespace meniscus::acquisition::text

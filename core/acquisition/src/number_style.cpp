#include "number_style.hpp"

#include <algorithm>
#include <charconv>
#include <string>

#include "text/cells.hpp"

namespace meniscus::acquisition {
namespace {

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

// The cell without sign and exponent: the part where separators can appear.
struct Mantissa {
  std::string_view integer_and_fraction;
  bool has_exponent = false;
};

std::optional<Mantissa> split_mantissa(std::string_view cell) {
  cell = text::trim(cell);
  if (!cell.empty() && (cell.front() == '-' || cell.front() == '+')) cell.remove_prefix(1);
  if (cell.empty()) return std::nullopt;
  Mantissa m;
  const std::size_t e = cell.find_first_of("eE");
  if (e != std::string_view::npos) {
    std::string_view exponent = cell.substr(e + 1);
    if (!exponent.empty() && (exponent.front() == '-' || exponent.front() == '+')) {
      exponent.remove_prefix(1);
    }
    if (exponent.empty()) return std::nullopt;
    for (char c : exponent) {
      if (!is_digit(c)) return std::nullopt;
    }
    m.has_exponent = true;
    cell = cell.substr(0, e);
  }
  if (cell.empty()) return std::nullopt;
  bool any_digit = false;
  for (char c : cell) {
    if (is_digit(c)) {
      any_digit = true;
    } else if (c != '.' && c != ',') {
      return std::nullopt;
    }
  }
  if (!any_digit) return std::nullopt;
  m.integer_and_fraction = cell;
  return m;
}

bool is_nan_spelling(std::string_view cell) {
  const std::string folded = text::fold(cell);
  return folded == "nan" || folded == "-nan" || folded == "+nan" || folded == "n/a" ||
         folded == "na" || folded == "-nan(ind)" || folded == "1.#qnan" || folded == "---";
}

// Digits in well-formed thousands groups: "1", "12", "1,234", "12,345,678".
bool valid_grouping(std::string_view integer_part, char thousands) {
  std::size_t group = 0;
  bool first = true;
  for (char c : integer_part) {
    if (c == thousands) {
      if ((first && (group == 0 || group > 3)) || (!first && group != 3)) return false;
      first = false;
      group = 0;
    } else {
      ++group;
    }
  }
  return first ? group > 0 : group == 3;
}

}  // namespace

bool looks_numeric(std::string_view cell) {
  return split_mantissa(cell).has_value();
}

void DecimalDetector::observe(std::string_view cell) {
  if (forced_ != '\0') return;
  const auto m = split_mantissa(cell);
  if (!m) return;
  const std::string_view s = m->integer_and_fraction;
  const std::size_t points = std::count(s.begin(), s.end(), '.');
  const std::size_t commas = std::count(s.begin(), s.end(), ',');
  if (points == 0 && commas == 0) return;
  if (points > 0 && commas > 0) {
    // "1,513.682" or "1.513,682": the last separator is the decimal one.
    (s.find_last_of(".,") == s.rfind('.') ? point_votes_ : comma_votes_) += 1;
    return;
  }
  if (points + commas > 1) {
    // "1,234,567": repeated separators group thousands, so the decimal is the other one.
    (points > 1 ? comma_votes_ : point_votes_) += 1;
    return;
  }
  const char separator = points == 1 ? '.' : ',';
  const std::size_t at = s.find(separator);
  const std::string_view integer_part = s.substr(0, at);
  const std::size_t fraction_digits = s.size() - at - 1;
  // Only a decimal separator can follow a lone 0, stand before an exponent, or be followed by
  // other than three digits; "1,460" stays ambiguous and casts no vote.
  const bool decimal_for_sure = fraction_digits != 3 || m->has_exponent || integer_part == "0" ||
                                integer_part.empty() || integer_part.size() > 3;
  if (decimal_for_sure) (separator == '.' ? point_votes_ : comma_votes_) += 1;
}

std::optional<char> DecimalDetector::decision(bool end_of_input) const {
  if (forced_ != '\0') return forced_;
  const std::size_t votes = point_votes_ + comma_votes_;
  const bool clear = point_votes_ == 0 || comma_votes_ == 0;
  if (!end_of_input && (votes < decisive_votes || (!clear && votes < 4 * decisive_votes))) {
    return std::nullopt;
  }
  if (point_votes_ == comma_votes_) return hint_;
  return point_votes_ > comma_votes_ ? '.' : ',';
}

ParsedNumber parse_number(std::string_view cell, char decimal) {
  cell = text::trim(cell);
  if (cell.empty() || is_nan_spelling(cell)) return {NumberParse::missing, 0.0, false};
  const auto m = split_mantissa(cell);
  if (!m) return {};
  const char thousands = decimal == '.' ? ',' : '.';
  const std::string_view s = m->integer_and_fraction;
  const std::size_t decimal_at = s.find(decimal);
  if (decimal_at != std::string_view::npos &&
      s.find(decimal, decimal_at + 1) != std::string_view::npos) {
    return {};
  }
  const std::string_view integer_part = s.substr(0, decimal_at);
  const std::string_view fraction_part =
      decimal_at == std::string_view::npos ? std::string_view{} : s.substr(decimal_at + 1);
  if (fraction_part.find(thousands) != std::string_view::npos) return {};
  const bool grouped = integer_part.find(thousands) != std::string_view::npos;
  if (grouped && !valid_grouping(integer_part, thousands)) return {};

  std::string clean;
  clean.reserve(cell.size());
  for (char c : cell) {
    if (c == thousands) continue;
    clean += c == decimal ? '.' : c;
  }
  const char* first = clean.data();
  const char* last = clean.data() + clean.size();
  if (*first == '+') ++first;  // from_chars does not take a leading '+'
  double value = 0.0;
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec != std::errc{} || end != last) return {};
  return {NumberParse::value, value, grouped};
}

}  // namespace meniscus::acquisition

#pragma once
// Numbers as the Windows locale wrote them: decimal point or comma, and sometimes a thousands
// separator (Rheoplus "1,513.682", "1,460"). The decimal separator is decided per file from the
// values that can only be read one way ("2,3981", "0.5", "1,284E-003"); the other separator is
// then accepted as a thousands separator only in well-formed groups of three digits.
#include <cstddef>
#include <optional>
#include <string_view>

namespace meniscus::acquisition {

class DecimalDetector {
 public:
  // Values that must agree before the decision is taken without waiting for the end of input.
  static constexpr std::size_t decisive_votes = 24;

  // '\0' to detect, or the separator the format or mapping imposes.
  explicit DecimalDetector(char forced = '\0') : forced_(forced) {}

  void set_hint(char decimal) { hint_ = decimal; }
  void force(char decimal) { forced_ = decimal; }
  void observe(std::string_view cell);
  // The decision once the evidence is clear; with end_of_input, whatever the evidence says.
  std::optional<char> decision(bool end_of_input) const;

 private:
  char forced_;
  char hint_ = '.';
  std::size_t point_votes_ = 0;
  std::size_t comma_votes_ = 0;
};

enum class NumberParse { value, missing, invalid };

struct ParsedNumber {
  NumberParse kind = NumberParse::invalid;
  double value = 0.0;
  bool grouped = false;  // a thousands separator was used
};

// Parses one cell with the given decimal separator. Empty cells and NaN spellings are `missing`.
ParsedNumber parse_number(std::string_view cell, char decimal);

// True when the cell looks like a number of some style (digits, signs, separators, exponent).
bool looks_numeric(std::string_view cell);

}  // namespace meniscus::acquisition

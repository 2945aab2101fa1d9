#pragma once
// A description of a plain CSV file that no instrument parser knows: which column holds which
// channel and in which unit. Written as a small text file, for instance:
//
//   # lab logger export
//   separator = ;          (tab, comma, semicolon or the character itself; detected if absent)
//   decimal = ,            (comma or point; detected from the values if absent)
//   header_line = 1        (1-based line of the column labels)
//   units_line = 2         (optional: a row of units under the labels)
//   block_column = Step    (optional: a new block starts where this column's value changes)
//   time = t [s]           (channel = column label or #position, then [unit] if the file has none)
//   torque = #3 [mN·m]
//
// Columns the mapping leaves out are still recognised from their labels where possible.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "meniscus/acquisition/channel.hpp"

namespace meniscus::acquisition {

struct ColumnSelector {
  std::string label;      // matched against the header label (case and accents ignored)
  std::size_t index = 0;  // 1-based position; used when non-zero
};

struct MappedColumn {
  Channel channel = Channel::other;
  ColumnSelector column;
  std::string unit;  // empty: from the units row, or from "(unit)" / "[unit]" in the label
};

struct ColumnMapping {
  char separator = '\0';  // '\0': detected from the header line
  char decimal = '\0';    // '\0': detected from the values
  std::size_t header_line = 1;
  std::size_t units_line = 0;  // 0: no units row
  std::optional<ColumnSelector> block_column;
  std::vector<MappedColumn> columns;
};

// Reads the text form above. Throws ParseError naming the line of a bad entry.
ColumnMapping parse_column_mapping(std::string_view text, const std::string& source);

}  // namespace meniscus::acquisition

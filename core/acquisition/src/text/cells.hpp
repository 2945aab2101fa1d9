#pragma once
// Small text helpers shared by the format readers: splitting rows into cells, trimming, and
// folding labels so that "Força Normal", "FORCA NORMAL " and "força normal" compare equal.
#include <string>
#include <string_view>
#include <vector>

namespace meniscus::acquisition::text {

std::vector<std::string> split_cells(std::string_view line, char separator);
std::string_view trim(std::string_view text);
// Lower case, Latin-1 accents dropped (é -> e, ß -> ss, º/° -> o), runs of spaces collapsed,
// surrounding spaces and one trailing ':' removed.
std::string fold(std::string_view text);
// True when every cell is empty after trimming.
bool all_empty(const std::vector<std::string>& cells);
// The non-empty cells from index `from` on, trimmed and joined by one space: the value of a
// "Key:<TAB>value<TAB>more" line.
std::string join_cells(const std::vector<std::string>& cells, std::size_t from);
// A short printable rendering of a cell for messages: quotes, escapes, cut after 40 characters.
std::string quote_cell(std::string_view cell);

struct LabelAndUnit {
  std::string label;
  std::string unit;  // empty when the label carries none
};

// "Torque(N m)", "Time (sequence)(s)", "Torque [mN·m]" -> label and unit. A trailing group that
// is not a unit ("Time (sequence)") stays in the label when the whole label names a channel.
LabelAndUnit split_label_unit(std::string_view text);

// The separator of a delimited header line: ';' before TAB before ','.
char guess_separator(std::string_view line);

}  // namespace meniscus::acquisition::text

#include "assembler.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "meniscus/acquisition/parse_error.hpp"
#include "meniscus/acquisition/units.hpp"
#include "text/cells.hpp"

namespace meniscus::acquisition {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string column_name(const Column& column) {
  return "'" + column.label + "' (column " + std::to_string(column.file_column) + ")";
}

bool is_measured(Channel channel) {
  return channel != Channel::other && channel != Channel::point_number && !is_text_channel(channel);
}

struct PointNumber {
  bool ok = true;
  std::optional<long> number;
  std::string quality;
  bool invalid = false;
};

// "12", "12  (invalid)", "7 (invalide)", or empty for raw waveform rows.
PointNumber parse_point_number(std::string_view cell) {
  PointNumber result;
  cell = text::trim(cell);
  if (cell.empty()) return result;
  std::size_t digits = 0;
  while (digits < cell.size() && cell[digits] >= '0' && cell[digits] <= '9') ++digits;
  long number = 0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + digits, number);
  if (digits == 0 || ec != std::errc{} || end != cell.data() + digits) {
    result.ok = false;
    return result;
  }
  result.number = number;
  std::string_view rest = text::trim(cell.substr(digits));
  if (rest.empty()) return result;
  if (rest.front() != '(' || rest.back() != ')') {
    result.ok = false;
    return result;
  }
  result.quality = std::string(text::trim(rest.substr(1, rest.size() - 2)));
  const std::string folded = text::fold(result.quality);
  result.invalid = folded.starts_with("invalid") || folded.starts_with("ungultig") ||
                   folded.starts_with("nicht gultig");
  return result;
}

}  // namespace

ExportAssembler::ExportAssembler(std::string source, bool retain_points, bool accept_truncated)
    : retain_points_(retain_points), accept_truncated_(accept_truncated) {
  document_.source = std::move(source);
}

Column ExportAssembler::make_column(const ColumnSpec& spec, const BlockSpec& block) {
  Column column;
  column.label = spec.label;
  column.sublabel = spec.sublabel;
  column.unit = spec.unit;
  column.file_column = spec.file_column;
  column.channel = spec.channel.value_or(channel_from_label(spec.label));
  const std::size_t unit_line = block.units_line != 0 ? block.units_line : block.header_line;
  if (is_text_channel(column.channel) || column.channel == Channel::point_number) {
    return column;  // text, or a count: no unit to convert
  }
  if (text::trim(spec.unit).empty()) {
    if (is_measured(column.channel)) {
      throw ParseError(source(), unit_line, spec.file_column,
                       "no unit for " + column_name(column) + ", read as " +
                           std::string(describe(column.channel)) +
                           "; units are never assumed, the file must give one");
    }
    return column;
  }
  const std::optional<UnitConversion> conversion = unit_for_channel(column.channel, spec.unit);
  if (conversion) {
    column.scale = conversion->scale;
    column.offset = conversion->offset;
    column.si_unit = conversion->si_unit;
    return column;
  }
  const std::string unit_text = "'" + spec.unit + "'";
  if (column.channel == Channel::other) {
    warn(unit_line, spec.file_column,
         "unknown unit " + unit_text + " for " + column_name(column) +
             ": its values are kept as written");
    return column;
  }
  if (parse_unit(spec.unit)) {
    throw ParseError(source(), unit_line, spec.file_column,
                     "unit " + unit_text + " does not fit " + column_name(column) + ", read as " +
                         std::string(describe(column.channel)) + " (SI unit " +
                         std::string(si_unit_of(column.channel)) + ")");
  }
  throw ParseError(source(), unit_line, spec.file_column,
                   "unknown unit " + unit_text + " for " + column_name(column) + ", read as " +
                       std::string(describe(column.channel)));
}

std::size_t ExportAssembler::open_block(const BlockSpec& spec) {
  close_block(false);
  Block block;
  block.name = spec.name;
  block.test = spec.test;
  block.result = spec.result;
  block.interval = spec.interval;
  block.line = spec.line;
  block.declared_points = spec.declared_points;
  block.header_gap_m = spec.header_gap_m;
  block.metadata = spec.metadata;
  BlockLayout layout;
  layout.header_line = spec.header_line;
  for (const ColumnSpec& column_spec : spec.columns) {
    Column column = make_column(column_spec, spec);
    layout.known_cells = std::max(layout.known_cells, column.file_column);
    if (!is_text_channel(column.channel)) {
      layout.needed_cells = std::max(layout.needed_cells, column.file_column);
    }
    block.columns.push_back(std::move(column));
  }
  layout.text_warned.assign(block.columns.size(), false);
  if (retain_points_ && spec.declared_points) {
    // The count comes from the file: only a hint. A Point is ~120 bytes, so a bound of 1e6 let a
    // few header lines reserve gigabytes; beyond this the vector grows as the rows come.
    constexpr std::size_t max_reserved = 4096;
    block.points.reserve(std::min(*spec.declared_points, max_reserved));
  }
  infer_channels_from_units(block, spec);
  document_.blocks.push_back(std::move(block));
  layouts_.push_back(std::move(layout));
  return document_.blocks.size() - 1;
}

void ExportAssembler::infer_channels_from_units(Block& block, const BlockSpec& spec) {
  // A torque or a force unit says what an unrecognised label means (a template in another
  // language, a renamed column), when it is the block's only such column.
  for (const auto& [channel, dimension] : {std::pair{Channel::torque, Dimension::torque},
                                           std::pair{Channel::normal_force, Dimension::force}}) {
    if (block.has(channel)) continue;
    Column* only = nullptr;
    std::size_t candidates = 0;
    for (Column& column : block.columns) {
      if (column.channel != Channel::other || column.unit.empty()) continue;
      const auto unit = parse_unit(column.unit);
      if (unit && unit->dimension == dimension) {
        only = &column;
        ++candidates;
      }
    }
    if (candidates != 1) continue;
    only->channel = channel;
    warn(spec.units_line != 0 ? spec.units_line : spec.header_line, only->file_column,
         "column '" + only->label + "' read as " + std::string(to_string(channel)) +
             " from its unit '" + only->unit + "'");
  }
}

void ExportAssembler::close_block(bool at_end) {
  if (document_.blocks.empty()) return;
  const Block& block = document_.blocks.back();
  if (!block.declared_points || *block.declared_points == block.rows) return;
  const std::string what = "block '" + block.name + "' (line " + std::to_string(block.line) +
                           ") announces " + std::to_string(*block.declared_points) + " points, ";
  if (at_end && block.rows < *block.declared_points) {
    truncated(block.line, 0,
              "the file ends after " + std::to_string(block.rows) + " rows: " + what +
                  "the file looks truncated");
  } else {
    warn(block.line, 0, what + std::to_string(block.rows) + " data rows were read");
  }
}

void ExportAssembler::add_row(std::size_t line, std::vector<std::string> cells, bool terminated) {
  if (document_.blocks.empty()) {
    error(line, 1, "data row before any column header: skipped");
    return;
  }
  const std::size_t index = current_block();
  Block& block = document_.blocks[index];
  ++block.rows;
  if (!decimal_) {
    for (const Column& column : block.columns) {
      if (column.channel == Channel::point_number || is_text_channel(column.channel)) continue;
      if (column.file_column <= cells.size()) detector_.observe(cells[column.file_column - 1]);
    }
  }
  pending_.push_back(PendingRow{index, line, std::move(cells), terminated});
  flush(false);
}

void ExportAssembler::flush(bool end_of_input) {
  if (!decimal_) {
    decimal_ = detector_.decision(end_of_input);
    if (decimal_) document_.number_style.decimal = *decimal_;
  }
  // Until the separator is known, rows that read the same either way (integers, text) need not
  // wait; the first row that depends on it holds back itself and every row after it.
  std::size_t done = 0;
  while (done < pending_.size() && (decimal_ || reads_the_same_either_way(pending_[done]))) {
    convert(pending_[done]);
    ++done;
  }
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(done));
}

bool ExportAssembler::reads_the_same_either_way(const PendingRow& row) const {
  for (const Column& column : document_.blocks[row.block].columns) {
    if (column.channel == Channel::point_number || is_text_channel(column.channel)) continue;
    if (column.file_column > row.cells.size()) continue;
    if (row.cells[column.file_column - 1].find_first_of(".,") != std::string::npos) return false;
  }
  return true;
}

void ExportAssembler::convert(const PendingRow& row) {
  Block& block = document_.blocks[row.block];
  BlockLayout& layout = layouts_[row.block];
  const auto skip = [&](std::size_t column, const std::string& why) {
    ++block.skipped_rows;
    error(row.line, column, why + ": row skipped");
  };
  if (row.cells.size() < layout.needed_cells) {
    const std::string why = "row has " + std::to_string(row.cells.size()) +
                            " cells, the header at line " + std::to_string(layout.header_line) +
                            " needs at least " + std::to_string(layout.needed_cells);
    if (!row.terminated) {
      ++block.skipped_rows;
      truncated(row.line, row.cells.size() + 1,
                "the file ends in the middle of this line (" + why + "): it looks truncated");
    } else {
      skip(row.cells.size() + 1, why);
    }
    return;
  }
  for (std::size_t i = layout.known_cells; i < row.cells.size(); ++i) {
    if (!text::trim(row.cells[i]).empty()) {
      skip(i + 1, "value " + text::quote_cell(row.cells[i]) + " beyond the " +
                      std::to_string(layout.known_cells) + " columns of the header at line " +
                      std::to_string(layout.header_line));
      return;
    }
  }

  // Without a decision yet the row holds no separator, so either reading gives the same.
  const char decimal = decimal_.value_or('.');
  Point point;
  point.line = row.line;
  point.values.assign(block.columns.size(), nan);
  std::string missing;
  std::size_t first_missing = 0;
  for (std::size_t c = 0; c < block.columns.size(); ++c) {
    const Column& column = block.columns[c];
    const std::string_view cell = column.file_column <= row.cells.size()
                                      ? std::string_view(row.cells[column.file_column - 1])
                                      : std::string_view{};
    if (column.channel == Channel::status) {
      point.status = std::string(text::trim(cell));
      continue;
    }
    if (is_text_channel(column.channel)) continue;
    if (column.channel == Channel::point_number) {
      const PointNumber number = parse_point_number(cell);
      if (!number.ok) {
        skip(column.file_column, "point number " + text::quote_cell(cell) + " in " +
                                     column_name(column) + " is not a whole number");
        return;
      }
      point.number = number.number;
      point.quality = number.quality;
      point.marked_invalid = number.invalid;
      if (number.number) point.values[c] = static_cast<double>(*number.number);
      continue;
    }
    const ParsedNumber parsed = parse_number(cell, decimal);
    if (parsed.kind == NumberParse::value) {
      point.values[c] = parsed.value * column.scale + column.offset;
      if (parsed.grouped) document_.number_style.thousands = decimal == '.' ? ',' : '.';
    } else if (parsed.kind == NumberParse::missing) {
      missing += (missing.empty() ? "" : ", ") + column_name(column);
      if (first_missing == 0) first_missing = column.file_column;
    } else if (column.channel == Channel::other) {
      if (!layout.text_warned[c]) {
        layout.text_warned[c] = true;
        warn(row.line, column.file_column,
             "text " + text::quote_cell(cell) + " in " + column_name(column) +
                 ": this column's non-numbers are kept as NaN (reported once)");
      }
    } else {
      skip(column.file_column, "not a number: " + text::quote_cell(cell) + " in " +
                                   column_name(column) + ", read as " +
                                   std::string(to_string(column.channel)) +
                                   (decimal_ == ',' ? " (decimal comma)" : ""));
      return;
    }
  }
  if (!missing.empty()) warn(row.line, first_missing, "missing value in " + missing + ": NaN");
  if (point.marked_invalid) ++block.invalid_points;
  store(row.block, std::move(point));
}

void ExportAssembler::store(std::size_t block, Point point) {
  if (retain_points_) {
    document_.blocks[block].points.push_back(std::move(point));
  } else {
    new_points_.push_back(FollowedPoint{block, std::move(point)});
  }
}

void ExportAssembler::warn(std::size_t line, std::size_t column, std::string message) {
  document_.issues.push_back(
      ParseIssue{ParseIssue::Severity::warning, line, column, std::move(message)});
}

void ExportAssembler::error(std::size_t line, std::size_t column, std::string message) {
  document_.issues.push_back(
      ParseIssue{ParseIssue::Severity::error, line, column, std::move(message)});
}

void ExportAssembler::truncated(std::size_t line, std::size_t column, const std::string& message) {
  if (!accept_truncated_) throw ParseError(source(), line, column, message);
  document_.truncated = true;
  error(line, column, message);
}

void ExportAssembler::finish() {
  flush(true);
  close_block(true);
}

std::vector<FollowedPoint> ExportAssembler::take_new_points() {
  std::vector<FollowedPoint> out;
  out.swap(new_points_);
  return out;
}

}  // namespace meniscus::acquisition

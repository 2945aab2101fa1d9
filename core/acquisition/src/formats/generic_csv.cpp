// A plain delimited file described by a ColumnMapping: a header line, an optional units line,
// then data rows; an optional column whose changes start new blocks.
#include <algorithm>
#include <string>
#include <vector>

#include "formats/reader.hpp"
#include "meniscus/acquisition/parse_error.hpp"
#include "text/cells.hpp"

namespace meniscus::acquisition {
namespace {

bool selects(const ColumnSelector& selector, std::size_t index, std::string_view label) {
  if (selector.index != 0) return selector.index == index + 1;
  return text::fold(selector.label) == text::fold(label) ||
         text::fold(selector.label) == text::fold(text::split_label_unit(label).label);
}

class GenericCsvReader final : public FormatReader {
 public:
  GenericCsvReader(ExportAssembler& out, ColumnMapping mapping)
      : out_(out), mapping_(std::move(mapping)) {
    if (mapping_.decimal != '\0') out_.decimal_detector().force(mapping_.decimal);
  }

  void consume(const text::Line& line) override {
    if (line.number < mapping_.header_line) {
      const std::string_view trimmed = text::trim(line.text);
      if (!trimmed.empty())
        out_.document().metadata.emplace_back("line " + std::to_string(line.number),
                                              std::string(trimmed));
      return;
    }
    if (line.number == mapping_.header_line) {
      separator_ =
          mapping_.separator != '\0' ? mapping_.separator : text::guess_separator(line.text);
      out_.document().field_separator = separator_;
      if (separator_ == ',' && mapping_.decimal == '\0') out_.decimal_detector().force('.');
      if (separator_ == ';') out_.decimal_detector().set_hint(',');
      header_ = text::split_cells(line.text, separator_);
      header_line_ = line.number;
      return;
    }
    if (line.number == mapping_.units_line) {
      units_ = text::split_cells(line.text, separator_);
      return;
    }
    const std::string_view trimmed = text::trim(line.text);
    if (trimmed.empty() || trimmed.front() == '#') return;
    if (header_.empty()) return;
    if (mapping_.units_line > line.number) return;
    std::vector<std::string> cells = text::split_cells(line.text, separator_);
    if (cells == header_) {
      out_.warn(line.number, 1, "the column header is repeated here: ignored");
      return;
    }
    if (!columns_ready_) build_columns();
    const std::string key = block_cell_ && *block_cell_ < cells.size()
                                ? std::string(text::trim(cells[*block_cell_]))
                                : std::string{};
    if (!block_open_ || key != block_key_) open_block(key, line);
    out_.add_row(line.number, std::move(cells), line.terminated);
  }

  void finish() override {
    if (header_.empty()) {
      out_.truncated(
          0, 0, "the file ends before its header line " + std::to_string(mapping_.header_line));
    }
  }

 private:
  void build_columns() {
    columns_ready_ = true;
    for (std::size_t i = 0; i < header_.size(); ++i) {
      const std::string_view raw = text::trim(header_[i]);
      if (raw.empty()) continue;
      const text::LabelAndUnit split = text::split_label_unit(raw);
      ColumnSpec column;
      column.label = split.label;
      column.file_column = i + 1;
      column.unit = split.unit;
      if (i < units_.size() && !text::trim(units_[i]).empty()) {
        column.unit = std::string(text::trim(units_[i]));
      }
      for (const MappedColumn& mapped : mapping_.columns) {
        if (!selects(mapped.column, i, raw)) continue;
        column.channel = mapped.channel;
        if (!mapped.unit.empty()) column.unit = mapped.unit;
      }
      if (mapping_.block_column && selects(*mapping_.block_column, i, raw)) {
        block_cell_ = i;
        column.channel = Channel::action_name;  // text: names the block
      }
      columns_.push_back(std::move(column));
    }
    for (const MappedColumn& mapped : mapping_.columns) {
      const bool found = std::any_of(header_.begin(), header_.end(), [&](const std::string& h) {
        const auto i = static_cast<std::size_t>(&h - header_.data());
        return selects(mapped.column, i, text::trim(h));
      });
      if (!found) {
        throw ParseError(out_.source(), header_line_, 0,
                         "the column mapping puts " + std::string(to_string(mapped.channel)) +
                             " in column " +
                             (mapped.column.index != 0 ? "#" + std::to_string(mapped.column.index)
                                                       : "'" + mapped.column.label + "'") +
                             ", which the header line does not have");
      }
    }
  }

  void open_block(const std::string& key, const text::Line& line) {
    BlockSpec spec;
    spec.name = key.empty() ? "data" : key;
    spec.interval = ++blocks_;
    spec.line = line.number;
    spec.header_line = header_line_;
    spec.units_line = mapping_.units_line;
    spec.columns = columns_;
    out_.open_block(spec);
    block_open_ = true;
    block_key_ = key;
  }

  ExportAssembler& out_;
  ColumnMapping mapping_;
  char separator_ = ',';
  std::vector<std::string> header_;
  std::vector<std::string> units_;
  std::size_t header_line_ = 0;
  std::vector<ColumnSpec> columns_;
  bool columns_ready_ = false;
  std::optional<std::size_t> block_cell_;
  bool block_open_ = false;
  std::string block_key_;
  int blocks_ = 0;
};

}  // namespace

std::unique_ptr<FormatReader> make_generic_csv_reader(ExportAssembler& out,
                                                      const ColumnMapping& mapping) {
  return std::make_unique<GenericCsvReader>(out, mapping);
}

}  // namespace meniscus::acquisition

// Anton Paar RheoCompass: Project, then Test / Result / interval blocks. Each interval is an
// "Interval and data points: k n" line, a header row ("Interval data:" then the labels), sub-header
// rows (often empty), a units row ("[s] [mN·m] ..."), then data rows starting with an empty cell.
#include <charconv>
#include <string>
#include <vector>

#include "formats/labelled_columns.hpp"
#include "formats/reader.hpp"
#include "formats/rheocompass_labels.hpp"
#include "meniscus/acquisition/parse_error.hpp"
#include "text/cells.hpp"

namespace meniscus::acquisition {
namespace {

using rheocompass::Section;

constexpr std::size_t max_subheader_rows = 3;

std::optional<long> whole_number(std::string_view cell) {
  cell = text::trim(cell);
  long value = 0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (cell.empty() || ec != std::errc{} || end != cell.data() + cell.size()) return std::nullopt;
  return value;
}

bool is_units_row(const std::vector<std::string>& cells) {
  bool any_unit = false;
  for (std::size_t i = 1; i < cells.size(); ++i) {
    const std::string_view cell = text::trim(cells[i]);
    if (cell.empty()) continue;
    if (cell.front() != '[' || cell.back() != ']') return false;
    any_unit = true;
  }
  return any_unit;
}

bool looks_like_data(const std::vector<std::string>& cells) {
  return cells.size() > 2 && text::trim(cells[0]).empty() && looks_numeric(cells[2]);
}

class RheoCompassReader final : public FormatReader {
 public:
  explicit RheoCompassReader(ExportAssembler& out) : out_(out) {}

  void consume(const text::Line& line) override {
    std::vector<std::string> cells = text::split_cells(line.text, '\t');
    if (text::trim(line.text).empty()) {
      if (state_ == State::data) state_ = State::between_blocks;
      return;  // blank lines separate blocks
    }
    const std::string first = text::fold(cells[0]);
    if (const auto* label = rheocompass::find_section(first); label != nullptr) {
      note_language(label->language);
      on_section(label->section, cells, line);
      return;
    }
    switch (state_) {
      case State::expect_units:
        on_header_row(cells, line);
        return;
      case State::data:
        if (!first.empty()) {
          out_.error(
              line.number, 1,
              "unexpected line " + text::quote_cell(line.text) + " inside interval data: skipped");
        } else if (!text::all_empty(cells)) {
          out_.add_row(line.number, std::move(cells), line.terminated);
        }
        return;
      case State::expect_header:
      case State::between_blocks:
        if (text::all_empty(cells)) return;
        if (first.empty()) {
          out_.error(line.number, 1, "data row outside an interval (no column header): skipped");
        } else if (!out_.has_block()) {
          out_.document().metadata.emplace_back(std::string(text::trim(cells[0])),
                                                text::join_cells(cells, 1));
        } else {
          out_.warn(line.number, 1, "unrecognised line " + text::quote_cell(line.text));
        }
        return;
    }
  }

  void finish() override {
    if (state_ == State::expect_header || state_ == State::expect_units) {
      out_.truncated(interval_line_, 0,
                     "the file ends inside the header of interval " + std::to_string(interval_) +
                         ": it looks truncated");
    }
  }

 private:
  enum class State { between_blocks, expect_header, expect_units, data };

  void note_language(std::string_view language) {
    auto& document = out_.document();
    if (language.empty() || !document.language.empty()) return;
    document.language = std::string(language);
    if (language != "en") out_.decimal_detector().set_hint(',');
  }

  void on_section(Section section, const std::vector<std::string>& cells, const text::Line& line) {
    const std::string value = text::join_cells(cells, 1);
    switch (section) {
      case Section::project:
        out_.document().metadata.emplace_back("Project", value);
        break;
      case Section::test:
        test_ = value;
        result_.clear();
        state_ = State::between_blocks;
        break;
      case Section::result:
        result_ = value;
        state_ = State::between_blocks;
        break;
      case Section::interval_points:
        interval_ = cells.size() > 1 ? static_cast<int>(whole_number(cells[1]).value_or(0)) : 0;
        declared_.reset();
        if (cells.size() > 2) {
          if (auto n = whole_number(cells[2]); n && *n >= 0) declared_ = *n;
        }
        interval_line_ = line.number;
        state_ = State::expect_header;
        break;
      case Section::interval_data:
        on_column_header(cells, line);
        break;
      case Section::none:
        break;
    }
  }

  void on_column_header(const std::vector<std::string>& cells, const text::Line& line) {
    if (state_ != State::expect_header) {
      // A header without its "Interval and data points:" line: the columns change mid-block.
      const std::string where =
          out_.has_block()
              ? " inside block '" + out_.block(out_.current_block()).name + "' (line " +
                    std::to_string(out_.block(out_.current_block()).line) + ")"
              : "";
      out_.error(line.number, 1,
                 "a new column header" + where +
                     " without its 'Interval and data points:' line: the columns change here; "
                     "the rows below go into a new block");
      interval_line_ = line.number;
      declared_.reset();
      changed_mid_block_ = true;
    } else {
      changed_mid_block_ = false;
    }
    header_ = cells;
    header_line_ = line.number;
    sublabels_.assign(cells.size(), std::string{});
    subheader_rows_ = 0;
    state_ = State::expect_units;
  }

  void on_header_row(const std::vector<std::string>& cells, const text::Line& line) {
    if (is_units_row(cells)) {
      open_block(cells, line);
      state_ = State::data;
      return;
    }
    if (looks_like_data(cells) || ++subheader_rows_ > max_subheader_rows) {
      throw ParseError(out_.source(), line.number, 0,
                       "no units row after the column header at line " +
                           std::to_string(header_line_) +
                           " (expected '[unit]' cells); units are never assumed");
    }
    for (std::size_t i = 1; i < cells.size() && i < sublabels_.size(); ++i) {
      const std::string_view cell = text::trim(cells[i]);
      if (cell.empty()) continue;
      if (!sublabels_[i].empty()) sublabels_[i] += ' ';
      sublabels_[i] += cell;
    }
  }

  void open_block(const std::vector<std::string>& units, const text::Line& line) {
    BlockSpec spec;
    spec.test = test_;
    spec.result = result_;
    spec.interval = interval_;
    spec.line = interval_line_;
    spec.header_line = header_line_;
    spec.units_line = line.number;
    spec.declared_points = declared_;
    for (const std::string* part : {&test_, &result_}) {
      if (!part->empty()) spec.name += (spec.name.empty() ? "" : " / ") + *part;
    }
    spec.name += (spec.name.empty() ? "interval " : " / interval ") + std::to_string(interval_);
    if (changed_mid_block_)
      spec.name += " (columns changed at line " + std::to_string(header_line_) + ")";
    if (!test_.empty()) spec.metadata.emplace_back("Test", test_);
    if (!result_.empty()) spec.metadata.emplace_back("Result", result_);
    spec.columns = labelled_columns(header_, units, 1, UnitCells::in_brackets);
    for (ColumnSpec& column : spec.columns) column.sublabel = sublabels_[column.file_column - 1];
    out_.open_block(spec);
  }

  ExportAssembler& out_;
  State state_ = State::between_blocks;
  std::string test_;
  std::string result_;
  int interval_ = 0;
  std::optional<std::size_t> declared_;
  std::size_t interval_line_ = 0;
  std::vector<std::string> header_;
  std::vector<std::string> sublabels_;
  std::size_t header_line_ = 0;
  std::size_t subheader_rows_ = 0;
  bool changed_mid_block_ = false;
};

}  // namespace

std::unique_ptr<FormatReader> make_rheocompass_reader(ExportAssembler& out) {
  return std::make_unique<RheoCompassReader>(out);
}

}  // namespace meniscus::acquisition

// TA Instruments TRIOS text export: key/value header lines (Filename, Instrument name, Operator,
// rundate, Geometry name), INI-like sections ("[Geometry Parameters]" with "Gap 1000 µm"), then
// "[step]" blocks: the step name, optional key/value lines, a column-name row, a units row
// ("Pa", "1/s", "Pa.s", "°C", "µN.m") and the data, up to a blank line.
#include <optional>
#include <string>
#include <vector>

#include "formats/header_gap.hpp"
#include "formats/labelled_columns.hpp"
#include "formats/reader.hpp"
#include "meniscus/acquisition/parse_error.hpp"
#include "meniscus/acquisition/units.hpp"
#include "text/cells.hpp"

namespace meniscus::acquisition {
namespace {

bool is_units_row(const std::vector<std::string>& cells) {
  std::size_t units = 0;
  for (const auto& cell : cells) {
    const std::string_view unit = text::trim(cell);
    if (unit.empty()) continue;
    if (!parse_unit(unit)) return false;
    ++units;
  }
  return units > 0;
}

class TriosReader final : public FormatReader {
 public:
  explicit TriosReader(ExportAssembler& out) : out_(out) {}

  void consume(const text::Line& line) override {
    const std::string_view trimmed = text::trim(line.text);
    if (trimmed.empty()) {
      if (state_ == State::data) state_ = State::section;
      return;
    }
    if (!separator_) {
      separator_ = line.text.find('\t') != std::string::npos ? '\t' : ',';
      out_.document().field_separator = *separator_;
      if (*separator_ == ',') out_.decimal_detector().force('.');
    }
    if (trimmed.front() == '[' && trimmed.back() == ']') {
      on_section(trimmed, line);
      return;
    }
    std::vector<std::string> cells = text::split_cells(line.text, *separator_);
    switch (state_) {
      case State::section:
        on_key_value(cells);
        return;
      case State::step_name:
        step_name_ = std::string(trimmed);
        state_ = State::step_head;
        return;
      case State::step_head:
        on_step_head(std::move(cells), line);
        return;
      case State::data:
        out_.add_row(line.number, std::move(cells), line.terminated);
        return;
    }
  }

  void finish() override {
    if (state_ == State::step_name || state_ == State::step_head) {
      out_.truncated(
          step_line_, 0,
          "the file ends inside the header of step '" + step_name_ + "': it looks truncated");
    }
  }

 private:
  enum class State { section, step_name, step_head, data };

  void on_section(std::string_view bracketed, const text::Line& line) {
    section_ = std::string(text::trim(bracketed.substr(1, bracketed.size() - 2)));
    if (text::fold(section_) == "step") {
      state_ = State::step_name;
      step_line_ = line.number;
      step_name_.clear();
      step_metadata_.clear();
      candidate_.reset();
    } else {
      state_ = State::section;
    }
  }

  void on_key_value(const std::vector<std::string>& cells) {
    std::string key(text::trim(cells[0]));
    std::string value = text::join_cells(cells, 1);
    if (cells.size() == 1) {
      // "Gap 1000 µm" written with spaces: the key is what comes before the first digit.
      const std::size_t digit = key.find_first_of("0123456789-");
      if (digit != std::string::npos && digit > 0) {
        value = std::string(text::trim(std::string_view(key).substr(digit)));
        key = std::string(text::trim(std::string_view(key).substr(0, digit)));
      }
    }
    if (!key.empty() && key.back() == ':') key.pop_back();
    if (text::fold(key) == "gap") {
      if (auto gap = length_in_metres(value)) gap_ = gap;
    }
    const std::string full_key = section_.empty() ? key : section_ + ": " + key;
    out_.document().metadata.emplace_back(full_key, value);
  }

  void on_step_head(std::vector<std::string> cells, const text::Line& line) {
    if (candidate_ && is_units_row(cells)) {
      open_block(cells, line);
      state_ = State::data;
      return;
    }
    if (candidate_) {
      step_metadata_.emplace_back(std::string(text::trim(candidate_->cells[0])),
                                  text::join_cells(candidate_->cells, 1));
    }
    if (looks_numeric(cells[0])) {
      throw ParseError(out_.source(), line.number, 1,
                       "data in step '" + step_name_ +
                           "' before a column-name row and a units row; units are never "
                           "assumed");
    }
    candidate_ = Candidate{std::move(cells), line.number};
  }

  void open_block(const std::vector<std::string>& units, const text::Line& line) {
    BlockSpec spec;
    spec.name = step_name_.empty() ? "step" : step_name_;
    spec.interval = ++steps_;
    spec.line = step_line_;
    spec.header_line = candidate_->line;
    spec.units_line = line.number;
    spec.header_gap_m = gap_;
    spec.metadata = step_metadata_;
    spec.columns = labelled_columns(candidate_->cells, units, 0, UnitCells::as_written);
    out_.open_block(spec);
    candidate_.reset();
  }

  struct Candidate {
    std::vector<std::string> cells;
    std::size_t line;
  };

  ExportAssembler& out_;
  State state_ = State::section;
  std::optional<char> separator_;
  std::string section_;
  std::string step_name_;
  std::size_t step_line_ = 0;
  Metadata step_metadata_;
  std::optional<Candidate> candidate_;
  std::optional<double> gap_;
  int steps_ = 0;
};

}  // namespace

std::unique_ptr<FormatReader> make_trios_reader(ExportAssembler& out) {
  return std::make_unique<TriosReader>(out);
}

}  // namespace meniscus::acquisition

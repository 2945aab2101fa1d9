// Anton Paar Rheoplus/32: "Data Series Information" blocks of key/value lines (three TABs),
// "Interval:" and "Number of Data Points:", a header row starting with "Meas. Pts.", a units row,
// then data rows whose first cell is the point number. Numbers may carry thousands separators.
#include <charconv>
#include <string>
#include <vector>

#include "formats/header_gap.hpp"
#include "formats/labelled_columns.hpp"
#include "formats/reader.hpp"
#include "meniscus/acquisition/parse_error.hpp"
#include "text/cells.hpp"

namespace meniscus::acquisition {
namespace {

std::optional<long> leading_whole_number(std::string_view value) {
  value = text::trim(value);
  long number = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), number);
  if (ec != std::errc{} || end == value.data()) return std::nullopt;
  return number;
}

std::string key_of(std::string_view cell) {
  cell = text::trim(cell);
  if (cell.starts_with("- ")) cell.remove_prefix(2);
  if (cell.ends_with(':')) cell.remove_suffix(1);
  return std::string(text::trim(cell));
}

class RheoplusReader final : public FormatReader {
 public:
  explicit RheoplusReader(ExportAssembler& out) : out_(out) {}

  void consume(const text::Line& line) override {
    if (text::trim(line.text).empty()) {
      if (state_ == State::data) state_ = State::series_header;
      return;
    }
    std::vector<std::string> cells = text::split_cells(line.text, '\t');
    const std::string first = text::fold(cells[0]);
    if (first == "data series information") {
      start_series(line);
      return;
    }
    if (first == "meas. pts.") {
      header_ = cells;
      header_line_ = line.number;
      state_ = State::expect_units;
      return;
    }
    switch (state_) {
      case State::expect_units:
        if (text::all_empty(cells) || looks_numeric(cells[0])) {
          throw ParseError(out_.source(), line.number, 0,
                           "no units row after the 'Meas. Pts.' header at line " +
                               std::to_string(header_line_) + "; units are never assumed");
        }
        open_block(cells, line);
        state_ = State::data;
        return;
      case State::data:
        if (looks_numeric(cells[0]) || text::trim(cells[0]).empty()) {
          out_.add_row(line.number, std::move(cells), line.terminated);
          return;
        }
        state_ = State::series_header;
        on_key_value(cells, line);
        return;
      case State::series_header:
        on_key_value(cells, line);
        return;
    }
  }

  void finish() override {
    if (state_ == State::expect_units) {
      out_.truncated(header_line_, 0,
                     "the file ends after the 'Meas. Pts.' header: it looks truncated");
    }
  }

 private:
  enum class State { series_header, expect_units, data };

  void start_series(const text::Line& line) {
    series_line_ = line.number;
    series_name_.clear();
    series_metadata_.clear();
    interval_ = 0;
    declared_.reset();
    gap_.reset();
    state_ = State::series_header;
  }

  void on_key_value(const std::vector<std::string>& cells, const text::Line& line) {
    const std::string key = key_of(cells[0]);
    const std::string value = text::join_cells(cells, 1);
    if (key.empty()) {
      // A continuation line ("\t\t\tAngular Frequency omega = 10 rad/s").
      if (!series_metadata_.empty() && !value.empty()) {
        series_metadata_.back().second += "; " + value;
      }
      return;
    }
    const std::string folded = text::fold(key);
    if (folded == "name") series_name_ = value;
    if (folded == "interval") {
      interval_ = static_cast<int>(leading_whole_number(value).value_or(0));
      interval_line_ = line.number;
      declared_.reset();
    }
    if (folded == "number of data points") {
      if (auto n = leading_whole_number(value); n && *n >= 0) declared_ = *n;
    }
    if (folded == "measuring system") gap_ = measuring_system_gap(value);
    auto& file_metadata = out_.document().metadata;
    if ((folded == "application" || folded == "device") &&
        out_.document().metadata_value(key).empty()) {
      file_metadata.emplace_back(key, value);
    }
    series_metadata_.emplace_back(key, value);
  }

  void open_block(const std::vector<std::string>& units, const text::Line& line) {
    BlockSpec spec;
    spec.test = series_name_;
    spec.interval = interval_;
    spec.line = series_line_ != 0 ? series_line_ : header_line_;
    if (interval_line_ > spec.line) spec.line = interval_line_;
    spec.header_line = header_line_;
    spec.units_line = line.number;
    spec.declared_points = declared_;
    spec.header_gap_m = gap_;
    spec.metadata = series_metadata_;
    spec.name = (series_name_.empty() ? std::string("data series") : series_name_) +
                " / interval " + std::to_string(interval_);
    spec.columns = labelled_columns(header_, units, 0, UnitCells::in_brackets);
    out_.open_block(spec);
  }

  ExportAssembler& out_;
  State state_ = State::series_header;
  std::size_t series_line_ = 0;
  std::size_t interval_line_ = 0;
  std::string series_name_;
  Metadata series_metadata_;
  int interval_ = 0;
  std::optional<std::size_t> declared_;
  std::optional<double> gap_;
  std::vector<std::string> header_;
  std::size_t header_line_ = 0;
};

}  // namespace

std::unique_ptr<FormatReader> make_rheoplus_reader(ExportAssembler& out) {
  return std::make_unique<RheoplusReader>(out);
}

}  // namespace meniscus::acquisition

// Malvern Kinexus rSpace: one header row, each label with its unit in parentheses
// ("Torque(N m)"), ';' or ',' between cells and the locale's decimal separator. Steps are told
// apart by the Action Name column, and by "Time (action)" starting again.
#include <map>
#include <string>
#include <vector>

#include "formats/reader.hpp"
#include "meniscus/acquisition/parse_error.hpp"
#include "text/cells.hpp"

namespace meniscus::acquisition {
namespace {

bool names_action(const std::string& cell) {
  return text::fold(cell) == "action name";
}

// A header row: it has an Action Name cell, or several "Label(unit)" cells with known units.
bool is_header_row(const std::vector<std::string>& cells) {
  std::size_t with_unit = 0;
  for (const auto& cell : cells) {
    if (names_action(cell)) return true;
    const text::LabelAndUnit split = text::split_label_unit(cell);
    if (!split.unit.empty() && !looks_numeric(cell)) ++with_unit;
  }
  return with_unit >= 2 && with_unit * 2 >= cells.size();
}

class RSpaceReader final : public FormatReader {
 public:
  explicit RSpaceReader(ExportAssembler& out) : out_(out) {}

  void consume(const text::Line& line) override {
    if (text::trim(line.text).empty()) return;
    if (!have_header_) {
      const char separator = text::guess_separator(line.text);
      std::vector<std::string> cells = text::split_cells(line.text, separator);
      if (is_header_row(cells)) {
        take_header(std::move(cells), separator, line);
      } else if (line.number > detection_lines) {
        throw ParseError(out_.source(), line.number, 0,
                         "no rSpace header row in the first " + std::to_string(detection_lines) +
                             " lines (labels with units in parentheses, such as "
                             "'Action Name;Time (action)(s);Torque(N m)')");
      } else {
        out_.document().metadata.emplace_back(
            std::string(text::trim(cells[0])),
            cells.size() > 1 ? std::string(text::trim(cells[1])) : std::string{});
      }
      return;
    }
    std::vector<std::string> cells = text::split_cells(line.text, separator_);
    if (is_header_row(cells)) {
      if (cells == header_) {
        out_.warn(line.number, 1, "the column header is repeated here: ignored");
        return;
      }
      out_.error(line.number, 1,
                 "the columns change here (header at line " + std::to_string(header_line_) +
                     " replaced): the rows below go into a new block");
      take_header(std::move(cells), separator_, line);
      return;
    }
    on_data(std::move(cells), line);
  }

  void finish() override {
    if (!have_header_) {
      throw ParseError(out_.source(), 0, 0,
                       "no rSpace header row (labels with units in parentheses, such as "
                       "'Action Name;Time (action)(s);Torque(N m)')");
    }
  }

 private:
  void take_header(std::vector<std::string> cells, char separator, const text::Line& line) {
    header_ = std::move(cells);
    header_line_ = line.number;
    separator_ = separator;
    have_header_ = true;
    block_open_ = false;
    auto& document = out_.document();
    document.field_separator = separator;
    // With ',' between cells the decimal separator can only be the point.
    if (separator == ',') {
      out_.decimal_detector().force('.');
    } else if (separator == ';') {
      out_.decimal_detector().set_hint(',');
    }
    columns_.clear();
    action_cell_.reset();
    step_time_cell_.reset();
    for (std::size_t i = 0; i < header_.size(); ++i) {
      const text::LabelAndUnit split = text::split_label_unit(header_[i]);
      if (split.label.empty()) continue;
      ColumnSpec column;
      column.label = split.label;
      column.unit = split.unit;
      column.file_column = i + 1;
      const Channel channel = channel_from_label(split.label);
      if (channel == Channel::action_name) action_cell_ = i;
      if (channel == Channel::step_time) step_time_cell_ = i;
      columns_.push_back(std::move(column));
    }
  }

  void on_data(std::vector<std::string> cells, const text::Line& line) {
    const std::string action = action_cell_ && *action_cell_ < cells.size()
                                   ? std::string(text::trim(cells[*action_cell_]))
                                   : std::string{};
    std::optional<double> step_time;
    if (step_time_cell_ && *step_time_cell_ < cells.size()) {
      // Only to see the action's clock restart; the assembler does the real conversion.
      const char decimal =
          out_.decimal_detector().decision(false).value_or(separator_ == ';' ? ',' : '.');
      const ParsedNumber parsed = parse_number(cells[*step_time_cell_], decimal);
      if (parsed.kind == NumberParse::value) step_time = parsed.value;
    }
    const bool restarted = step_time && last_step_time_ && *step_time < *last_step_time_;
    if (!block_open_ || action != action_ || restarted) open_block(action, line);
    if (step_time) last_step_time_ = step_time;
    out_.add_row(line.number, std::move(cells), line.terminated);
  }

  void open_block(const std::string& action, const text::Line& line) {
    const std::string base = action.empty() ? std::string("step") : action;
    const int seen = ++times_seen_[base];
    BlockSpec spec;
    spec.name = seen > 1 ? base + " (" + std::to_string(seen) + ")" : base;
    spec.interval = ++blocks_opened_;
    spec.line = line.number;
    spec.header_line = header_line_;
    spec.columns = columns_;
    if (!action.empty()) spec.metadata.emplace_back("Action Name", action);
    out_.open_block(spec);
    block_open_ = true;
    action_ = action;
    last_step_time_.reset();
  }

  ExportAssembler& out_;
  bool have_header_ = false;
  bool block_open_ = false;
  char separator_ = ';';
  std::vector<std::string> header_;
  std::size_t header_line_ = 0;
  std::vector<ColumnSpec> columns_;
  std::optional<std::size_t> action_cell_;
  std::optional<std::size_t> step_time_cell_;
  std::string action_;
  std::optional<double> last_step_time_;
  std::map<std::string, int> times_seen_;
  int blocks_opened_ = 0;
};

}  // namespace

std::unique_ptr<FormatReader> make_rspace_reader(ExportAssembler& out) {
  return std::make_unique<RSpaceReader>(out);
}

}  // namespace meniscus::acquisition

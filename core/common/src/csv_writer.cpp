#include "meniscus/common/csv_writer.hpp"

namespace meniscus {

std::string csv_cell(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

void CsvWriter::separate() {
  if (record_started_) out_ << ',';
  record_started_ = true;
}

CsvWriter& CsvWriter::cell(std::string_view text) {
  separate();
  out_ << csv_cell(text);
  return *this;
}

CsvWriter& CsvWriter::cell(double value) {
  separate();
  out_ << value;
  return *this;
}

void CsvWriter::end_record() {
  out_ << '\n';
  record_started_ = false;
}

void CsvWriter::record(std::span<const std::string> cells) {
  for (const std::string& text : cells) cell(text);
  end_record();
}

void CsvWriter::record(std::initializer_list<std::string_view> cells) {
  for (std::string_view text : cells) cell(text);
  end_record();
}

}  // namespace meniscus

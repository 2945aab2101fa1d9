#include "test_support.hpp"

#include <iconv.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace acquisition_test {
namespace {

std::string convert(std::string_view input, const char* to, const char* from) {
  iconv_t cd = iconv_open(to, from);
  if (cd == reinterpret_cast<iconv_t>(-1)) throw std::runtime_error("iconv_open");
  std::string out(input.size() * 4 + 16, '\0');
  char* in = const_cast<char*>(input.data());
  std::size_t in_left = input.size();
  char* o = out.data();
  std::size_t out_left = out.size();
  const std::size_t rc = iconv(cd, &in, &in_left, &o, &out_left);
  iconv_close(cd);
  if (rc == static_cast<std::size_t>(-1)) throw std::runtime_error("iconv failed");
  out.resize(out.size() - out_left);
  return out;
}

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.starts_with(prefix);
}

}  // namespace

std::string data_path(const std::string& name) {
  return std::string(ACQUISITION_TEST_DATA_DIR) + "/" + name;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string read_data(const std::string& name) {
  return read_bytes(data_path(name));
}

std::string utf16le_to_utf8(std::string_view bytes) {
  if (starts_with(bytes, "\xFF\xFE")) bytes.remove_prefix(2);
  return convert(bytes, "UTF-8", "UTF-16LE");
}

std::string utf8_to_utf16le(std::string_view text) {
  return "\xFF\xFE" + convert(text, "UTF-16LE", "UTF-8");
}

std::vector<std::string> lines_of(std::string_view text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string line(text.substr(start, end - start));
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

std::vector<std::string> split(std::string_view line, char separator) {
  std::vector<std::string> cells(1);
  for (char c : line) {
    if (c == separator) {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

std::string join(const std::vector<std::string>& cells, char separator) {
  std::string out;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) out += separator;
    out += cells[i];
  }
  return out;
}

std::string replace_all(std::string text, std::string_view from, std::string_view to) {
  // Built anew rather than with string::replace, which GCC 12 warns about (falsely).
  std::string out;
  std::size_t start = 0;
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, start)) {
    out.append(text, start, at - start);
    out.append(to);
    start = at + from.size();
  }
  out.append(text, start);
  return out;
}

namespace {

std::string strip_brackets(const std::string& unit) {
  if (unit.size() >= 2 && unit.front() == '[' && unit.back() == ']') {
    return unit.substr(1, unit.size() - 2);
  }
  return unit;
}

// Labels and units of the non-empty header cells from `first` on.
void take_columns(ScannedBlock& block, const std::vector<std::string>& header,
                  const std::vector<std::string>& units, std::size_t first) {
  for (std::size_t i = first; i < header.size(); ++i) {
    if (header[i].empty()) continue;
    block.labels.push_back(header[i]);
    block.units.push_back(i < units.size() ? strip_brackets(units[i]) : std::string{});
  }
}

bool starts_with_digit(const std::string& s) {
  return !s.empty() && s[0] >= '0' && s[0] <= '9';
}

}  // namespace

std::vector<ScannedBlock> scan_rheocompass(const std::string& utf8) {
  const std::vector<std::string> lines = lines_of(utf8);
  std::vector<ScannedBlock> blocks;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (!starts_with(lines[i], "Interval and data points:")) continue;
    ScannedBlock block;
    block.start_line = i + 1;
    const auto header = split(lines[i + 1], '\t');
    const auto units = split(lines[i + 3], '\t');  // header, sub-header, units
    take_columns(block, header, units, 1);
    for (std::size_t k = i + 4; k < lines.size() && !lines[k].empty(); ++k) {
      const auto cells = split(lines[k], '\t');
      if (cells.size() > 1 && cells[0].empty() && starts_with_digit(cells[1])) ++block.data_rows;
    }
    blocks.push_back(block);
  }
  return blocks;
}

std::vector<ScannedBlock> scan_rheoplus(const std::string& utf8) {
  const std::vector<std::string> lines = lines_of(utf8);
  std::vector<ScannedBlock> blocks;
  std::size_t interval_line = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (starts_with(lines[i], "Interval:")) interval_line = i + 1;
    if (!starts_with(lines[i], "Meas. Pts.")) continue;
    ScannedBlock block;
    block.start_line = interval_line;
    take_columns(block, split(lines[i], '\t'), split(lines[i + 1], '\t'), 0);
    for (std::size_t k = i + 2; k < lines.size() && starts_with_digit(lines[k]); ++k) {
      ++block.data_rows;
    }
    blocks.push_back(block);
  }
  return blocks;
}

AnnularLog read_annular_log() {
  const std::vector<std::string> lines =
      lines_of(utf16le_to_utf8(read_data("annular-ps500-eps0.03.csv")));
  AnnularLog log;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto cells = split(lines[i], '\t');
    if (cells[0] == "Project:") log.project = cells[1];
    if (cells[0] == "Test:") log.test = cells[1];
    if (cells[0] == "Result:") log.result = cells[1];
    if (cells[0] != "Interval data:") continue;
    log.header = cells;
    log.units = split(lines[i + 2], '\t');
    AnnularInterval interval;
    for (std::size_t k = i + 3; k < lines.size() && !lines[k].empty(); ++k) {
      interval.rows.push_back(split(lines[k], '\t'));
    }
    log.intervals.push_back(interval);
  }
  return log;
}

std::string write_rheocompass(const AnnularLog& log, const RheoCompassLanguage& language) {
  const std::string crlf = "\r\n";
  std::string out = language.project + "\t" + log.project + crlf + crlf;
  out += language.test + "\t" + log.test + crlf + crlf;
  out += language.result + "\t" + log.result + crlf + crlf;
  for (std::size_t k = 0; k < log.intervals.size(); ++k) {
    const auto& rows = log.intervals[k].rows;
    out += language.interval_points + "\t" + std::to_string(k + 1) + "\t" +
           std::to_string(rows.size()) + crlf;
    std::vector<std::string> header = log.header;
    header[0] = language.interval_data;
    for (std::size_t c = 0; c < language.columns.size(); ++c) header[c + 1] = language.columns[c];
    out += join(header, '\t') + crlf;
    out += std::string(header.size() - 1, '\t') + crlf;
    out += join(log.units, '\t') + crlf;
    for (auto cells : rows) {
      cells[1] = replace_all(cells[1], "(invalid)", language.invalid);
      for (std::size_t c = 2; c < cells.size(); ++c) {
        if (language.decimal == ',') cells[c] = replace_all(cells[c], ".", ",");
      }
      out += join(cells, '\t') + crlf;
    }
    out += crlf;
  }
  return out;
}

namespace {

// The section labels in the order project, test, result, interval points, interval data; the
// numbers with a decimal comma.
RheoCompassLanguage translated(const std::array<std::string, 5>& sections,
                               std::vector<std::string> columns, std::string invalid) {
  return {sections[0], sections[1],        sections[2],        sections[3],
          sections[4], std::move(columns), std::move(invalid), ','};
}

}  // namespace

RheoCompassLanguage french_rheocompass() {
  return translated(
      {"Projet:", "Test:", "Résultat:", "Intervalle et points de données:", "Interval données:"},
      {"N° de point", "Temps", "Couple", "Force Normale", "Entrefer", "Vitesse de rotation",
       "Angle de déflexion", "Etat"},
      "(invalide)");
}

RheoCompassLanguage german_rheocompass() {
  return translated(
      {"Projekt:", "Test:", "Ergebnis:", "Intervall und Datenpunkte:", "Intervalldaten:"},
      {"Messpunkt", "Zeit", "Drehmoment", "Normalkraft", "Spalt", "Drehzahl", "Auslenkwinkel",
       "Status"},
      "(ungültig)");
}

RheoCompassLanguage portuguese_rheocompass() {
  return translated(
      {"Projeto:", "Teste:", "Resultado:", "Intervalo e ponto de dados:", "Dados do intervalo:"},
      {"Nº do ponto", "Tempo", "Torque", "Força Normal", "Folga", "Velocidade de rotação",
       "Ângulo de deflexão", "Estado"},
      "(invalid)");  // not translated
}

std::string scaled(const std::string& cell, double factor, char decimal) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", std::stod(cell) * factor);
  std::string out = text;
  if (decimal == ',') out = replace_all(out, ".", ",");
  return out;
}

AnnularLog with_torque_in_micro_newton_metres(AnnularLog log) {
  log.units[cell::torque] = "[\xC2\xB5N\xC2\xB7m]";
  for (auto& interval : log.intervals) {
    for (auto& cells : interval.rows) cells[cell::torque] = scaled(cells[cell::torque], 1e3);
  }
  return log;
}

std::string write_rspace(const AnnularLog& log, char separator, char decimal,
                         bool same_action_names) {
  const auto number = [&](const std::string& value) {
    return decimal == ',' ? replace_all(value, ".", ",") : value;
  };
  std::string out;
  const std::vector<std::string> header = {
      "Action Name", "Time (sequence)(s)", "Time (action)(s)",      "Gap(mm)",
      "Torque(N m)", "Normal force(N)",    "Rotational speed(rpm)", "Angular displacement(rad)"};
  out += join(header, separator) + "\r\n";
  for (std::size_t k = 0; k < log.intervals.size(); ++k) {
    const auto& rows = log.intervals[k].rows;
    const double start = std::stod(rows.front()[cell::time]);
    for (const auto& cells : rows) {
      const std::string action =
          same_action_names ? "Shear rate table" : "Step " + std::to_string(k + 1);
      std::vector<std::string> row = {
          action,
          number(cells[cell::time]),
          scaled(std::to_string(std::stod(cells[cell::time]) - start), 1.0, decimal),
          number(cells[cell::gap]),
          scaled(cells[cell::torque], 1e-3, decimal),
          number(cells[cell::force]),
          number(cells[cell::speed]),
          number(cells[cell::angle])};
      out += join(row, separator) + "\r\n";
    }
  }
  return out;
}

}  // namespace acquisition_test

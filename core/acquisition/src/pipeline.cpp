#include "pipeline.hpp"

#include <spdlog/spdlog.h>

#include "meniscus/acquisition/parse_error.hpp"

namespace meniscus::acquisition {
namespace {

// Length of the UTF-8 sequence starting at `text[i]`, or 0 when it is not valid UTF-8.
std::size_t utf8_sequence(std::string_view text, std::size_t i) {
  const auto c = static_cast<unsigned char>(text[i]);
  if (c < 0x80) return 1;
  std::size_t length = 0;
  unsigned min = 0;
  if ((c & 0xE0) == 0xC0) {
    length = 2;
    min = 0x80;
  } else if ((c & 0xF0) == 0xE0) {
    length = 3;
    min = 0x800;
  } else if ((c & 0xF8) == 0xF0) {
    length = 4;
    min = 0x10000;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  unsigned code = c & (0x3F >> (length - 1));
  for (std::size_t k = 1; k < length; ++k) {
    const auto next = static_cast<unsigned char>(text[i + k]);
    if ((next & 0xC0) != 0x80) return 0;
    code = (code << 6) | (next & 0x3F);
  }
  if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  return length;
}

bool valid_utf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8_sequence(text, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

}  // namespace

Pipeline::Pipeline(std::string source, ParseOptions options, bool retain_points)
    : options_(std::move(options)),
      decoder_(source),
      assembler_(source, retain_points, options_.accept_truncated) {
  if (options_.format != Format::auto_detect) start_reader(options_.format);
}

void Pipeline::start_reader(Format format) {
  reader_ = make_reader(format, assembler_, options_);
  spdlog::debug("{}: reading as {}", assembler_.source(), to_string(format));
  std::vector<text::Line> held;
  held.swap(held_);
  for (text::Line& line : held) reader_->consume(line);
}

void Pipeline::feed(std::string_view bytes) {
  // Slices keep the working set small: a whole file in one call is then as fast as a follower's
  // small chunks, and gives the same result.
  constexpr std::size_t slice_bytes = 64 * 1024;
  for (std::size_t at = 0; at < bytes.size(); at += slice_bytes) {
    feed_slice(bytes.substr(at, slice_bytes));
  }
}

void Pipeline::feed_slice(std::string_view bytes) {
  const std::string text = decoder_.feed(bytes, splitter_.next_line_number());
  if (assembler_.document().encoding == Encoding::unknown && decoder_.decided()) {
    assembler_.document().encoding = decoder_.encoding();
  }
  std::vector<text::Line> lines;
  splitter_.append(text, lines);
  take_lines(lines);
  if (splitter_.partial_size() > max_line_bytes) {
    throw ParseError(assembler_.source(), splitter_.next_line_number(), 0,
                     "a line longer than 1 MiB: not a text export");
  }
}

void Pipeline::finish() {
  if (finished_) return;
  finished_ = true;
  std::size_t dangling = 0;
  const std::string text = decoder_.finish(splitter_.next_line_number(), dangling);
  if (assembler_.document().encoding == Encoding::unknown) {
    assembler_.document().encoding = decoder_.encoding();
  }
  std::vector<text::Line> lines;
  splitter_.append(text, lines);
  splitter_.finish(lines);
  ends_mid_line_ = !lines.empty() && !lines.back().terminated;
  if (dangling > 0) {
    assembler_.truncated(splitter_.next_line_number() - 1, 0,
                         "the file ends inside a character (" + std::to_string(dangling) +
                             " byte(s) of an incomplete UTF-16 code unit): it looks truncated");
  }
  take_lines(lines);
  if (!reader_) no_format_found();
  reader_->finish();
  assembler_.finish();
  const Export& document = assembler_.document();
  if (document.blocks.empty()) {
    throw ParseError(assembler_.source(), 0, 0,
                     "no data blocks found (read as " + std::string(to_string(document.format)) +
                         "): the file holds no column header with units" +
                         (ends_mid_line_ ? "; it ends in the middle of a line, truncated?" : ""));
  }
  if (document.skipped_rows() > 0) {
    spdlog::warn("{}: {} bad row(s) skipped, see the parse issues", document.source,
                 document.skipped_rows());
  }
  spdlog::debug("{}: {} as {}, {} block(s), {} point(s), {} issue(s)", document.source,
                to_string(document.format), to_string(document.encoding), document.blocks.size(),
                document.point_count(), document.issues.size());
}

void Pipeline::take_lines(std::vector<text::Line>& lines) {
  for (text::Line& line : lines) {
    check_text(line);
    handle(std::move(line));
  }
}

void Pipeline::check_text(text::Line& line) {
  const std::string& source = assembler_.source();
  if (line.text.size() > max_line_bytes) {
    throw ParseError(source, line.number, 0, "a line longer than 1 MiB: not a text export");
  }
  if (decoder_.passes_bytes_through() && !valid_utf8(line.text)) {
    // Not UTF-8: an older export in the Windows code page (µ as 0xB5, · as 0xB7).
    text::Iconv cp1252("UTF-8", "WINDOWS-1252");
    text::Iconv::Result converted = cp1252.convert(line.text);
    if (converted.invalid || converted.consumed != line.text.size()) {
      throw ParseError(source, line.number, converted.consumed + 1,
                       "bytes that are neither UTF-8 nor Windows-1252 text: not a text export");
    }
    line.text = std::move(converted.output);
    assembler_.document().encoding = Encoding::windows1252;
  }
  for (std::size_t i = 0; i < line.text.size(); ++i) {
    const auto c = static_cast<unsigned char>(line.text[i]);
    const bool control = (c < 0x20 && c != '\t' && c != '\r') || c == 0x7F;
    const bool dos_end_of_file = c == 0x1A && i + 1 == line.text.size();
    if (control && !dos_end_of_file) {
      throw ParseError(source, line.number, i + 1,
                       std::string(c == 0 ? "a NUL byte" : "a control byte") +
                           ": binary data, not a text export");
    }
  }
  if (!line.text.empty() && static_cast<unsigned char>(line.text.back()) == 0x1A) {
    line.text.pop_back();
  }
}

void Pipeline::handle(text::Line line) {
  if (reader_) {
    reader_->consume(line);
    return;
  }
  const std::optional<Format> signature = format_signature(line.text);
  held_.push_back(std::move(line));
  if (signature) {
    start_reader(*signature);
  } else if (held_.size() >= detection_lines) {
    no_format_found();
  }
}

void Pipeline::no_format_found() {
  if (options_.mapping) {
    start_reader(Format::generic_csv);
    return;
  }
  const bool empty = held_.empty();
  throw ParseError(assembler_.source(), 0, 0,
                   empty ? "the file is empty"
                         : "not a recognised rheometer export: no RheoCompass, Rheoplus, rSpace "
                           "or TRIOS header in the first " +
                               std::to_string(detection_lines) +
                               " lines; name the format or give a column mapping");
}

}  // namespace meniscus::acquisition

#pragma once
// Bytes -> decoded text -> checked lines -> format reader -> assembler. parse_export runs it once
// over the whole input; the follower runs it chunk by chunk. Both go through the same steps in
// the same order, which is why they produce the same points.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "assembler.hpp"
#include "formats/reader.hpp"
#include "meniscus/acquisition/parse.hpp"
#include "text/byte_decoder.hpp"
#include "text/line_splitter.hpp"

namespace meniscus::acquisition {

class Pipeline {
 public:
  // Lines longer than this are not text exports.
  static constexpr std::size_t max_line_bytes = std::size_t{1} << 20;

  Pipeline(std::string source, ParseOptions options, bool retain_points);

  void feed(std::string_view bytes);
  void finish();

  ExportAssembler& assembler() { return assembler_; }
  const Export& document() { return assembler_.document(); }

 private:
  void feed_slice(std::string_view bytes);
  void take_lines(std::vector<text::Line>& lines);
  void check_text(text::Line& line);
  void handle(text::Line line);
  void start_reader(Format format);
  void no_format_found();

  ParseOptions options_;
  text::ByteDecoder decoder_;
  text::LineSplitter splitter_;
  ExportAssembler assembler_;
  std::unique_ptr<FormatReader> reader_;
  std::vector<text::Line> held_;  // lines read before the format is known
  bool finished_ = false;
  bool ends_mid_line_ = false;
};

}  // namespace meniscus::acquisition

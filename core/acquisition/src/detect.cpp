#include <algorithm>

#include "formats/reader.hpp"
#include "meniscus/acquisition/parse.hpp"
#include "text/byte_decoder.hpp"
#include "text/line_splitter.hpp"

namespace meniscus::acquisition {

Format detect_format(std::string_view bytes) {
  // The signature lines sit at the top: decoding a bounded prefix is enough.
  constexpr std::size_t prefix_bytes = 256 * 1024;
  try {
    text::ByteDecoder decoder("<detect>");
    std::string decoded = decoder.feed(bytes.substr(0, std::min(bytes.size(), prefix_bytes)), 1);
    std::size_t dangling = 0;
    decoded += decoder.finish(1, dangling);
    std::vector<text::Line> lines;
    text::LineSplitter splitter;
    splitter.append(decoded, lines);
    splitter.finish(lines);
    for (std::size_t i = 0; i < lines.size() && i < detection_lines; ++i) {
      if (const auto format = format_signature(lines[i].text)) return *format;
    }
  } catch (const std::exception&) {
    // Undecodable bytes: no format.
  }
  return Format::auto_detect;
}

}  // namespace meniscus::acquisition

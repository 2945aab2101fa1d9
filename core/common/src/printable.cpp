#include "meniscus/common/printable.hpp"

#include <cstdint>

namespace meniscus {

namespace {

// Length of the well-formed UTF-8 sequence starting TEXT (RFC 3629: no overlong forms, no
// surrogates, nothing above U+10FFFF), or 0 when it is not one.
std::size_t utf8_sequence_length(std::string_view text) {
  const auto byte = [&](std::size_t i) { return static_cast<std::uint8_t>(text[i]); };
  const std::uint8_t lead = byte(0);
  std::size_t length = 0;
  std::uint8_t low = 0x80, high = 0xBF;  // the range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;
    if (lead == 0xED) high = 0x9F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;
    if (lead == 0xF4) high = 0x8F;
  } else {
    return 0;
  }
  if (text.size() < length || byte(1) < low || byte(1) > high) return 0;
  for (std::size_t i = 2; i < length; ++i)
    if (byte(i) < 0x80 || byte(i) > 0xBF) return 0;
  return length;
}

}  // namespace

std::string printable(std::string_view text, bool keep_newlines) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  while (!text.empty()) {
    const auto c = static_cast<std::uint8_t>(text.front());
    std::size_t take = 1;
    if (c >= 0x80) take = utf8_sequence_length(text);
    if ((c >= 0x20 && c < 0x7F) || take > 1 || (keep_newlines && c == '\n')) {
      out.append(text.substr(0, take));
    } else {
      out += {'\\', 'x', kHex[c >> 4], kHex[c & 0xF]};
      take = 1;
    }
    text.remove_prefix(take);
  }
  return out;
}

}  // namespace meniscus

#include "text/byte_decoder.hpp"

#include <iconv.h>

#include <algorithm>
#include <cerrno>
#include <stdexcept>

#include "meniscus/acquisition/parse_error.hpp"

namespace meniscus::acquisition::text {

Iconv::Iconv(const char* to, const char* from) : handle_(nullptr) {
  iconv_t cd = iconv_open(to, from);
  if (cd == reinterpret_cast<iconv_t>(-1)) {
    throw std::runtime_error(std::string("iconv cannot convert ") + from + " to " + to);
  }
  handle_ = cd;
}

Iconv::~Iconv() {
  if (handle_ != nullptr) iconv_close(static_cast<iconv_t>(handle_));
}

void Iconv::reset() {
  iconv(static_cast<iconv_t>(handle_), nullptr, nullptr, nullptr, nullptr);
}

Iconv::Result Iconv::convert(std::string_view input) {
  Result result;
  // UTF-16 -> UTF-8 at most doubles the size; Windows-1252 -> UTF-8 at most triples it.
  std::string buffer(input.size() * 3 + 16, '\0');
  char* in = const_cast<char*>(input.data());  // iconv's signature; it does not write the input
  std::size_t in_left = input.size();
  std::size_t produced = 0;
  while (in_left > 0) {
    char* out = buffer.data() + produced;
    std::size_t out_left = buffer.size() - produced;
    const std::size_t rc = iconv(static_cast<iconv_t>(handle_), &in, &in_left, &out, &out_left);
    produced = buffer.size() - out_left;
    if (rc != static_cast<std::size_t>(-1)) break;
    if (errno == E2BIG) {
      buffer.resize(buffer.size() * 2);
      continue;
    }
    if (errno == EILSEQ) result.invalid = true;
    break;  // EINVAL: an incomplete character at the end, kept for the next call
  }
  buffer.resize(produced);
  result.output = std::move(buffer);
  result.consumed = input.size() - in_left;
  return result;
}

ByteDecoder::ByteDecoder(std::string source) : source_(std::move(source)) {}

void ByteDecoder::decide(bool final) {
  const std::string_view head(pending_);
  const auto is_prefix_of = [&](std::string_view bom) {
    return head.size() < bom.size() && bom.starts_with(head);
  };
  if (head.starts_with("\xFF\xFE")) {
    encoding_ = Encoding::utf16le;
    pending_.erase(0, 2);
    pending_offset_ += 2;
  } else if (head.starts_with("\xFE\xFF")) {
    encoding_ = Encoding::utf16be;
    pending_.erase(0, 2);
    pending_offset_ += 2;
  } else if (head.starts_with("\xEF\xBB\xBF")) {
    encoding_ = Encoding::utf8_bom;
    pending_.erase(0, 3);
    pending_offset_ += 3;
  } else if (!final && (is_prefix_of("\xFF\xFE") || is_prefix_of("\xFE\xFF") ||
                        is_prefix_of("\xEF\xBB\xBF"))) {
    return;  // could still become a BOM
  } else if (!final && head.size() < sniff_bytes) {
    return;  // not enough bytes to tell UTF-16 without a BOM from 8-bit text
  } else {
    // UTF-16 without a BOM: exports start with ASCII labels, so the first two code units each
    // have one NUL byte. Four bytes decide, so a follower decides as early as a whole parse.
    const auto zero = [&](std::size_t i) { return i < head.size() && head[i] == '\0'; };
    const bool enough = head.size() >= sniff_bytes;
    if (enough && zero(1) && zero(3) && !zero(0) && !zero(2)) {
      encoding_ = Encoding::utf16le;
    } else if (enough && zero(0) && zero(2) && !zero(1) && !zero(3)) {
      encoding_ = Encoding::utf16be;
    } else {
      encoding_ = Encoding::utf8;
    }
  }
  if (encoding_ == Encoding::utf16le) utf16_name_ = "UTF-16LE";
  if (encoding_ == Encoding::utf16be) utf16_name_ = "UTF-16BE";
}

std::string ByteDecoder::convert_pending(std::size_t next_line) {
  if (passes_bytes_through()) {
    std::string out = std::move(pending_);
    pending_offset_ += out.size();
    pending_.clear();
    return out;
  }
  // A fresh converter per call keeps no hidden state between chunks: what is not consumed stays
  // in pending_, so the result does not depend on how the bytes were chunked.
  Iconv converter("UTF-8", utf16_name_.c_str());
  Iconv::Result result = converter.convert(pending_);
  if (result.invalid) {
    throw ParseError(source_, next_line, 0,
                     "invalid " + utf16_name_ + " data at byte offset " +
                         std::to_string(pending_offset_ + result.consumed) +
                         ": not a text export, or a damaged file");
  }
  pending_.erase(0, result.consumed);
  pending_offset_ += result.consumed;
  return std::move(result.output);
}

std::string ByteDecoder::feed(std::string_view bytes, std::size_t next_line) {
  pending_.append(bytes);
  if (!decided()) decide(false);
  if (!decided()) return {};
  return convert_pending(next_line);
}

std::string ByteDecoder::finish(std::size_t next_line, std::size_t& dangling_bytes) {
  if (!decided()) decide(true);
  std::string out = convert_pending(next_line);
  dangling_bytes = pending_.size();
  pending_.clear();
  return out;
}

}  // namespace meniscus::acquisition::text

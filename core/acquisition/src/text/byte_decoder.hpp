#pragma once
// Turns the bytes of an export into UTF-8, incrementally: the encoding is decided from the first
// bytes (BOM, or the NUL pattern of UTF-16 without one), UTF-16 is converted with glibc's iconv,
// and an incomplete code unit at the end of a chunk is held until more bytes arrive.
// UTF-8 (and Windows-1252) bytes pass through: LineText checks and converts them per line.
#include <cstddef>
#include <string>
#include <string_view>

#include "meniscus/acquisition/model.hpp"

namespace meniscus::acquisition::text {

class Iconv {
 public:
  Iconv(const char* to, const char* from);
  ~Iconv();
  Iconv(const Iconv&) = delete;
  Iconv& operator=(const Iconv&) = delete;

  struct Result {
    std::string output;
    std::size_t consumed = 0;  // input bytes converted
    bool invalid = false;      // stopped at an invalid sequence (at input offset `consumed`)
  };
  // Converts as much of `input` as forms complete characters.
  Result convert(std::string_view input);
  void reset();

 private:
  void* handle_;
};

class ByteDecoder {
 public:
  // Bytes the encoding decision looks at (or all of them when the input is shorter).
  static constexpr std::size_t sniff_bytes = 4;

  explicit ByteDecoder(std::string source);

  // Returns the UTF-8 text completed by these bytes. `next_line` is used in error messages.
  std::string feed(std::string_view bytes, std::size_t next_line);
  // End of input: decides with what there is and returns the rest. Leftover bytes that do not
  // form a character are reported through `dangling_bytes`.
  std::string finish(std::size_t next_line, std::size_t& dangling_bytes);

  Encoding encoding() const { return encoding_; }
  bool decided() const { return encoding_ != Encoding::unknown; }
  bool passes_bytes_through() const {
    return encoding_ == Encoding::utf8 || encoding_ == Encoding::utf8_bom;
  }

 private:
  void decide(bool final);
  std::string convert_pending(std::size_t next_line);

  std::string source_;
  Encoding encoding_ = Encoding::unknown;
  std::string pending_;
  std::size_t pending_offset_ = 0;  // file offset of pending_[0]
  std::string utf16_name_;
};

}  // namespace meniscus::acquisition::text

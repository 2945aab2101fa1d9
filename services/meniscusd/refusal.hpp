#pragma once
// A request the daemon refuses, whichever part serves it: carries the Error's code, message and
// field, and becomes the Error reply in RequestHandler::handle. The checks every part applies to
// names and identifiers given by clients live here too.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "meniscus/v1/bus.pb.h"

namespace meniscus::daemon {

class Refusal : public std::runtime_error {
 public:
  Refusal(v1::Error::Code code, const std::string& message, std::string field = {})
      : std::runtime_error(message), code_(code), field_(std::move(field)) {}
  v1::Error::Code code() const { return code_; }
  const std::string& field() const { return field_; }

 private:
  v1::Error::Code code_;
  std::string field_;
};

inline constexpr std::size_t kMaxNameLength = 200;

// Refuses (INVALID_ARGUMENT, naming `field`) a text longer than max_length or holding a control
// character.
void check_text(std::string_view text, std::size_t max_length, const std::string& field);

// Refuses (NOT_FOUND "no KIND ID", naming `field`) an id that no SQLite row can have: over 2^63-1.
void check_row_id(std::uint64_t id, const std::string& kind, const std::string& field);

}  // namespace meniscus::daemon

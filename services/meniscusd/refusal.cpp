#include "refusal.hpp"

#include <limits>

namespace meniscus::daemon {

void check_text(std::string_view text, std::size_t max_length, const std::string& field) {
  if (text.size() > max_length) {
    throw Refusal(v1::Error::INVALID_ARGUMENT,
                  field + " is longer than " + std::to_string(max_length) + " characters", field);
  }
  for (const unsigned char c : text) {
    if (c < 0x20 || c == 0x7f) {
      throw Refusal(v1::Error::INVALID_ARGUMENT, field + " holds a control character", field);
    }
  }
}

void check_row_id(std::uint64_t id, const std::string& kind, const std::string& field) {
  if (id > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
    throw Refusal(v1::Error::NOT_FOUND, "no " + kind + " " + std::to_string(id), field);
  }
}

}  // namespace meniscus::daemon

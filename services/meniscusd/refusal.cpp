#include "refusal.hpp"

namespace meniscus::daemon {

void check_text(std::string_view text, std::size_t max_length, const std::string& field) {
  if (text.size() > max_length) {
    throw Refusal(v1::Error::INVALID_ARGUMENT,
                  field + " is longer than " + std::to_string(max_length) + " characters", field);
  }
  for (const unsigned char c : text) {
    if (c < 0x20) {
      throw Refusal(v1::Error::INVALID_ARGUMENT, field + " holds a control character", field);
    }
  }
}

}  // namespace meniscus::daemon

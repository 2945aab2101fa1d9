#pragma once
// Errors thrown at library boundaries. Each carries enough context for a user-facing message.
#include <stdexcept>
#include <string>
#include <utility>

namespace meniscus {

// Bad user input (a scene, a file, a request): names the field or place and says what was expected.
class InputError : public std::runtime_error {
 public:
  InputError(std::string field, const std::string& message)
      : std::runtime_error(field.empty() ? message : field + ": " + message),
        field_(std::move(field)) {}
  const std::string& field() const noexcept { return field_; }

 private:
  std::string field_;
};

// The numerics failed (a non-finite value, an exploding overlap): says what and at which step.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace meniscus

#pragma once
// What a call that must refuse its input reports, for tests of that refusal: the field its
// InputError names, or the whole message. Other exceptions pass through.
#include <functional>
#include <optional>
#include <string>

#include "meniscus/common/error.hpp"

namespace meniscus::test_support {

// The InputError `call` throws; nullopt when it throws none.
inline std::optional<InputError> input_error_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const InputError& e) {
    return e;
  }
  return std::nullopt;
}

// The field the InputError names; "no error" when `call` throws none.
inline std::string field_of_error(const std::function<void()>& call) {
  const std::optional<InputError> error = input_error_of(call);
  return error ? error->field() : "no error";
}

// The InputError's message; empty when `call` throws none.
inline std::string error_text(const std::function<void()>& call) {
  const std::optional<InputError> error = input_error_of(call);
  return error ? error->what() : "";
}

}  // namespace meniscus::test_support

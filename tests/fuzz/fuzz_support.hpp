#pragma once
// What every fuzz target shares. Linking fuzz_support.cpp also gives the target its
// LLVMFuzzerInitialize, which silences the logs: a fuzzer sends millions of inputs, and the
// refusals they earn are expected, not news.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace meniscus::fuzz {

inline std::string_view bytes_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A promise of the code under test is broken: says which on stderr and aborts, which libFuzzer
// reports as a crash and saves the input for.
[[noreturn]] void fail(std::string_view what);

inline void require(bool kept, std::string_view promise) {
  if (!kept) fail(promise);
}

}  // namespace meniscus::fuzz

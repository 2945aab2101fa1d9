#include "fuzz_support.hpp"

#include <spdlog/spdlog.h>

#include <google/protobuf/stubs/logging.h>
#include <cstdio>
#include <cstdlib>

namespace meniscus::fuzz {

void fail(std::string_view what) {
  std::fprintf(stderr, "fuzz target: %.*s\n", static_cast<int>(what.size()), what.data());
  std::abort();
}

}  // namespace meniscus::fuzz

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  spdlog::set_level(spdlog::level::off);
  google::protobuf::SetLogHandler(nullptr);
  return 0;
}

// libFuzzer target of one rheometer export reader, the format named by MENISCUS_FUZZ_FORMAT
// (rheocompass, rheoplus, rspace, trios, or auto_detect for the detection that picks one), as
// `meniscus ingest --format` reads a file: any bytes, checked by export_target.hpp.
#include <cstddef>
#include <cstdint>

#include "export_target.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  meniscus::acquisition::ParseOptions options;
  options.format = meniscus::acquisition::Format::MENISCUS_FUZZ_FORMAT;
  meniscus::fuzz::fuzz_export(meniscus::fuzz::bytes_of(data, size), options);
  return 0;
}

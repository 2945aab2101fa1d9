// libFuzzer target of the generic CSV reader and of the column mapping it is given. An input is
// the mapping's text, a line "%%", then the CSV; without that line it is all CSV, read with an
// empty mapping (every column recognised from its label).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "export_target.hpp"
#include "fuzz_support.hpp"
#include "meniscus/acquisition/column_mapping.hpp"
#include "meniscus/common/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace acquisition = meniscus::acquisition;
  constexpr std::string_view kSeparator = "\n%%\n";
  std::string_view csv = meniscus::fuzz::bytes_of(data, size);
  std::string_view mapping_text;
  if (const auto at = csv.find(kSeparator); at != std::string_view::npos) {
    mapping_text = csv.substr(0, at + 1);
    csv.remove_prefix(at + kSeparator.size());
  }
  acquisition::ParseOptions options;
  options.format = acquisition::Format::generic_csv;
  try {
    options.mapping = acquisition::parse_column_mapping(mapping_text, "fuzz-mapping");
  } catch (const meniscus::InputError&) {
    return 0;  // the mapping reader refused it, as it should refuse bad text
  }
  meniscus::fuzz::fuzz_export(csv, options);
  return 0;
}

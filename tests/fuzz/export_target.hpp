#pragma once
// The rheometer export targets' one check: the bytes parsed as a whole file, and followed as a
// growing file in chunks, must agree (follower.hpp promises the same points for any chunking).
// ParseError and the other InputErrors are the readers' answer to bad bytes; any other exception,
// a disagreement or a sanitizer report is a finding.
#include <string_view>

#include "meniscus/acquisition/parse.hpp"

namespace meniscus::fuzz {

void fuzz_export(std::string_view bytes, acquisition::ParseOptions options);

}  // namespace meniscus::fuzz

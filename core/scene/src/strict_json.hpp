#pragma once
// The JSON grammar (RFC 8259), checked strictly before protobuf reads a scene: protobuf's parser
// lets a trailing comma through and silently keeps the last of two equal keys.
#include <string_view>

namespace meniscus::scene {

// Throws meniscus::InputError(source, ...) saying where the text breaks the grammar (line and
// column) or which key appears twice (its dotted path).
void check_strict_json(std::string_view text, std::string_view source);

}  // namespace meniscus::scene

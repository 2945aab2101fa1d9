#pragma once
// Text from a user's file or request made safe to print in a message or a log line: control
// characters (a terminal's escape sequences, a newline that would forge a log line) and bytes
// that are not UTF-8 become \xNN, so the message shows what was there without acting on it.
#include <string>
#include <string_view>

namespace meniscus {

// `keep_newlines`: for a terminal's multi-line message, where a newline forges nothing.
std::string printable(std::string_view text, bool keep_newlines = false);

}  // namespace meniscus

#pragma once
// The dashboard's --http HOST:PORT, and the rule of where it may listen.
#include <string>
#include <string_view>

namespace meniscus::daemon {

struct HttpAddress {
  std::string host;  // as given, without the brackets of an IPv6 address
  int port = 0;
  bool loopback = false;  // 127.0.0.0/8, ::1 or localhost
};

// Throws InputError (field "http") when `text` is not HOST:PORT with a port in 1..65535.
HttpAddress parse_http_address(std::string_view text);

// Throws InputError (field "http") when the address is not on loopback: the dashboard has no
// authentication yet, so anyone who reaches the port would read the database.
void require_loopback(const HttpAddress& address);

}  // namespace meniscus::daemon

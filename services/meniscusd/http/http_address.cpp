#include "http_address.hpp"

#include <charconv>

#include "meniscus/common/error.hpp"
#include "network_exposure.hpp"

namespace meniscus::daemon {

HttpAddress parse_http_address(std::string_view text) {
  const auto colon = text.rfind(':');
  if (colon == std::string_view::npos || colon == 0)
    throw InputError("http",
                     "expected HOST:PORT (e.g. 127.0.0.1:8080), got '" + std::string(text) + "'");
  std::string_view host = text.substr(0, colon);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']')
    host = host.substr(1, host.size() - 2);
  const std::string_view port_text = text.substr(colon + 1);
  int port = 0;
  const auto [end, error] =
      std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (error != std::errc() || end != port_text.data() + port_text.size() || port < 1 ||
      port > 65535)
    throw InputError(
        "http", "the port must be a number from 1 to 65535, got '" + std::string(port_text) + "'");
  HttpAddress address{std::string(host), port, false};
  address.loopback = is_loopback_host(address.host);
  return address;
}

void require_loopback(const HttpAddress& address) {
  if (!address.loopback)
    throw InputError("http", "refusing to serve the dashboard on " + address.host +
                                 ": the dashboard has no authentication yet: bind 127.0.0.1 and "
                                 "use an SSH tunnel (ssh -L 8080:127.0.0.1:8080 HOST)");
}

}  // namespace meniscus::daemon

#include "network_exposure.hpp"

#include <stdexcept>
#include <string>

namespace meniscus::daemon {

bool is_local_endpoint(std::string_view endpoint) {
  if (endpoint.starts_with("ipc://") || endpoint.starts_with("inproc://")) return true;
  constexpr std::string_view kTcp = "tcp://";
  if (!endpoint.starts_with(kTcp)) return false;
  std::string_view host = endpoint.substr(kTcp.size());
  if (host.starts_with("[")) {
    const auto close = host.find(']');
    return close != std::string_view::npos && host.substr(1, close - 1) == "::1";
  }
  host = host.substr(0, host.rfind(':'));
  return host == "localhost" || host.starts_with("127.");
}

void check_network_exposure(const DaemonConfig& config) {
  if (!config.curve_secret.empty()) return;
  for (const auto& [option, endpoint] :
       {std::pair{"--api", config.api_endpoint}, std::pair{"--events", config.events_endpoint}}) {
    if (is_local_endpoint(endpoint)) continue;
    throw std::runtime_error(
        std::string("refusing to bind ") + option + " " + endpoint +
        " without authentication: any machine that reaches it could cancel jobs, abort runs "
        "and act as any client. Give --curve-secret SERVER.key (see `meniscus keys new` and "
        "docs/security.md), or bind a loopback address (tcp://127.0.0.1:PORT)");
  }
}

}  // namespace meniscus::daemon

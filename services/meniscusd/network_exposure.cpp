#include "network_exposure.hpp"

#include <arpa/inet.h>

#include <stdexcept>
#include <string>

namespace meniscus::daemon {

bool is_loopback_host(const std::string& host) {
  if (host == "localhost") return true;
  in_addr v4{};
  if (inet_pton(AF_INET, host.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  in6_addr v6{};
  return inet_pton(AF_INET6, host.c_str(), &v6) == 1 && IN6_IS_ADDR_LOOPBACK(&v6);
}

bool is_local_endpoint(std::string_view endpoint) {
  if (endpoint.starts_with("ipc://") || endpoint.starts_with("inproc://")) return true;
  constexpr std::string_view kTcp = "tcp://";
  if (!endpoint.starts_with(kTcp)) return false;
  std::string_view host = endpoint.substr(kTcp.size());
  host = host.substr(0, host.rfind(':'));
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']')
    host = host.substr(1, host.size() - 2);
  return is_loopback_host(std::string(host));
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

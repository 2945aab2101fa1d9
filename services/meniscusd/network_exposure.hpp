#pragma once
// Which endpoints other machines can reach, and the rule that those need CURVE: without it any
// process on the network could cancel jobs, abort runs and claim any client name.
#include <string>
#include <string_view>

#include "daemon_config.hpp"

namespace meniscus::daemon {

// 127.0.0.0/8, ::1 or localhost (a literal address or that name; no DNS).
bool is_loopback_host(const std::string& host);
// ipc:// and inproc://, and tcp:// on a loopback host.
bool is_local_endpoint(std::string_view endpoint);

// Throws std::runtime_error saying why when an endpoint (api, events) is not local and CURVE is
// off.
void check_network_exposure(const DaemonConfig& config);

}  // namespace meniscus::daemon

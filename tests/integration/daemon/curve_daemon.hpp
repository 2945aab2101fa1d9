#pragma once
// A meniscusd with CURVE on, on loopback, and the keys of its clients: the server's pair, an
// admin (allowed with `meniscus keys allow --db`, as a lab's first admin is), two submitters, a
// reader, two acquisition clients, and a stranger nobody allowed.
#include <filesystem>
#include <string>
#include <vector>

#include "daemon_harness.hpp"
#include "meniscus/bus/curve_keys.hpp"

namespace meniscus::testing {

class CurveDaemon {
 public:
  explicit CurveDaemon(std::vector<std::string> extra_args = {});

  std::filesystem::path key_file(const std::string& name) const;     // NAME.key
  std::filesystem::path public_file(const std::string& name) const;  // NAME.pub
  bus::CurveClientKeys keys_of(const std::string& name) const;
  // A client of the daemon with `name`'s key (no key: plain text); short timeout, one attempt.
  bus::ClientOptions options_for(const std::string& name) const;
  bus::ClientOptions plain_options() const;
  // `meniscus ARGS --api ... --key NAME.key --server-key server.pub`.
  CommandResult cli_as(const std::string& name, std::vector<std::string> args) const;

  TempDir dir;
  Daemon daemon;
};

// The reply's error code, or CODE_UNSPECIFIED when it succeeded.
v1::Error::Code error_code(const v1::Reply& reply);

}  // namespace meniscus::testing

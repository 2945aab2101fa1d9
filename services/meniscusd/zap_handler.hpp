#pragma once
// The ZAP handler (ZeroMQ RFC 27) of a CURVE daemon: libzmq asks it, for every connection to the
// api and event sockets, whether the client's public key may in; it answers from the database's
// allow-list, so that `keys allow` and `keys revoke` take effect for the next connection without
// a restart. The accepted key's name becomes the connection's User-Id, which names the caller of
// each request (access_rules.hpp).
#include <atomic>
#include <string>
#include <thread>
#include <zmq.hpp>

#include "meniscus/bus/curve_keys.hpp"

namespace meniscus::daemon {

inline constexpr const char* kZapDomain = "meniscus";

// The daemon's own key pair from --curve-secret; throws std::runtime_error when libzmq has no
// CURVE or the file is not a secret key file.
bus::CurveKeyPair read_server_key(const std::string& path);

class ZapHandler {
 public:
  // Binds the context's ZAP endpoint now: before any CURVE socket of `context` binds.
  ZapHandler(zmq::context_t& context, std::string db_path);
  ZapHandler(const ZapHandler&) = delete;
  ZapHandler& operator=(const ZapHandler&) = delete;
  ~ZapHandler();  // stop()

  void start();
  void stop();

 private:
  void loop();

  zmq::socket_t socket_;
  std::string db_path_;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

}  // namespace meniscus::daemon

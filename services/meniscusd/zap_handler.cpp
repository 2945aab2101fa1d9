#include "zap_handler.hpp"

#include <spdlog/spdlog.h>

#include <array>
#include <vector>
#include <zmq_addon.hpp>

#include "meniscus/bus/curve_keys.hpp"
#include "meniscus/common/printable.hpp"
#include "meniscus/storage/database.hpp"
#include "meniscus/storage/key_store.hpp"

namespace meniscus::daemon {
namespace {

constexpr std::chrono::milliseconds kStopCheckInterval{100};
constexpr const char* kZapEndpoint = "inproc://zeromq.zap.01";  // fixed by RFC 27
constexpr std::size_t kZapRequestFrames = 7;  // version ... mechanism, then credentials

struct Verdict {
  std::string status_code;  // "200" in, "400" out, "500" the handler failed
  std::string status_text;
  std::string user_id;
};

Verdict judge(const std::vector<zmq::message_t>& request, storage::Database& db) {
  const std::string address = printable(request[3].to_string_view());
  if (request[5].to_string_view() != "CURVE" || request.size() != kZapRequestFrames) {
    // The sockets are CURVE servers, so another mechanism is a misconfiguration or an attack.
    return {"400", "only CURVE is accepted", ""};
  }
  const std::string public_key = bus::z85_from_key_bytes(request[6].to_string_view());
  const auto key = storage::KeyStore(db).allowed_by_public_key(public_key);
  if (!key) {
    spdlog::warn("refused a connection from {}: key {} is not allowed", address, public_key);
    return {"400", "key not allowed", ""};
  }
  spdlog::debug("connection from {} as {}", address, key->name());
  return {"200", "OK", key->name()};
}

}  // namespace

bus::CurveKeyPair read_server_key(const std::string& path) {
  if (!bus::curve_available()) {
    throw std::runtime_error("--curve-secret: this libzmq was built without CURVE (libsodium)");
  }
  bus::CurveKeyPair pair = bus::read_key_file(path);
  if (pair.secret_key.empty()) {
    throw std::runtime_error("--curve-secret " + path +
                             ": no secret-key in it (give the server's .key, not its .pub)");
  }
  return pair;
}

ZapHandler::ZapHandler(zmq::context_t& context, std::string db_path)
    : socket_(context, zmq::socket_type::rep), db_path_(std::move(db_path)) {
  socket_.set(zmq::sockopt::linger, 0);
  socket_.bind(kZapEndpoint);
}

ZapHandler::~ZapHandler() {
  stop();
}

void ZapHandler::start() {
  thread_ = std::thread([this] { loop(); });
}

void ZapHandler::stop() {
  stopping_ = true;
  if (thread_.joinable()) thread_.join();
}

void ZapHandler::loop() {
  storage::Database db = storage::Database::open(db_path_);
  while (!stopping_) {
    std::array<zmq::pollitem_t, 1> items{{{socket_.handle(), 0, ZMQ_POLLIN, 0}}};
    zmq::poll(items.data(), items.size(), kStopCheckInterval);
    if ((items[0].revents & ZMQ_POLLIN) == 0) continue;
    std::vector<zmq::message_t> request;
    if (!zmq::recv_multipart(socket_, std::back_inserter(request))) continue;
    Verdict verdict{"500", "malformed ZAP request", ""};
    if (request.size() >= 6) {
      try {
        verdict = judge(request, db);
      } catch (const std::exception& e) {
        // A busy or broken database must not let anyone in.
        spdlog::error("zap: {}", e.what());
        verdict = {"500", "the allow-list cannot be read", ""};
      }
    }
    const std::string request_id = request.size() >= 2 ? request[1].to_string() : "";
    std::array<zmq::const_buffer, 6> reply{
        zmq::str_buffer("1.0"),           zmq::buffer(request_id),
        zmq::buffer(verdict.status_code), zmq::buffer(verdict.status_text),
        zmq::buffer(verdict.user_id),     zmq::const_buffer()};
    zmq::send_multipart(socket_, reply);
  }
  socket_.close();
}

}  // namespace meniscus::daemon

#pragma once
// CurveZMQ key pairs in files (czmq's zcert text format, so czmq's tools read them too):
// NAME.key holds the name, the public and the secret key (mode 0600); NAME.pub the name and the
// public key, for the admin who allows it. Keys are Z85 text, 40 characters.
#include <filesystem>
#include <string>
#include <string_view>
#include <zmq.hpp>

namespace meniscus::bus {

struct CurveKeyPair {
  std::string name;
  std::string public_key;
  std::string secret_key;  // empty when read from a .pub file
};

// What a client needs to talk to a CURVE daemon: its own pair and the server's public key.
struct CurveClientKeys {
  CurveKeyPair own;
  std::string server_public_key;
};

inline constexpr std::size_t kZ85KeyLength = 40;
inline constexpr std::size_t kMaxKeyNameLength = 64;

// A name fit for a file name and a client name: 1-64 of [A-Za-z0-9._@-], not starting with '.'.
// Throws InputError naming `field` otherwise.
void check_key_name(std::string_view name, const std::string& field = "name");
bool is_z85_key(std::string_view key);

// A fresh pair from libzmq (libsodium underneath). Throws when libzmq has no CURVE.
CurveKeyPair new_key_pair(std::string name);
bool curve_available();  // zmq_has("curve")

// Reads a .key or .pub file; throws InputError naming the file and line of what is wrong.
CurveKeyPair read_key_file(const std::filesystem::path& path);
// Writes DIR/NAME.key (mode 0600) and DIR/NAME.pub, each atomically. Refuses (InputError) to
// replace an existing NAME.key: a lost secret key cannot be recovered.
void write_key_files(const CurveKeyPair& pair, const std::filesystem::path& folder);
// The client side from two files: the client's .key and the server's .pub.
CurveClientKeys read_client_keys(const std::filesystem::path& own_secret_file,
                                 const std::filesystem::path& server_public_file);

// The 32 key bytes of a ZAP request as Z85 text.
std::string z85_from_key_bytes(std::string_view bytes);

// Socket options: a client that authenticates to the server, or a server that asks the ZAP
// handler of its context (domain `zap_domain`) whom to let in.
void set_client_curve(zmq::socket_t& socket, const CurveClientKeys& keys);
void set_server_curve(zmq::socket_t& socket, const CurveKeyPair& server,
                      const std::string& zap_domain);

}  // namespace meniscus::bus

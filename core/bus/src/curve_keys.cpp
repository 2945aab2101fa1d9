#include "meniscus/bus/curve_keys.hpp"

#include <zmq.h>

#include <array>
#include <sstream>

#include "meniscus/common/atomic_file.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/common/printable.hpp"

namespace meniscus::bus {
namespace {

constexpr std::string_view kZ85Alphabet =
    "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ.-:+=^!/*?&<>()[]{}@%$#";

bool is_name_character(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '@' || c == '-';
}

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

// `key = "value"` (quotes optional, as zcert writes them); false when the line is not one.
bool split_property(std::string_view line, std::string_view& key, std::string_view& value) {
  const auto equals = line.find('=');
  if (equals == std::string_view::npos) return false;
  key = trim(line.substr(0, equals));
  value = trim(line.substr(equals + 1));
  if (value.size() >= 2 && value.front() == '"' && value.back() == '"') {
    value = value.substr(1, value.size() - 2);
  }
  return true;
}

std::string key_file_text(const CurveKeyPair& pair, bool with_secret) {
  std::ostringstream text;
  if (with_secret) {
    text << "# Meniscus CURVE key pair of " << pair.name
         << ". Keep it private: whoever holds it acts as " << pair.name << ".\n";
  } else {
    text << "# Meniscus CURVE public key of " << pair.name << ".\n";
  }
  text << "metadata\n    name = \"" << pair.name << "\"\ncurve\n    public-key = \""
       << pair.public_key << "\"\n";
  if (with_secret) text << "    secret-key = \"" << pair.secret_key << "\"\n";
  return text.str();
}

}  // namespace

void check_key_name(std::string_view name, const std::string& field) {
  const bool fits = !name.empty() && name.size() <= kMaxKeyNameLength && name.front() != '.';
  bool characters = true;
  for (const char c : name) characters = characters && is_name_character(c);
  if (!fits || !characters) {
    throw InputError(field, "'" + printable(name) + "' is not a key name: 1 to " +
                                std::to_string(kMaxKeyNameLength) +
                                " letters, digits or ._@- (not starting with '.')");
  }
}

bool is_z85_key(std::string_view key) {
  if (key.size() != kZ85KeyLength) return false;
  for (const char c : key) {
    if (kZ85Alphabet.find(c) == std::string_view::npos) return false;
  }
  return true;
}

bool curve_available() {
  return zmq_has("curve") != 0;
}

CurveKeyPair new_key_pair(std::string name) {
  std::array<char, kZ85KeyLength + 1> public_key{};
  std::array<char, kZ85KeyLength + 1> secret_key{};
  if (zmq_curve_keypair(public_key.data(), secret_key.data()) != 0) {
    throw std::runtime_error("libzmq cannot make CURVE keys: " +
                             std::string(zmq_strerror(zmq_errno())));
  }
  return {std::move(name), public_key.data(), secret_key.data()};
}

CurveKeyPair read_key_file(const std::filesystem::path& path) {
  const std::string where = path.string();
  const auto text = read_whole_file(path);
  if (!text) throw InputError(where, "cannot open the key file");
  CurveKeyPair pair;
  std::istringstream lines(*text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    const std::string_view content = trim(line);
    if (content.empty() || content.front() == '#') continue;
    if (content == "metadata" || content == "curve") continue;
    std::string_view key;
    std::string_view value;
    if (!split_property(content, key, value)) {
      throw InputError(where + ":" + std::to_string(number),
                       "expected `name = \"...\"`, `public-key = \"...\"` or `secret-key = "
                       "\"...\"`, found '" +
                           printable(content) + "'");
    }
    const auto key_value = [&](std::string& into) {
      if (!is_z85_key(value)) {
        throw InputError(where + ":" + std::to_string(number),
                         std::string(key) + " is not a 40-character Z85 key");
      }
      into = value;
    };
    if (key == "name") {
      pair.name = value;
    } else if (key == "public-key") {
      key_value(pair.public_key);
    } else if (key == "secret-key") {
      key_value(pair.secret_key);
    }  // other metadata (czmq writes some) is not ours to judge
  }
  if (pair.public_key.empty()) throw InputError(where, "the key file has no public-key");
  if (pair.name.empty()) pair.name = path.stem().string();
  check_key_name(pair.name, where + ": name");
  return pair;
}

void write_key_files(const CurveKeyPair& pair, const std::filesystem::path& folder) {
  check_key_name(pair.name);
  const std::filesystem::path secret = folder / (pair.name + ".key");
  const std::filesystem::path public_file = folder / (pair.name + ".pub");
  if (std::filesystem::exists(secret)) {
    throw InputError(secret.string(),
                     "exists; a secret key is not replaced (remove it or choose another name)");
  }
  using std::filesystem::perms;
  write_file_atomically(secret, key_file_text(pair, true), perms::owner_read | perms::owner_write);
  write_file_atomically(public_file, key_file_text(pair, false));
}

CurveClientKeys read_client_keys(const std::filesystem::path& own_secret_file,
                                 const std::filesystem::path& server_public_file) {
  CurveClientKeys keys;
  keys.own = read_key_file(own_secret_file);
  if (keys.own.secret_key.empty()) {
    throw InputError(own_secret_file.string(),
                     "has no secret-key: give the client's .key file, not its .pub");
  }
  keys.server_public_key = read_key_file(server_public_file).public_key;
  return keys;
}

std::string z85_from_key_bytes(std::string_view bytes) {
  if (bytes.size() != 32) return {};
  std::array<char, kZ85KeyLength + 1> text{};
  zmq_z85_encode(text.data(), reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  return text.data();
}

void set_client_curve(zmq::socket_t& socket, const CurveClientKeys& keys) {
  socket.set(zmq::sockopt::curve_serverkey, keys.server_public_key);
  socket.set(zmq::sockopt::curve_publickey, keys.own.public_key);
  socket.set(zmq::sockopt::curve_secretkey, keys.own.secret_key);
}

void set_server_curve(zmq::socket_t& socket, const CurveKeyPair& server,
                      const std::string& zap_domain) {
  socket.set(zmq::sockopt::curve_server, 1);
  socket.set(zmq::sockopt::curve_secretkey, server.secret_key);
  socket.set(zmq::sockopt::zap_domain, zap_domain);
}

}  // namespace meniscus::bus

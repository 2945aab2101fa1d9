// `meniscus keys new|allow|revoke|list|whoami`: the CURVE keys of a daemon with --curve-secret
// (docs/security.md). `new` writes a key pair; allow, revoke and list change or read the
// daemon's allow-list, in the database file itself with --db (who can write the file is an admin
// already: how the first admin key gets in) or through the bus with an admin key.
#include <filesystem>
#include <iostream>
#include <memory>

#include "client_common.hpp"
#include "meniscus/bus/curve_keys.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/proto/json.hpp"
#include "meniscus/proto/roles.hpp"
#include "meniscus/storage/key_store.hpp"
#include "meniscus/storage/schema.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

constexpr const char* kLocalAdmin = "local";  // allowed_by of a key written with --db

struct KeysArgs {
  ApiOptions api;
  std::string db;  // empty: through the bus
  std::string name;
  std::string out = ".";
  std::string public_file;
  std::string role;
  bool all = false;
  bool json = false;
};

int new_key(const KeysArgs& args) {
  bus::check_key_name(args.name, "NAME");
  std::filesystem::create_directories(args.out);
  const bus::CurveKeyPair pair = bus::new_key_pair(args.name);
  bus::write_key_files(pair, args.out);
  const std::filesystem::path folder(args.out);
  std::cout << "wrote " << (folder / (args.name + ".key")).string()
            << " (secret, readable by you only) and " << (folder / (args.name + ".pub")).string()
            << "\npublic key " << pair.public_key << std::endl;
  return 0;
}

// `create`: `keys allow` may make the database, so that the first admin key can be allowed
// before the daemon's first start.
storage::Database open_database(const std::string& path, bool create = false) {
  if (!std::filesystem::exists(path)) {
    if (!create) throw InputError("--db", "no database at " + path);
    std::cerr << "meniscus keys allow: created the database " << path << "\n";
  }
  return storage::open_and_migrate(path);
}

void print_key(const v1::ClientKey& key) {
  std::cout << key.name() << "  " << proto::role_name(key.role()) << "  " << key.public_key()
            << "  allowed by " << key.allowed_by() << " " << local_time(key.allowed_unix_ms())
            << (key.revoked_unix_ms() != 0 ? "  revoked " + local_time(key.revoked_unix_ms()) : "")
            << "\n";
}

int allow(const KeysArgs& args) {
  const auto role = proto::parse_role(args.role);
  if (!role) throw InputError("--role", "'" + args.role + "': one of " + proto::role_names());
  const bus::CurveKeyPair pair = bus::read_key_file(args.public_file);
  v1::ClientKey key;
  if (!args.db.empty()) {
    storage::Database db = open_database(args.db, true);
    try {
      key = storage::KeyStore(db).allow(pair.name, pair.public_key, *role, kLocalAdmin);
    } catch (const std::invalid_argument& e) {
      throw InputError(args.public_file, e.what());
    }
  } else {
    v1::Request request;
    auto& body = *request.mutable_allow_key();
    body.set_name(pair.name);
    body.set_public_key(pair.public_key);
    body.set_role(*role);
    key = call_daemon(args.api, std::move(request)).allow_key().key();
  }
  std::cout << "allowed ";
  print_key(key);
  return 0;
}

int revoke(const KeysArgs& args) {
  bus::check_key_name(args.name, "NAME");
  v1::ClientKey key;
  if (!args.db.empty()) {
    storage::Database db = open_database(args.db);
    const auto revoked = storage::KeyStore(db).revoke(args.name);
    if (!revoked) throw InputError("NAME", "no key named " + args.name + " in " + args.db);
    key = *revoked;
  } else {
    v1::Request request;
    request.mutable_revoke_key()->set_name(args.name);
    key = call_daemon(args.api, std::move(request)).revoke_key().key();
  }
  std::cout << "revoked ";
  print_key(key);
  return 0;
}

int list(const KeysArgs& args) {
  v1::ListKeysReply listed;
  if (!args.db.empty()) {
    storage::Database db = open_database(args.db);
    for (auto& key : storage::KeyStore(db).list(args.all)) *listed.add_keys() = std::move(key);
  } else {
    v1::Request request;
    request.mutable_list_keys()->set_include_revoked(args.all);
    listed = call_daemon(args.api, std::move(request)).list_keys();
  }
  if (args.json) {
    std::cout << proto::to_json(listed) << std::endl;
    return 0;
  }
  if (listed.keys().empty()) std::cout << "no keys allowed\n";
  for (const auto& key : listed.keys()) print_key(key);
  return 0;
}

int whoami(const KeysArgs& args) {
  v1::Request request;
  request.mutable_ping();
  const v1::Pong pong = call_daemon(args.api, std::move(request)).pong();
  std::cout << pong.caller() << " (" << proto::role_name(pong.caller_role()) << "), CURVE "
            << (pong.curve() ? "on" : "off") << std::endl;
  return 0;
}

// --db for the commands that may work on the file instead of the bus.
void add_db_option(CLI::App& command, KeysArgs& args) {
  command.add_option("--db", args.db,
                     "change the database file directly instead of asking meniscusd with an "
                     "admin key (how the first admin key is allowed)");
}

}  // namespace

void register_keys(CLI::App& app, Context& context) {
  auto args = std::make_shared<KeysArgs>();
  CLI::App* group = app.add_subcommand("keys", "CURVE keys of clients and of the daemon");
  group->require_subcommand(1);

  CLI::App* make = group->add_subcommand("new", "write a key pair: DIR/NAME.key and DIR/NAME.pub");
  make->add_option("name", args->name, "the key's name (the client name its requests carry)")
      ->required();
  make->add_option("--out", args->out, "folder of the two files")->capture_default_str();
  set_client_callback(*make, context, "keys new", [args] { return new_key(*args); });

  CLI::App* allow_cmd = group->add_subcommand("allow", "let a client key connect, with a role");
  allow_cmd->add_option("public_file", args->public_file, "the client's NAME.pub")
      ->required()
      ->check(CLI::ExistingFile);
  allow_cmd->add_option("--role", args->role, proto::role_names())->required();
  add_db_option(*allow_cmd, *args);
  set_daemon_callback(*allow_cmd, context, args->api, "keys allow",
                      [args] { return allow(*args); });

  CLI::App* revoke_cmd = group->add_subcommand("revoke", "refuse a client key from now on");
  revoke_cmd->add_option("name", args->name, "the key's name")->required();
  add_db_option(*revoke_cmd, *args);
  set_daemon_callback(*revoke_cmd, context, args->api, "keys revoke",
                      [args] { return revoke(*args); });

  CLI::App* list_cmd = group->add_subcommand("list", "the allowed client keys");
  list_cmd->add_flag("--all", args->all, "revoked keys too");
  list_cmd->add_flag("--json", args->json, "the ListKeysReply as JSON");
  add_db_option(*list_cmd, *args);
  set_daemon_callback(*list_cmd, context, args->api, "keys list", [args] { return list(*args); });

  CLI::App* who = group->add_subcommand("whoami", "the name and role the daemon gives you");
  set_daemon_callback(*who, context, args->api, "keys whoami", [args] { return whoami(*args); });
}

}  // namespace meniscus::cli

#include "curve_daemon.hpp"

#include "meniscus/storage/key_store.hpp"
#include "meniscus/storage/schema.hpp"

namespace meniscus::testing {
namespace {

const std::vector<std::pair<std::string, v1::Role>> kAllowedKeys = {
    {"alice", v1::ROLE_SUBMITTER},
    {"bob", v1::ROLE_SUBMITTER},
    {"viewer", v1::ROLE_READER},
    {"rheometer-1", v1::ROLE_ACQUISITION},
    {"rheometer-2", v1::ROLE_ACQUISITION}};

std::vector<std::string> with_curve(const std::filesystem::path& dir,
                                    std::vector<std::string> args) {
  args.insert(args.end(), {"--curve-secret", (dir / "keys" / "server.key").string()});
  return args;
}

}  // namespace

CurveDaemon::CurveDaemon(std::vector<std::string> extra_args)
    : daemon(dir.path(), with_curve(dir.path(), std::move(extra_args))) {
  const auto folder = dir.path() / "keys";
  for (const char* name : {"server", "admin", "stranger"}) {
    const CommandResult made = run_cli({"keys", "new", name, "--out", folder.string()});
    EXPECT_EQ(made.exit_code, 0) << made.err;
  }
  for (const auto& [name, role] : kAllowedKeys) {
    bus::write_key_files(bus::new_key_pair(name), folder);
  }
  // The first admin goes in through the file, as on a new lab server.
  const CommandResult admin = run_cli({"keys", "allow", public_file("admin").string(), "--role",
                                       "admin", "--db", daemon.db_path().string()});
  EXPECT_EQ(admin.exit_code, 0) << admin.err;
  {
    storage::Database db = storage::open_and_migrate(daemon.db_path().string());
    for (const auto& [name, role] : kAllowedKeys) {
      storage::KeyStore(db).allow(name, keys_of(name).own.public_key, role, "test");
    }
  }
  daemon.use_keys(keys_of("admin"));
  daemon.start();
}

std::filesystem::path CurveDaemon::key_file(const std::string& name) const {
  return dir.path() / "keys" / (name + ".key");
}

std::filesystem::path CurveDaemon::public_file(const std::string& name) const {
  return dir.path() / "keys" / (name + ".pub");
}

bus::CurveClientKeys CurveDaemon::keys_of(const std::string& name) const {
  return bus::read_client_keys(key_file(name), public_file("server"));
}

bus::ClientOptions CurveDaemon::options_for(const std::string& name) const {
  bus::ClientOptions options = plain_options();
  options.curve = keys_of(name);
  return options;
}

bus::ClientOptions CurveDaemon::plain_options() const {
  bus::ClientOptions options = daemon.client_options("claimed-name");
  options.curve.reset();
  options.timeout = std::chrono::milliseconds(1500);
  options.attempts = 1;
  return options;
}

CommandResult CurveDaemon::cli_as(const std::string& name, std::vector<std::string> args) const {
  args.insert(args.end(), {"--api", daemon.api(), "--key", key_file(name).string(), "--server-key",
                           public_file("server").string()});
  return run_cli(args);
}

v1::Error::Code error_code(const v1::Reply& reply) {
  return reply.has_error() ? reply.error().code() : v1::Error::CODE_UNSPECIFIED;
}

}  // namespace meniscus::testing

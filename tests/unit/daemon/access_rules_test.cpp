// The access rules: which role each request needs, who owns what, which endpoints need CURVE, and
// one daemon per database.
#include <gtest/gtest.h>

#include "access_rules.hpp"
#include "database_lock.hpp"
#include "meniscus/proto/roles.hpp"
#include "meniscus/storage/key_store.hpp"
#include "meniscus/storage/schema.hpp"
#include "network_exposure.hpp"
#include "refusal.hpp"
#include "temp_database.hpp"

namespace meniscus::daemon {
namespace {

using R = v1::Request;

v1::Error::Code refusal_code(const std::function<void()>& action, std::string* field = nullptr) {
  try {
    action();
  } catch (const Refusal& refusal) {
    if (field != nullptr) *field = refusal.field();
    return refusal.code();
  }
  return v1::Error::CODE_UNSPECIFIED;
}

TEST(Roles, NamesRoundTripAndOnlyKnownOnesParse) {
  for (const v1::Role role :
       {v1::ROLE_READER, v1::ROLE_ACQUISITION, v1::ROLE_SUBMITTER, v1::ROLE_ADMIN}) {
    EXPECT_EQ(proto::parse_role(proto::role_name(role)), role);
  }
  EXPECT_EQ(proto::role_names(), "reader|acquisition|submitter|admin");
  EXPECT_FALSE(proto::parse_role("READER"));
  EXPECT_FALSE(proto::parse_role("unspecified"));
  EXPECT_FALSE(proto::parse_role("root"));
}

TEST(Roles, EveryRoleReadsAdminDoesAllOthersOnlyTheirOwnKind) {
  EXPECT_TRUE(proto::role_allows(v1::ROLE_READER, v1::ROLE_READER));
  EXPECT_TRUE(proto::role_allows(v1::ROLE_ACQUISITION, v1::ROLE_READER));
  EXPECT_FALSE(proto::role_allows(v1::ROLE_READER, v1::ROLE_SUBMITTER));
  EXPECT_FALSE(proto::role_allows(v1::ROLE_ACQUISITION, v1::ROLE_SUBMITTER));
  EXPECT_FALSE(proto::role_allows(v1::ROLE_SUBMITTER, v1::ROLE_ACQUISITION));
  EXPECT_FALSE(proto::role_allows(v1::ROLE_SUBMITTER, v1::ROLE_ADMIN));
  EXPECT_TRUE(proto::role_allows(v1::ROLE_ADMIN, v1::ROLE_ACQUISITION));
  EXPECT_FALSE(proto::role_allows(v1::ROLE_UNSPECIFIED, v1::ROLE_READER));
}

TEST(RequiredRole, WritesNeedTheirRoleAndKeysAnAdmin) {
  EXPECT_EQ(required_role(R::kSubmitJob), v1::ROLE_SUBMITTER);
  EXPECT_EQ(required_role(R::kCancelJob), v1::ROLE_SUBMITTER);
  EXPECT_EQ(required_role(R::kSetJobPriority), v1::ROLE_SUBMITTER);
  EXPECT_EQ(required_role(R::kSubmitCampaign), v1::ROLE_SUBMITTER);
  EXPECT_EQ(required_role(R::kCancelCampaign), v1::ROLE_SUBMITTER);
  EXPECT_EQ(required_role(R::kOpenRun), v1::ROLE_ACQUISITION);
  EXPECT_EQ(required_role(R::kAppendSamples), v1::ROLE_ACQUISITION);
  EXPECT_EQ(required_role(R::kFinishRun), v1::ROLE_ACQUISITION);
  EXPECT_EQ(required_role(R::kPutTomography), v1::ROLE_ACQUISITION);  // lab data, as runs
  EXPECT_EQ(required_role(R::kPutAccuracyModel), v1::ROLE_ADMIN);
  EXPECT_EQ(required_role(R::kAllowKey), v1::ROLE_ADMIN);
  EXPECT_EQ(required_role(R::kRevokeKey), v1::ROLE_ADMIN);
  EXPECT_EQ(required_role(R::kListKeys), v1::ROLE_ADMIN);
  for (const auto query :
       {R::kGetJob, R::kListJobs, R::kGetResult, R::kListRuns, R::kGetRunSeries, R::kGetRunSteady,
        R::kListComparisons, R::kListSteadyStates, R::kPing, R::kListAccuracyModels, R::kQuoteScene,
        R::kGetCampaign, R::kListCampaigns, R::kListTomographies}) {
    EXPECT_EQ(required_role(query), v1::ROLE_READER) << query;
  }
}

TEST(RequireOwner, OnlyTheOwnerOrAnAdmin) {
  const Caller alice{"alice", v1::ROLE_SUBMITTER, true};
  const Caller bob{"bob", v1::ROLE_SUBMITTER, true};
  const Caller admin{"lab-admin", v1::ROLE_ADMIN, true};
  EXPECT_NO_THROW(require_owner(alice, "alice", "job 1"));
  EXPECT_NO_THROW(require_owner(admin, "alice", "job 1"));
  std::string field;
  EXPECT_EQ(refusal_code([&] { require_owner(bob, "alice", "job 1"); }, &field),
            v1::Error::PERMISSION_DENIED);
  EXPECT_EQ(field, "owner");
  EXPECT_EQ(refusal_code([&] { require_role(bob, R::kOpenRun); }, &field),
            v1::Error::PERMISSION_DENIED);
  EXPECT_EQ(field, "role");
}

TEST(ResolveCaller, WithoutCurveTheRequestNamesAnAdminCaller) {
  storage::testing::TempDatabase file;
  storage::Database db = storage::open_and_migrate(file.path());
  v1::Request request;
  request.set_client("user@lab-pc");
  const Caller named = resolve_caller(request, Peer{"127.0.0.1", ""}, db);
  EXPECT_EQ(named.name, "user@lab-pc");
  EXPECT_EQ(named.role, v1::ROLE_ADMIN);
  EXPECT_FALSE(named.authenticated);
  request.clear_client();
  EXPECT_EQ(resolve_caller(request, Peer{"127.0.0.1", ""}, db).name, "127.0.0.1");
  request.set_client("forged\nline");
  EXPECT_EQ(refusal_code([&] {
              resolve_caller(request, Peer{"127.0.0.1", ""}, db);
            }),
            v1::Error::INVALID_ARGUMENT);
}

TEST(ResolveCaller, WithCurveTheKeyNamesTheCallerWhateverTheRequestSays) {
  storage::testing::TempDatabase file;
  storage::Database db = storage::open_and_migrate(file.path());
  storage::KeyStore(db).allow("alice", "rq:rM>}U?@Lns47E1%kR.o@n%FcmmsL/@{H8]yf7", v1::ROLE_READER,
                              "local");
  v1::Request request;
  request.set_client("lab-admin");  // a claim, ignored
  const Caller caller = resolve_caller(request, Peer{"10.0.0.7", "alice"}, db);
  EXPECT_EQ(caller.name, "alice");
  EXPECT_EQ(caller.role, v1::ROLE_READER);
  EXPECT_TRUE(caller.authenticated);
  storage::KeyStore(db).revoke("alice");
  EXPECT_EQ(refusal_code([&] {
              resolve_caller(request, Peer{"10.0.0.7", "alice"}, db);
            }),
            v1::Error::PERMISSION_DENIED);
}

TEST(RowIds, IdsNoRowCanHaveAreNotFound) {
  EXPECT_NO_THROW(check_row_id(9223372036854775807ull, "job", "job_id"));
  EXPECT_EQ(refusal_code([] { check_row_id(18446744073709551615ull, "job", "job_id"); }),
            v1::Error::NOT_FOUND);
}

TEST(NetworkExposure, OnlyLoopbackAndLocalTransportsAreLocal) {
  for (const char* local : {"tcp://127.0.0.1:5570", "tcp://127.1.2.3:1", "tcp://localhost:5570",
                            "tcp://[::1]:5570", "ipc:///run/meniscus.sock", "inproc://x"}) {
    EXPECT_TRUE(is_local_endpoint(local)) << local;
  }
  for (const char* exposed : {"tcp://0.0.0.0:5570", "tcp://*:5570", "tcp://192.168.1.5:5570",
                              "tcp://eth0:5570", "tcp://[::]:5570", "tcp://lab-server:5570"}) {
    EXPECT_FALSE(is_local_endpoint(exposed)) << exposed;
  }
  DaemonConfig config;
  config.api_endpoint = "tcp://127.0.0.1:5570";
  config.events_endpoint = "tcp://0.0.0.0:5571";
  EXPECT_THROW(check_network_exposure(config), std::runtime_error);
  config.curve_secret = "server.key";
  EXPECT_NO_THROW(check_network_exposure(config));
}

TEST(DatabaseLock, ASecondHolderIsRefusedWithTheFirstOnesPidAndEndpoint) {
  storage::testing::TempDatabase file;
  {
    const DatabaseLock first(file.path(), "tcp://127.0.0.1:5570");
    try {
      const DatabaseLock second(file.path(), "tcp://127.0.0.1:6000");
      FAIL() << "two locks on one database";
    } catch (const std::runtime_error& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("pid " + std::to_string(getpid())), std::string::npos) << message;
      EXPECT_NE(message.find("tcp://127.0.0.1:5570"), std::string::npos) << message;
    }
  }
  EXPECT_NO_THROW(DatabaseLock(file.path(), "tcp://127.0.0.1:6000"));  // released with the first
}

}  // namespace
}  // namespace meniscus::daemon

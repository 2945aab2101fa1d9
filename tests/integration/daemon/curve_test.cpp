// CURVE on the bus (issue "Safe to put on the lab network"): who gets in, what each role may do,
// who owns what, and revocation, against a real meniscusd on loopback.
#include <gtest/gtest.h>

#include <thread>

#include "curve_daemon.hpp"
#include "meniscus/experiment/lab_files.hpp"

namespace meniscus::testing {
namespace {

using namespace std::chrono_literals;

v1::Request ping_request() {
  v1::Request request;
  request.mutable_ping();
  return request;
}

v1::Request submit_request(const v1::Scene& scene, const std::string& claimed_client = "") {
  v1::Request request;
  request.set_request_id(bus::new_request_id());
  request.set_client(claimed_client);
  *request.mutable_submit_job()->mutable_scene() = scene;
  return request;
}

v1::Request cancel_request(std::uint64_t job_id) {
  v1::Request request;
  request.mutable_cancel_job()->set_job_id(job_id);
  return request;
}

v1::Request open_run_request() {
  v1::Request request;
  request.set_request_id(bus::new_request_id());
  const std::string examples = std::string(MENISCUS_EXAMPLES_DIR);
  auto& open = *request.mutable_open_run();
  *open.mutable_cell() = experiment::load_cell_file(examples + "/cells/navier-annular.json");
  *open.mutable_sample() =
      experiment::load_sample_file(examples + "/samples/ps500-silicone-eps0.03.json");
  open.set_file("security-test.txt");
  return request;
}

v1::Request append_request(std::uint64_t run_id, std::uint64_t first_seq, int count) {
  v1::Request request;
  auto& append = *request.mutable_append_samples();
  append.set_run_id(run_id);
  auto& block = *append.add_blocks();
  block.set_index(0);
  block.set_name("interval 1");
  for (int i = 0; i < count; ++i) {
    auto& sample = *append.add_samples();
    sample.set_seq(first_seq + i);
    sample.set_time_s(0.1 * static_cast<double>(first_seq + i));
    sample.set_torque_nm(0.01);
    sample.set_normal_force_n(10);
    sample.set_gap_m(0.005);
    sample.set_rotation_rad_s(0.1);
  }
  return request;
}

TEST(Curve, ClientsWithoutAnAllowedKeyGetNoAnswer) {
  CurveDaemon curve;
  bus::Client plain(curve.plain_options());
  EXPECT_THROW(plain.ping(), bus::BusError);
  bus::Client stranger(curve.options_for("stranger"));
  EXPECT_THROW(stranger.ping(), bus::BusError);
  bus::Client viewer(curve.options_for("viewer"));
  const v1::Pong pong = viewer.ping();
  EXPECT_TRUE(pong.curve());
  EXPECT_EQ(pong.caller(), "viewer");
  EXPECT_EQ(pong.caller_role(), v1::ROLE_READER);
  EXPECT_NE(curve.daemon.log().find("is not allowed"), std::string::npos);
  EXPECT_EQ(curve.daemon.terminate(), 0);
}

TEST(Curve, EachRoleMayDoItsOwnKindOnly) {
  CurveDaemon curve;
  bus::Client viewer(curve.options_for("viewer"));
  EXPECT_NO_THROW(viewer.list_jobs());
  const v1::Reply reader_submit = viewer.call(submit_request(tiny_scene()));
  EXPECT_EQ(error_code(reader_submit), v1::Error::PERMISSION_DENIED);
  EXPECT_EQ(reader_submit.error().field(), "role");

  bus::Client rheometer(curve.options_for("rheometer-1"));
  EXPECT_EQ(error_code(rheometer.call(submit_request(tiny_scene()))), v1::Error::PERMISSION_DENIED);
  bus::Client alice(curve.options_for("alice"));
  EXPECT_EQ(error_code(alice.call(open_run_request())), v1::Error::PERMISSION_DENIED);
  v1::Request list_keys;
  list_keys.mutable_list_keys();
  EXPECT_EQ(error_code(alice.call(list_keys)), v1::Error::PERMISSION_DENIED);
  EXPECT_TRUE(viewer.list_jobs().empty());
  EXPECT_EQ(curve.daemon.terminate(), 0);
}

TEST(Curve, TheClientIsTheKeysNameWhateverTheRequestClaims) {
  CurveDaemon curve({"--max-queued-per-client", "1"});
  bus::Client alice(curve.options_for("alice"));
  const v1::Reply first = alice.call(submit_request(tiny_scene(50.0), "admin"));
  ASSERT_FALSE(first.has_error()) << first.error().message();
  EXPECT_EQ(first.submit_job().job().client(), "alice");
  wait_for_job(alice, first.submit_job().job().id(),
               [](const v1::Job& job) { return job.state() != v1::JOB_STATE_QUEUED; });
  ASSERT_FALSE(alice.call(submit_request(tiny_scene(50.0), "someone")).has_error());  // queued: 1
  // Claiming another name no longer escapes the queue limit.
  const v1::Reply over = alice.call(submit_request(tiny_scene(50.0), "someone-else"));
  EXPECT_EQ(error_code(over), v1::Error::LIMIT_EXCEEDED);
  EXPECT_EQ(over.error().field(), "max_queued_per_client");
  bus::Client bob(curve.options_for("bob"));
  EXPECT_FALSE(bob.call(submit_request(tiny_scene(50.0))).has_error());  // bob's own limit
  EXPECT_EQ(curve.daemon.terminate(), 0);
}

TEST(Curve, OnlyTheOwnerOrAnAdminCancelsOrReprioritisesAJob) {
  CurveDaemon curve;
  bus::Client alice(curve.options_for("alice"));
  bus::Client bob(curve.options_for("bob"));
  const std::uint64_t running = alice
                                    .submit_job([] {
                                      v1::SubmitJob submit;
                                      *submit.mutable_scene() = tiny_scene(50.0);
                                      return submit;
                                    }())
                                    .job()
                                    .id();
  const std::uint64_t queued = alice.call(submit_request(tiny_scene(50.0))).submit_job().job().id();

  const v1::Reply forged = bob.call(cancel_request(running));
  EXPECT_EQ(error_code(forged), v1::Error::PERMISSION_DENIED);
  EXPECT_EQ(forged.error().field(), "owner");
  v1::Request priority;
  priority.mutable_set_job_priority()->set_job_id(queued);
  priority.mutable_set_job_priority()->set_priority(7);
  EXPECT_EQ(error_code(bob.call(priority)), v1::Error::PERMISSION_DENIED);
  EXPECT_EQ(alice.get_job(queued).priority(), 0);

  const v1::Reply moved = alice.call(priority);
  ASSERT_FALSE(moved.has_error()) << moved.error().message();
  EXPECT_EQ(moved.set_job_priority().job().priority(), 7);
  EXPECT_FALSE(alice.call(cancel_request(queued)).has_error());
  bus::Client admin(curve.options_for("admin"));
  EXPECT_FALSE(admin.call(cancel_request(running)).has_error());
  const v1::Job cancelled = wait_for_job(admin, running, is_final);
  EXPECT_EQ(cancelled.state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(curve.daemon.terminate(), 0);
}

TEST(Curve, AnotherKeyCannotAbortARunNorAddToIt) {
  CurveDaemon curve;
  bus::Client owner(curve.options_for("rheometer-1"));
  bus::Client other(curve.options_for("rheometer-2"));
  const v1::Reply opened = owner.call(open_run_request());
  ASSERT_FALSE(opened.has_error()) << opened.error().message();
  const std::uint64_t run_id = opened.open_run().run().id();
  EXPECT_EQ(opened.open_run().run().client(), "rheometer-1");
  ASSERT_FALSE(owner.call(append_request(run_id, 1, 20)).has_error());

  v1::Request abort;
  abort.mutable_finish_run()->set_run_id(run_id);
  abort.mutable_finish_run()->set_abort(true);
  abort.mutable_finish_run()->set_message("forged");
  const v1::Reply forged = other.call(abort);
  EXPECT_EQ(error_code(forged), v1::Error::PERMISSION_DENIED);
  EXPECT_EQ(forged.error().field(), "owner");
  EXPECT_EQ(error_code(other.call(append_request(run_id, 21, 5))), v1::Error::PERMISSION_DENIED);

  v1::Request list;
  list.mutable_list_runs();
  const v1::Reply runs = owner.call(list);
  ASSERT_EQ(runs.list_runs().runs_size(), 1);
  EXPECT_EQ(runs.list_runs().runs(0).state(), v1::RUN_STATE_ACQUIRING);
  EXPECT_EQ(runs.list_runs().runs(0).points(), 20u);
  EXPECT_EQ(curve.daemon.terminate(), 0);
}

TEST(Curve, ARevokedKeyIsRefusedAtItsNextRequestAndCannotReconnect) {
  CurveDaemon curve;
  bus::Client alice(curve.options_for("alice"));
  EXPECT_NO_THROW(alice.ping());
  const CommandResult revoked = curve.cli_as("admin", {"keys", "revoke", "alice"});
  ASSERT_EQ(revoked.exit_code, 0) << revoked.err;
  EXPECT_NE(revoked.out.find("revoked alice"), std::string::npos) << revoked.out;
  const v1::Reply after = alice.call(ping_request());  // the same connection
  EXPECT_EQ(error_code(after), v1::Error::PERMISSION_DENIED);
  bus::Client again(curve.options_for("alice"));
  EXPECT_THROW(again.ping(), bus::BusError);
  EXPECT_EQ(curve.daemon.terminate(), 0);
}

TEST(Curve, KeysAreManagedThroughTheBusWithAnAdminKey) {
  CurveDaemon curve;
  bus::write_key_files(bus::new_key_pair("carol"), curve.dir.path() / "keys");
  const CommandResult refused = curve.cli_as(
      "alice", {"keys", "allow", curve.public_file("carol").string(), "--role", "submitter"});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("needs admin"), std::string::npos) << refused.err;

  const CommandResult allowed = curve.cli_as(
      "admin", {"keys", "allow", curve.public_file("carol").string(), "--role", "submitter"});
  ASSERT_EQ(allowed.exit_code, 0) << allowed.err;
  bus::Client carol(curve.options_for("carol"));
  EXPECT_EQ(carol.ping().caller_role(), v1::ROLE_SUBMITTER);  // without a restart

  const CommandResult listed = curve.cli_as("admin", {"keys", "list", "--json"});
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  const auto keys = parse<v1::ListKeysReply>(listed.out);
  EXPECT_EQ(keys.keys_size(), 7);  // admin, five allowed at start, carol
  const CommandResult whoami = curve.cli_as("carol", {"keys", "whoami"});
  EXPECT_EQ(whoami.out, "carol (submitter), CURVE on\n");
  EXPECT_EQ(curve.daemon.terminate(), 0);
}

TEST(Curve, EventsReachOnlyAllowedSubscribers) {
  CurveDaemon curve;
  bus::EventSubscriber viewer(curve.daemon.events(), curve.keys_of("viewer"));
  bus::EventSubscriber plain(curve.daemon.events());
  bus::EventSubscriber stranger(curve.daemon.events(), curve.keys_of("stranger"));
  for (auto* subscriber : {&viewer, &plain, &stranger}) subscriber->subscribe("job/");
  std::this_thread::sleep_for(500ms);  // the subscriptions reach the PUB (slow joiner)
  bus::Client alice(curve.options_for("alice"));
  v1::SubmitJob submit;
  *submit.mutable_scene() = tiny_scene();
  const std::uint64_t job = alice.submit_job(submit).job().id();
  wait_for_job(alice, job, is_final);

  bool done_seen = false;
  while (const auto event = viewer.receive(2s)) {
    if (event->topic == bus::job_topic_prefix(job) + "done") {
      done_seen = true;
      break;
    }
  }
  EXPECT_TRUE(done_seen);
  EXPECT_FALSE(plain.receive(500ms));
  EXPECT_FALSE(stranger.receive(500ms));
  EXPECT_EQ(curve.daemon.terminate(), 0);
}

TEST(Curve, TheClientKeysComeFromTheEnvironmentToo) {
  CurveDaemon curve;
  // The CLI reads MENISCUS_KEY and MENISCUS_SERVER_KEY; run_cli's child inherits them.
  setenv("MENISCUS_KEY", curve.key_file("viewer").c_str(), 1);
  setenv("MENISCUS_SERVER_KEY", curve.public_file("server").c_str(), 1);
  const CommandResult jobs = run_cli({"jobs", "--api", curve.daemon.api()});
  const CommandResult whoami = run_cli({"keys", "whoami", "--api", curve.daemon.api()});
  unsetenv("MENISCUS_KEY");
  unsetenv("MENISCUS_SERVER_KEY");
  EXPECT_EQ(jobs.exit_code, 0) << jobs.err;
  EXPECT_EQ(whoami.out, "viewer (reader), CURVE on\n") << whoami.err;
  const CommandResult without = run_cli({"jobs", "--api", curve.daemon.api(), "--timeout", "1"});
  EXPECT_EQ(without.exit_code, 1);
  EXPECT_EQ(curve.daemon.terminate(), 0);
}

}  // namespace
}  // namespace meniscus::testing

// Limits from the flags or the --config file; invalid scenes and unknown bodies: each refused
// with an Error that names the limit or the field.
#include <gtest/gtest.h>

#include <fstream>

#include "daemon_harness.hpp"

namespace meniscus::testing {
namespace {

v1::Error submit_error(bus::Client& client, const v1::Scene& scene) {
  v1::SubmitJob submit;
  *submit.mutable_scene() = scene;
  try {
    client.submit_job(submit);
  } catch (const bus::RequestError& e) {
    return e.error();
  }
  ADD_FAILURE() << "the submit was accepted";
  return {};
}

TEST(Limits, ParticlesAndStepsOverTheLimitsAreRefusedByName) {
  StartedDaemon started({"--max-particles", "80", "--max-steps", "100000"});
  auto& [dir, daemon, client] = started;

  const v1::Error particles = submit_error(client, tiny_scene());  // 100 grains
  EXPECT_EQ(particles.code(), v1::Error::LIMIT_EXCEEDED);
  EXPECT_EQ(particles.field(), "max_particles");
  EXPECT_NE(particles.message().find("max_particles = 80"), std::string::npos);

  v1::Scene few = tiny_scene(100.0);  // ~5e6 steps
  few.mutable_grains()->set_count(60);
  const v1::Error steps = submit_error(client, few);
  EXPECT_EQ(steps.code(), v1::Error::LIMIT_EXCEEDED);
  EXPECT_EQ(steps.field(), "max_steps");
  EXPECT_TRUE(client.list_jobs().empty());
  EXPECT_EQ(daemon.terminate(), 0);
}

TEST(Limits, QueuedJobsPerClientComeFromTheConfigFile) {
  TempDir dir;
  const auto config = dir.path() / "meniscusd.ini";
  std::ofstream(config) << "# test configuration\nmax-queued-per-client = 1\n";
  Daemon daemon(dir.path(), {"--config", config.string()});
  daemon.start();
  bus::Client alice(daemon.client_options("alice"));
  v1::SubmitJob submit;
  *submit.mutable_scene() = tiny_scene(50.0);
  const std::uint64_t running = alice.submit_job(submit).job().id();
  wait_for_job(alice, running,
               [](const v1::Job& job) { return job.state() == v1::JOB_STATE_RUNNING; });
  alice.submit_job(submit);  // queued: 1
  const v1::Error refused = submit_error(alice, submit.scene());
  EXPECT_EQ(refused.code(), v1::Error::LIMIT_EXCEEDED);
  EXPECT_EQ(refused.field(), "max_queued_per_client");
  bus::Client bob(daemon.client_options("bob"));
  EXPECT_NO_THROW(bob.submit_job(submit));  // the limit is per client
  EXPECT_EQ(daemon.terminate(), 0);
}

TEST(Limits, AnInvalidSceneIsRefusedWithItsFieldNamed) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  v1::Scene scene = tiny_scene();
  scene.mutable_run()->set_strain(-1);
  const v1::Error error = submit_error(client, scene);
  EXPECT_EQ(error.code(), v1::Error::INVALID_ARGUMENT);
  EXPECT_NE(error.field().find("strain"), std::string::npos) << error.field();
  EXPECT_TRUE(client.list_jobs().empty());

  v1::Request empty;  // no body
  const v1::Reply reply = client.call(empty);
  ASSERT_TRUE(reply.has_error());
  EXPECT_EQ(reply.error().code(), v1::Error::UNKNOWN_BODY);
  EXPECT_FALSE(reply.request_id().empty());
  EXPECT_EQ(daemon.terminate(), 0);
}

// A time step of 1e-30 s needs ~1e28 steps: the refusal says so, no longer a negative count
// from an overflowing integer.
TEST(Limits, AStepCountBeyondAnyIntegerIsReportedWithoutOverflow) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  v1::Scene scene = tiny_scene();
  scene.mutable_run()->clear_timestep_fraction();
  scene.mutable_run()->set_timestep_s(1e-30);
  const v1::Error error = submit_error(client, scene);
  EXPECT_EQ(error.code(), v1::Error::LIMIT_EXCEEDED);
  EXPECT_EQ(error.field(), "max_steps");
  EXPECT_NE(error.message().find("the sheared run needs about 3.4e+28 steps"), std::string::npos)
      << error.message();
  EXPECT_EQ(error.message().find("-9223372036854775808"), std::string::npos) << error.message();
  EXPECT_EQ(daemon.terminate(), 0);
}

}  // namespace
}  // namespace meniscus::testing

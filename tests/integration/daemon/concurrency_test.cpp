// Twenty clients submitting and querying at once: every request answered, no job lost.
#include <gtest/gtest.h>

#include <atomic>
#include <latch>
#include <set>
#include <thread>

#include "daemon_harness.hpp"

namespace meniscus::testing {
namespace {

TEST(Concurrency, TwentyClientsAtOnceAreAllAnsweredAndNoJobIsLost) {
  constexpr int kClients = 20;
  StartedDaemon started;
  auto& [dir, daemon, client] = started;

  const v1::Scene scene = tiny_scene(50.0);  // long: they queue behind the one that runs
  std::latch start(kClients);
  std::atomic<int> answered{0};
  std::vector<std::uint64_t> job_ids(kClients);
  std::vector<std::string> failures(kClients);
  std::vector<std::thread> clients;
  for (int i = 0; i < kClients; ++i) {
    clients.emplace_back([&, i] {
      try {
        bus::Client client(daemon.client_options("client-" + std::to_string(i)));
        v1::SubmitJob submit;
        *submit.mutable_scene() = scene;
        submit.set_name("concurrent " + std::to_string(i));
        const std::string request_id = bus::new_request_id();
        start.arrive_and_wait();
        const v1::SubmitJobReply first = client.submit_job(submit, request_id);
        ++answered;
        job_ids[i] = first.job().id();
        // A resend of the same request (say, after a lost reply) gives the same job.
        const v1::SubmitJobReply again = client.submit_job(submit, request_id);
        ++answered;
        if (!again.duplicate() || again.job().id() != job_ids[i]) failures[i] = "resend";
        if (client.get_job(job_ids[i]).name() != submit.name()) failures[i] = "get_job";
        ++answered;
        client.list_jobs();
        ++answered;
        client.ping();
        ++answered;
        try {
          client.get_result(job_ids[i]);
        } catch (const bus::RequestError& e) {
          if (e.error().code() == v1::Error::NOT_READY) ++answered;
        }
      } catch (const std::exception& e) {
        failures[i] = e.what();
      }
    });
  }
  for (auto& thread : clients) thread.join();
  for (int i = 0; i < kClients; ++i) EXPECT_EQ(failures[i], "") << "client " << i;
  EXPECT_EQ(answered, 6 * kClients);

  const auto jobs = client.list_jobs();
  EXPECT_EQ(jobs.size(), static_cast<std::size_t>(kClients));
  std::set<std::uint64_t> distinct(job_ids.begin(), job_ids.end());
  EXPECT_EQ(distinct.size(), static_cast<std::size_t>(kClients));
  for (const v1::Job& job : jobs) EXPECT_TRUE(distinct.contains(job.id()));
  EXPECT_EQ(daemon.terminate(), 0);
}

}  // namespace
}  // namespace meniscus::testing

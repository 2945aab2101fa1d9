// The dashboard's HTTP endpoints without a browser or a daemon: a DashboardServer on loopback
// whose bus request path is a stand-in that records each request and answers as told.
#include <gtest/gtest.h>
#include <httplib.h>

#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>

#include "http/dashboard_server.hpp"
#include "meniscus/bus/framing.hpp"
#include "meniscus/storage/schema.hpp"

namespace meniscus::daemon {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Answers ListJobs with jobs 1..5 (as many as the limit asks), GetJob 404 for job 999 and 409
// (NOT_READY) for GetResult; records what it was asked.
class FakeDaemon {
 public:
  v1::Reply operator()(const v1::Request& request) {
    std::lock_guard lock(mutex_);
    last_ = request;
    v1::Reply reply;
    if (request.has_list_jobs()) {
      const std::uint32_t limit =
          request.list_jobs().limit() == 0 ? 1000 : request.list_jobs().limit();
      for (std::uint32_t id = 1; id <= std::min<std::uint32_t>(limit, 5); ++id) {
        v1::Job& job = *reply.mutable_list_jobs()->add_jobs();
        job.set_id(id);
        job.set_state(v1::JOB_STATE_RUNNING);
      }
    } else if (request.has_get_job()) {
      if (request.get_job().job_id() == 999)
        *reply.mutable_error() = bus::make_error(v1::Error::NOT_FOUND, "no job 999", "job_id");
      else
        reply.mutable_get_job()->mutable_job()->set_id(request.get_job().job_id());
    } else if (request.has_get_result()) {
      *reply.mutable_error() = bus::make_error(v1::Error::NOT_READY, "job 3 is running", "job_id");
    } else if (request.has_list_steady_states()) {
      reply.mutable_list_steady_states();
    } else {
      *reply.mutable_error() = bus::make_error(v1::Error::UNKNOWN_BODY, "unknown");
    }
    return reply;
  }
  v1::Request last() {
    std::lock_guard lock(mutex_);
    return last_;
  }

 private:
  std::mutex mutex_;
  v1::Request last_;
};

class Endpoints : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dashboard-test-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    db_path_ = (dir_ / "meniscus.db").string();
    storage::open_and_migrate(db_path_);
    server_ = std::make_unique<DashboardServer>(
        HttpAddress{"127.0.0.1", 0, true},
        [this](const v1::Request& request) { return daemon_(request); }, log_, db_path_);
    server_->start();
    client_ =
        std::make_unique<httplib::Client>(server_->url().substr(0, server_->url().size() - 1));
  }
  void TearDown() override {
    server_->stop();
    fs::remove_all(dir_);
  }

  httplib::Result get(const std::string& path) {
    auto result = client_->Get(path);
    EXPECT_TRUE(result) << path;
    return result;
  }
  // The Error a refused request answered with.
  json error_of(const std::string& path, int status) {
    auto result = get(path);
    EXPECT_EQ(result->status, status) << path << ": " << result->body;
    EXPECT_EQ(result->get_header_value("Content-Type"), "application/json");
    return json::parse(result->body);
  }

  fs::path dir_;
  std::string db_path_;
  FakeDaemon daemon_;
  EventLog log_;
  std::unique_ptr<DashboardServer> server_;
  std::unique_ptr<httplib::Client> client_;
};

TEST_F(Endpoints, AListIsTheReplyBodyInProtobufJson) {
  auto result = get("/api/jobs");
  ASSERT_EQ(result->status, 200);
  const json body = json::parse(result->body);
  ASSERT_EQ(body["jobs"].size(), 5u);
  EXPECT_EQ(body["jobs"][0]["id"], "1");  // 64-bit integers are strings in the JSON mapping
  EXPECT_EQ(body["jobs"][0]["state"], "JOB_STATE_RUNNING");
  EXPECT_EQ(daemon_.last().client(), "dashboard");
  EXPECT_EQ(daemon_.last().list_jobs().limit(), 0u);  // the daemon's default
}

TEST_F(Endpoints, FiltersAreTheRequestsFields) {
  ASSERT_EQ(get("/api/jobs?states=running,JOB_STATE_QUEUED&tag=demo&client=me&limit=3")->status,
            200);
  const v1::ListJobs list = daemon_.last().list_jobs();
  ASSERT_EQ(list.states_size(), 2);
  EXPECT_EQ(list.states(0), v1::JOB_STATE_RUNNING);
  EXPECT_EQ(list.states(1), v1::JOB_STATE_QUEUED);
  EXPECT_EQ(list.tag(), "demo");
  EXPECT_EQ(list.client(), "me");
  EXPECT_EQ(list.limit(), 3u);

  ASSERT_EQ(get("/api/steady_states?source=experiment&min_inertial_number=0.001&max_inertial_"
                "number=0.1&min_reduced_pressure=1&liquid_content=0.03&material=ps500&run_id=2")
                ->status,
            200);
  const v1::ListSteadyStates steady = daemon_.last().list_steady_states();
  EXPECT_EQ(steady.source(), "experiment");
  EXPECT_DOUBLE_EQ(steady.min_inertial_number(), 0.001);
  EXPECT_DOUBLE_EQ(steady.max_inertial_number(), 0.1);
  EXPECT_TRUE(steady.has_min_reduced_pressure());
  EXPECT_FALSE(steady.has_max_reduced_pressure());
  EXPECT_DOUBLE_EQ(steady.liquid_content(), 0.03);
  EXPECT_EQ(steady.material(), "ps500");
  EXPECT_EQ(steady.run_id(), 2u);
}

TEST_F(Endpoints, OffsetAndLimitPage) {
  auto result = get("/api/jobs?offset=1&limit=2");
  ASSERT_EQ(result->status, 200);
  EXPECT_EQ(daemon_.last().list_jobs().limit(), 3u);  // offset + limit from the daemon
  const json body = json::parse(result->body);
  ASSERT_EQ(body["jobs"].size(), 2u);
  EXPECT_EQ(body["jobs"][0]["id"], "2");
  EXPECT_EQ(body["jobs"][1]["id"], "3");
  EXPECT_EQ(result->get_header_value("X-Next-Offset"), "3");

  result = get("/api/jobs?offset=4&limit=2");  // the last page: one job, no next
  ASSERT_EQ(result->status, 200);
  EXPECT_EQ(json::parse(result->body)["jobs"].size(), 1u);
  EXPECT_FALSE(result->has_header("X-Next-Offset"));
}

TEST_F(Endpoints, APathGivesTheId) {
  auto result = get("/api/jobs/7?include_scene=true");
  ASSERT_EQ(result->status, 200);
  EXPECT_EQ(daemon_.last().get_job().job_id(), 7u);
  EXPECT_TRUE(daemon_.last().get_job().include_scene());
  EXPECT_EQ(json::parse(result->body)["job"]["id"], "7");
}

TEST_F(Endpoints, BadParametersAre400NamingThem) {
  const std::pair<const char*, const char*> cases[] = {
      {"/api/jobs?states=sleeping", "states"},
      {"/api/jobs?limit=ten", "limit"},
      {"/api/jobs?limit=-1", "limit"},
      {"/api/jobs?colour=red", "colour"},
      {"/api/jobs?tag=a&tag=b", "tag"},
      {"/api/jobs?offset=2", "limit"},  // a page needs its size
      {"/api/jobs?offset=x&limit=2", "offset"},
      {"/api/jobs?offset=9999&limit=100", "offset"},
      {"/api/jobs/7?offset=1", "offset"},  // not a list
      {"/api/jobs/7?job_id=8", "job_id"},
      {"/api/jobs/7?include_scene=maybe", "include_scene"},
      {"/api/steady_states?min_inertial_number=1e999", "min_inertial_number"},
      {"/api/steady_states?min_inertial_number=0.1abc", "min_inertial_number"},
      {"/api/twin/figures?run=1", "run"},
      {"/api/twin/figures?run_id=one", "run_id"},
      {"/api/events?after=nonsense", "after"},
  };
  for (const auto& [path, field] : cases) {
    const json error = error_of(path, 400);
    EXPECT_EQ(error["code"], "INVALID_ARGUMENT") << path;
    EXPECT_EQ(error["field"], field) << path;
    EXPECT_NE(error["message"].get<std::string>().find(field), std::string::npos) << path;
  }
}

TEST_F(Endpoints, TheDaemonsErrorsKeepTheirMeaning) {
  EXPECT_EQ(error_of("/api/jobs/999", 404)["code"], "NOT_FOUND");
  EXPECT_EQ(error_of("/api/jobs/3/result", 409)["code"], "NOT_READY");
  EXPECT_EQ(error_of("/api/no/such/endpoint", 404)["field"], "path");
}

TEST_F(Endpoints, ThePageAndItsFilesAreServed) {
  auto page = get("/");
  ASSERT_EQ(page->status, 200);
  EXPECT_EQ(page->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_NE(page->body.find("Meniscus dashboard"), std::string::npos);
  for (const char* file : {"/app.js", "/style.css", "/uPlot.iife.min.js", "/uPlot.min.css"}) {
    auto asset = get(file);
    EXPECT_EQ(asset->status, 200) << file;
    EXPECT_GT(asset->body.size(), 100u) << file;
  }
  EXPECT_EQ(get("/nothing.js")->status, 404);
}

TEST_F(Endpoints, TwinFiguresOfAnEmptyDatabase) {
  auto result = get("/api/twin/figures?run_id=1");
  ASSERT_EQ(result->status, 200) << result->body;
  const json body = json::parse(result->body);
  EXPECT_EQ(body["experiments"], 0);
  std::vector<std::string> names;
  for (const auto& figure : body["figures"]) names.push_back(figure["name"]);
  EXPECT_NE(std::find(names.begin(), names.end(), "mu_eff_vs_inertial_number"), names.end());
  EXPECT_NE(
      std::find(names.begin(), names.end(), "quasistatic_friction_vs_inverse_reduced_pressure"),
      names.end());
}

TEST_F(Endpoints, LoggedEventsByTopic) {
  for (std::uint64_t id : {1, 2, 1}) {
    v1::Event event;
    event.mutable_job_progress()->set_job_id(id);
    log_.append("job/" + std::to_string(id) + "/progress", event);
  }
  auto result = get("/api/events?topic=job/1/");
  ASSERT_EQ(result->status, 200);
  const json body = json::parse(result->body);
  ASSERT_EQ(body["events"].size(), 2u);
  EXPECT_EQ(body["events"][0]["topic"], "job/1/progress");
  EXPECT_EQ(body["events"][1]["id"], log_.id_of(3));
  EXPECT_EQ(body["events"][1]["event"]["job_progress"]["job_id"], "1");
  EXPECT_EQ(body["newest_id"], log_.id_of(3));
  EXPECT_FALSE(body["gap"]);

  result = get("/api/events?after=" + log_.id_of(2));
  EXPECT_EQ(json::parse(result->body)["events"].size(), 1u);
}

// Reads the stream until `count` messages (blank-line separated) arrived.
std::vector<std::string> read_stream(httplib::Client& client, const httplib::Headers& headers,
                                     std::size_t count) {
  std::vector<std::string> messages;
  std::string buffer;
  client.set_read_timeout(std::chrono::seconds(5));
  client.Get("/events", headers, [&](const char* data, std::size_t length) {
    buffer.append(data, length);
    for (auto end = buffer.find("\n\n"); end != std::string::npos; end = buffer.find("\n\n")) {
      if (buffer.compare(0, 6, "retry:") != 0) messages.push_back(buffer.substr(0, end));
      buffer.erase(0, end + 2);
    }
    return messages.size() < count;
  });
  return messages;
}

TEST_F(Endpoints, TheEventStreamStartsWithHelloAndResumesFromLastEventId) {
  std::thread publisher([this] {
    for (int k = 1; k <= 4; ++k) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      v1::Event event;
      event.mutable_job_progress()->set_job_id(k);
      log_.append("job/" + std::to_string(k) + "/progress", event);
    }
  });
  const auto fresh = read_stream(*client_, {}, 3);  // hello, then events 1 and 2
  publisher.join();
  ASSERT_EQ(fresh.size(), 3u);
  EXPECT_EQ(fresh[0].rfind("id: " + log_.id_of(0) + "\nevent: hello\n", 0), 0u) << fresh[0];
  EXPECT_EQ(fresh[1].rfind("id: " + log_.id_of(1) + "\ndata: {", 0), 0u) << fresh[1];

  // A reconnect after event 2 gets 3 and 4: nothing lost, nothing twice.
  const auto resumed = read_stream(*client_, {{"Last-Event-ID", log_.id_of(2)}}, 2);
  ASSERT_EQ(resumed.size(), 2u);
  EXPECT_EQ(resumed[0].rfind("id: " + log_.id_of(3) + "\n", 0), 0u) << resumed[0];
  EXPECT_EQ(resumed[1].rfind("id: " + log_.id_of(4) + "\n", 0), 0u) << resumed[1];

  // Another daemon's id: reset, so that the page reloads.
  const auto other = read_stream(*client_, {{"Last-Event-ID", "1-2"}}, 1);
  ASSERT_EQ(other.size(), 1u);
  EXPECT_NE(other[0].find("event: reset"), std::string::npos) << other[0];
}

}  // namespace
}  // namespace meniscus::daemon

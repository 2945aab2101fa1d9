// libFuzzer target of meniscusd's request handler: any bytes that decode as a meniscus.v1.Request
// (as decode_routed_request hands it over), answered by a RequestHandler wired as main.cpp wires
// it (acquisition runs, twin queries, campaigns), on a database of its own in a fresh temporary
// folder. No worker takes jobs from the scheduler: submits are admitted, stored and queued, and
// nothing is simulated. handle() promises never to throw and to answer under the request's id,
// with a Reply the client can read, and no INTERNAL error (see below).
//
// The database is kept across inputs, so that one input finds what earlier ones stored, and
// replaced by a fresh one every kInputsPerDatabase inputs, so that it stays small and fast.
#include <stdlib.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "campaign_progress.hpp"
#include "campaign_requests.hpp"
#include "daemon_config.hpp"
#include "fuzz_support.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "meniscus/storage/writer.hpp"
#include "request_handler.hpp"
#include "run_ingest.hpp"
#include "scheduler.hpp"
#include "twin_queries.hpp"

namespace meniscusd = meniscus::daemon;
namespace v1 = meniscus::v1;

namespace {

constexpr std::size_t kInputsPerDatabase = 4096;

// tmpfs when there is one: SQLite's fsync then costs nothing.
std::filesystem::path fresh_folder() {
  std::error_code error;
  const std::filesystem::path parent = std::filesystem::is_directory("/dev/shm", error)
                                           ? std::filesystem::path("/dev/shm")
                                           : std::filesystem::temp_directory_path();
  std::string name = (parent / "meniscus-fuzz-XXXXXX").string();
  if (::mkdtemp(name.data()) == nullptr) meniscus::fuzz::fail("cannot make a temporary folder");
  return name;
}

meniscusd::DaemonConfig config_in(const std::filesystem::path& folder) {
  meniscusd::DaemonConfig config;
  config.db_path = (folder / "fuzz.db").string();
  config.workers = 1;
  config.calibrate = "off";
  return config;
}

// The daemon's request side, as main.cpp's serve() builds it, minus sockets and workers.
class Daemon {
 public:
  Daemon()
      : folder_(fresh_folder()),
        config_(config_in(folder_)),
        writer_(config_.db_path),
        runs_(config_.db_path, writer_, nullptr),
        twin_(config_.db_path),
        progress_(config_, nullptr),
        campaigns_(config_, writer_, scheduler_, progress_, nullptr),
        handler_(config_, writer_, scheduler_, &runs_) {
    handler_.set_twin_queries(&twin_);
    handler_.set_campaign_requests(&campaigns_);
    submit_example_job();
  }
  ~Daemon() {
    writer_.stop();
    std::error_code error;
    std::filesystem::remove_all(folder_, error);
  }
  Daemon(const Daemon&) = delete;
  Daemon& operator=(const Daemon&) = delete;

  // The one call of RequestHandler::handle.
  v1::Reply answer(const v1::Request& request) { return handler_.handle(request, meniscusd::Peer{"fuzz-peer", ""}); }

 private:
  // Job 1 of every fresh database, so that GetJob, CancelJob and GetResult find a job.
  void submit_example_job() {
    v1::Request submit;
    submit.set_request_id("fuzz-example-job");
    *submit.mutable_submit_job()->mutable_scene() =
        meniscus::scene::load_scene_file(MENISCUS_EXAMPLES_DIR "/scenes/dry-quick.json");
    const v1::Reply reply = answer(submit);
    meniscus::fuzz::require(reply.has_submit_job(), "the example job was refused");
  }

  std::filesystem::path folder_;
  meniscusd::DaemonConfig config_;
  meniscus::storage::Writer writer_;
  meniscusd::Scheduler scheduler_;
  meniscusd::RunIngest runs_;
  meniscusd::TwinQueries twin_;
  meniscusd::CampaignProgress progress_;
  meniscusd::CampaignRequests campaigns_;
  meniscusd::RequestHandler handler_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  v1::Request request;
  if (!request.ParseFromArray(data, static_cast<int>(size))) return 0;

  static std::unique_ptr<Daemon> service;
  static std::size_t inputs = 0;
  if (inputs++ % kInputsPerDatabase == 0) {
    service.reset();
    service = std::make_unique<Daemon>();
  }
  const v1::Reply reply = service->answer(request);
  meniscus::fuzz::require(reply.request_id() == request.request_id(),
                          "the reply is not under the request's id");
  meniscus::fuzz::require(reply.body_case() != v1::Reply::BODY_NOT_SET, "a reply without a body");
  // What the client's decode_reply does: a string cut inside a UTF-8 character would fail here.
  v1::Reply received;
  meniscus::fuzz::require(received.ParseFromString(reply.SerializeAsString()),
                          "the client cannot read the reply");
  if (reply.has_error()) {
    // INTERNAL is "a bug or an I/O failure on the daemon's side", and a database on tmpfs has no
    // I/O failures: any bytes a client can send must get a refusal that names the fault instead.
    meniscus::fuzz::require(reply.error().code() != v1::Error::INTERNAL,
                            "an INTERNAL error: " + reply.error().message());
  }
  return 0;
}

#pragma once
// The dashboard's HTTP server (cpp-httplib, its own thread pool): the page and its files at /,
// the JSON endpoints at /api/ (api_routes.hpp, twin_figures.hpp, and /api/events: what the
// event log holds), the Server-Sent Events at /events (event_stream.hpp). Read-only: it never
// writes to the database.
#include <memory>
#include <string>
#include <thread>

#include "api_routes.hpp"
#include "event_log.hpp"
#include "http_address.hpp"

namespace httplib {
class Server;
}

namespace meniscus::daemon {

class DashboardServer {
 public:
  // Binds now, so that a taken port fails at start-up (port 0: any free one, see url()).
  // `db_path`: read by /api/twin/figures.
  DashboardServer(const HttpAddress& address, RequestCall call, EventLog& events,
                  std::string db_path);
  DashboardServer(const DashboardServer&) = delete;
  DashboardServer& operator=(const DashboardServer&) = delete;
  ~DashboardServer();  // stop()

  void start();
  // Ends the event streams and the connections, then the thread. Idempotent.
  void stop();
  std::string url() const;

 private:
  void add_routes();

  HttpAddress address_;
  RequestCall call_;
  EventLog& events_;
  std::string db_path_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
};

}  // namespace meniscus::daemon

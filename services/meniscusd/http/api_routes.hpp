#pragma once
// The dashboard's JSON endpoints under /api/: each builds the bus request of its route from the
// path and the query parameters (query_fields.hpp), hands it to the daemon's request path, and
// answers with the reply's body in protobuf's JSON mapping (as the CLI's --json prints it), or
// the Error with an HTTP status. `offset` (with `limit`) pages the lists.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "meniscus/v1/bus.pb.h"
#include "query_fields.hpp"

namespace meniscus::daemon {

// What serves a bus request (RequestHandler::handle); never throws.
using RequestCall = std::function<v1::Reply(const v1::Request&)>;

struct ApiRoute {
  std::string pattern;      // httplib's regular expression, e.g. R"(/api/jobs/(\d+))"
  std::string body;         // the Request's field the route fills, e.g. "get_job"
  std::string path_field;   // the body's field the path's number gives ("job_id"), or empty
  std::string paged_field;  // the reply's list that `offset` pages ("jobs"), or empty
};

const std::vector<ApiRoute>& api_routes();

struct ApiAnswer {
  int status = 200;
  std::string json;
  // A full page: the offset of the next one.
  std::optional<std::uint64_t> next_offset;
};

// Never throws: a bad parameter is a 400 whose Error names it in `field`.
ApiAnswer answer_api(const ApiRoute& route, std::string_view path_number, const QueryParams& params,
                     const RequestCall& call);

int http_status(v1::Error::Code code);
// The Error's JSON with the status it gets.
ApiAnswer error_answer(const v1::Error& error);

}  // namespace meniscus::daemon

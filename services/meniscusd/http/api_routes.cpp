#include "api_routes.hpp"

#include <memory>

#include "../refusal.hpp"
#include "meniscus/bus/framing.hpp"
#include "meniscus/proto/json.hpp"

namespace meniscus::daemon {
namespace {

// The daemon's largest list (request_handler.cpp): an offset beyond it would page nothing.
constexpr std::uint64_t kMaxListed = 10000;

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;

struct Page {
  std::uint64_t offset = 0;
  std::uint64_t limit = 0;  // 0: the daemon's default, unpaged
};

// Reads offset and limit, and asks the daemon for offset + limit items.
Page page_of(const ApiRoute& route, const QueryParams& params, Message& body) {
  const auto offset = params.find("offset");
  if (route.paged_field.empty()) {
    if (offset != params.end())
      throw Refusal(v1::Error::INVALID_ARGUMENT, "offset: this endpoint is not a list", "offset");
    return {};
  }
  Page page;
  const FieldDescriptor* limit = body.GetDescriptor()->FindFieldByName("limit");
  page.limit = body.GetReflection()->GetUInt32(body, limit);
  if (offset == params.end()) return page;
  page.offset = parse_unsigned("offset", offset->second);
  if (page.limit == 0)
    throw Refusal(v1::Error::INVALID_ARGUMENT, "limit: a page (offset) needs a limit", "limit");
  if (page.offset > kMaxListed || page.offset + page.limit > kMaxListed)
    throw Refusal(v1::Error::INVALID_ARGUMENT,
                  "offset: offset + limit is at most " + std::to_string(kMaxListed), "offset");
  body.GetReflection()->SetUInt32(&body, limit,
                                  static_cast<std::uint32_t>(page.offset + page.limit));
  return page;
}

// Drops the first `offset` items of the list.
void drop_front(Message& reply_body, const FieldDescriptor& list, std::uint64_t offset) {
  const auto& reflection = *reply_body.GetReflection();
  const int size = reflection.FieldSize(reply_body, &list);
  const int dropped = static_cast<int>(std::min<std::uint64_t>(offset, size));
  for (int k = dropped; k < size; ++k) reflection.SwapElements(&reply_body, &list, k - dropped, k);
  for (int k = 0; k < dropped; ++k) reflection.RemoveLast(&reply_body, &list);
}

}  // namespace

const std::vector<ApiRoute>& api_routes() {
  static const std::vector<ApiRoute> routes = [] {
    std::vector<ApiRoute> made = {
        {R"(/api/status)", "ping", "", ""},
        {R"(/api/jobs/(\d+))", "get_job", "job_id", ""},
        {R"(/api/jobs/(\d+)/result)", "get_result", "job_id", ""},
        {R"(/api/runs/(\d+)/series)", "get_run_series", "run_id", ""},
        {R"(/api/runs/(\d+)/steady)", "get_run_steady", "run_id", ""},
        {R"(/api/campaigns/(\d+))", "get_campaign", "campaign_id", ""},
    };
    // The lists: /api/<name> asks List<Name> ("list_<name>") and pages the reply's `list`.
    const std::pair<std::string, std::string> lists[] = {{"jobs", "jobs"},
                                                         {"runs", "runs"},
                                                         {"steady_states", "steady_states"},
                                                         {"comparisons", "comparisons"},
                                                         {"accuracy_models", "models"},
                                                         {"campaigns", "campaigns"}};
    for (const auto& [name, list] : lists)
      made.push_back({"/api/" + name, "list_" + name, "", list});
    return made;
  }();
  return routes;
}

int http_status(v1::Error::Code code) {
  switch (code) {
    case v1::Error::MALFORMED:
    case v1::Error::UNKNOWN_BODY:
    case v1::Error::INVALID_ARGUMENT:
    case v1::Error::LIMIT_EXCEEDED:
      return 400;
    case v1::Error::PERMISSION_DENIED:
      return 403;
    case v1::Error::NOT_FOUND:
      return 404;
    case v1::Error::NOT_READY:
      return 409;  // the job exists; its result does not yet
    case v1::Error::UNAVAILABLE:
      return 503;
    default:
      return 500;
  }
}

ApiAnswer error_answer(const v1::Error& error) {
  return {http_status(error.code()), proto::to_json(error), std::nullopt};
}

ApiAnswer answer_api(const ApiRoute& route, std::string_view path_number, const QueryParams& params,
                     const RequestCall& call) {
  try {
    v1::Request request;
    request.set_client("dashboard");
    const FieldDescriptor* body_field = v1::Request::descriptor()->FindFieldByName(route.body);
    Message& body = *request.GetReflection()->MutableMessage(&request, body_field);
    if (!route.path_field.empty()) {
      const std::string path_field(route.path_field);
      if (params.count(path_field) != 0)
        throw Refusal(v1::Error::INVALID_ARGUMENT, path_field + ": given by the path", path_field);
      set_field_from_text(body, path_field, path_number);
    }
    set_fields_from_query(body, params, {"offset"});
    const Page page = page_of(route, params, body);

    const v1::Reply reply = call(request);
    if (reply.has_error()) return error_answer(reply.error());
    const FieldDescriptor* reply_field = reply.GetReflection()->GetOneofFieldDescriptor(
        reply, v1::Reply::descriptor()->oneof_decl(0));
    if (reply_field == nullptr)
      return error_answer(bus::make_error(v1::Error::INTERNAL, "the daemon's reply is empty"));
    std::unique_ptr<Message> reply_body(
        reply.GetReflection()->GetMessage(reply, reply_field).New());
    reply_body->CopyFrom(reply.GetReflection()->GetMessage(reply, reply_field));

    ApiAnswer answer;
    if (!route.paged_field.empty()) {
      const FieldDescriptor* list = reply_body->GetDescriptor()->FindFieldByName(route.paged_field);
      drop_front(*reply_body, *list, page.offset);
      const auto shown =
          static_cast<std::uint64_t>(reply_body->GetReflection()->FieldSize(*reply_body, list));
      if (page.limit > 0 && shown == page.limit) answer.next_offset = page.offset + shown;
    }
    answer.json = proto::to_json(*reply_body);
    return answer;
  } catch (const Refusal& refusal) {
    return error_answer(bus::make_error(refusal.code(), refusal.what(), refusal.field()));
  } catch (const std::exception& e) {
    return error_answer(bus::make_error(v1::Error::INTERNAL, e.what()));
  }
}

}  // namespace meniscus::daemon

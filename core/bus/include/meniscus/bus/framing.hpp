#pragma once
// How bus messages map to ZeroMQ frames.
//
//   client DEALER -> daemon ROUTER:  [routing id (added by ZeroMQ)] [optional empty delimiter]
//                                    [Request]
//   daemon ROUTER -> client:         the same routing frames, then [Reply]
//   daemon PUB -> SUB:               [topic] [Event]
//
// The optional delimiter lets a REQ socket talk to the daemon too. Anything else is malformed.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>
#include <zmq.hpp>

#include "meniscus/v1/bus.pb.h"

namespace meniscus::bus {

// Larger messages are refused by ZeroMQ itself (sockets set ZMQ_MAXMSGSIZE to this).
inline constexpr std::int64_t kMaxMessageBytes = 16 * 1024 * 1024;

using Frames = std::vector<zmq::message_t>;

zmq::message_t to_frame(const google::protobuf::MessageLite& message);
zmq::message_t to_frame(std::string_view bytes);

// A request as the ROUTER received it: where to send the answer, and either the request or the
// Error that answers it (MALFORMED, UNKNOWN_BODY).
struct RoutedRequest {
  Frames return_path;  // routing id [+ empty delimiter]; empty when the frames had no routing id
  std::optional<v1::Request> request;
  v1::Error error;         // set when `request` is empty
  std::string request_id;  // as far as it could be read, for the Error reply
};

// Never throws on content: any bytes give either a request or an Error.
RoutedRequest decode_routed_request(Frames& frames);

// The frames of a reply to `return_path` (which is consumed).
Frames encode_routed_reply(Frames return_path, const v1::Reply& reply);

// Client side: one frame holding a Request; and a Reply from the frames a DEALER received
// (an empty delimiter, if any, is skipped). Nothing when the frames are not a Reply.
Frames encode_request(const v1::Request& request);
std::optional<v1::Reply> decode_reply(const Frames& frames);

// Events.
std::string job_progress_topic(std::uint64_t job_id);  // job/<id>/progress
std::string job_done_topic(std::uint64_t job_id);      // job/<id>/done
std::string job_topic_prefix(std::uint64_t job_id);    // job/<id>/ : subscribes to both
Frames encode_event(std::string_view topic, const v1::Event& event);
struct TopicEvent {
  std::string topic;
  v1::Event event;
};
std::optional<TopicEvent> decode_event(const Frames& frames);

// Replies.
v1::Reply error_reply(std::string request_id, v1::Error::Code code, std::string message,
                      std::string field = {});
v1::Error make_error(v1::Error::Code code, std::string message, std::string field = {});

// "queued", "running", ... (the public state names), from the enum's own names.
std::string job_state_name(v1::JobState state);

}  // namespace meniscus::bus

#include "meniscus/bus/framing.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

namespace meniscus::bus {
namespace {

// Reads request_id (field 1, a string) off the front of bytes that failed to parse as a whole,
// so that even a truncated request is answered under its own id when possible.
std::string salvage_request_id(std::string_view bytes) {
  if (bytes.size() < 2 || static_cast<unsigned char>(bytes[0]) != 0x0a) return {};
  const auto length = static_cast<unsigned char>(bytes[1]);
  if (length >= 0x80 || bytes.size() < 2u + length) return {};  // one-byte lengths only
  const std::string_view id = bytes.substr(2, length);
  // Only ids a client could have meant: a reply must not carry bytes that are not UTF-8 text.
  const bool printable = std::all_of(id.begin(), id.end(), [](char c) {
    return static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7f;
  });
  return printable ? std::string(id) : std::string();
}

}  // namespace

zmq::message_t to_frame(const google::protobuf::MessageLite& message) {
  zmq::message_t frame(message.ByteSizeLong());
  message.SerializeToArray(frame.data(), static_cast<int>(frame.size()));
  return frame;
}

zmq::message_t to_frame(std::string_view bytes) {
  return zmq::message_t(bytes.data(), bytes.size());
}

RoutedRequest decode_routed_request(Frames& frames) {
  RoutedRequest routed;
  if (frames.empty()) {
    routed.error = make_error(v1::Error::MALFORMED, "no frames");
    return routed;
  }
  // The ROUTER put the routing id first; REQ peers add an empty delimiter after it.
  std::size_t payload_index = 1;
  routed.return_path.push_back(std::move(frames[0]));
  if (frames.size() == 3 && frames[1].size() == 0) {
    routed.return_path.push_back(std::move(frames[1]));
    payload_index = 2;
  }
  if (frames.size() != payload_index + 1) {
    routed.error = make_error(
        v1::Error::MALFORMED,
        "expected one frame holding a meniscus.v1.Request, got " +
            std::to_string(frames.size() > payload_index ? frames.size() - payload_index : 0));
    return routed;
  }
  const zmq::message_t& payload = frames[payload_index];
  v1::Request request;
  if (!request.ParseFromArray(payload.data(), static_cast<int>(payload.size()))) {
    routed.request_id = salvage_request_id(payload.to_string_view());
    routed.error = make_error(v1::Error::MALFORMED, "the frame is not a meniscus.v1.Request (" +
                                                        std::to_string(payload.size()) + " bytes)");
    return routed;
  }
  routed.request_id = request.request_id();
  if (request.body_case() == v1::Request::BODY_NOT_SET) {
    routed.error = make_error(v1::Error::UNKNOWN_BODY,
                              "the request has no body this daemon knows (a newer client?)");
    return routed;
  }
  routed.request = std::move(request);
  return routed;
}

Frames encode_routed_reply(Frames return_path, const v1::Reply& reply) {
  Frames frames = std::move(return_path);
  frames.push_back(to_frame(reply));
  return frames;
}

Frames encode_request(const v1::Request& request) {
  Frames frames;
  frames.push_back(to_frame(request));
  return frames;
}

std::optional<v1::Reply> decode_reply(const Frames& frames) {
  const std::size_t index = frames.size() == 2 && frames[0].size() == 0 ? 1 : 0;
  if (frames.size() != index + 1) return std::nullopt;
  v1::Reply reply;
  if (!reply.ParseFromArray(frames[index].data(), static_cast<int>(frames[index].size()))) {
    return std::nullopt;
  }
  return reply;
}

std::string job_progress_topic(std::uint64_t job_id) {
  return job_topic_prefix(job_id) + "progress";
}

std::string job_done_topic(std::uint64_t job_id) {
  return job_topic_prefix(job_id) + "done";
}

std::string job_topic_prefix(std::uint64_t job_id) {
  return "job/" + std::to_string(job_id) + "/";
}

Frames encode_event(std::string_view topic, const v1::Event& event) {
  Frames frames;
  frames.push_back(to_frame(topic));
  frames.push_back(to_frame(event));
  return frames;
}

std::optional<TopicEvent> decode_event(const Frames& frames) {
  if (frames.size() != 2) return std::nullopt;
  TopicEvent decoded;
  decoded.topic = frames[0].to_string();
  if (!decoded.event.ParseFromArray(frames[1].data(), static_cast<int>(frames[1].size()))) {
    return std::nullopt;
  }
  return decoded;
}

v1::Error make_error(v1::Error::Code code, std::string message, std::string field) {
  v1::Error error;
  error.set_code(code);
  error.set_message(std::move(message));
  error.set_field(std::move(field));
  return error;
}

v1::Reply error_reply(std::string request_id, v1::Error::Code code, std::string message,
                      std::string field) {
  v1::Reply reply;
  reply.set_request_id(std::move(request_id));
  *reply.mutable_error() = make_error(code, std::move(message), std::move(field));
  return reply;
}

std::string job_state_name(v1::JobState state) {
  constexpr std::string_view kPrefix = "JOB_STATE_";
  std::string name = v1::JobState_Name(state);
  if (name.starts_with(kPrefix)) name.erase(0, kPrefix.size());
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return name;
}

}  // namespace meniscus::bus

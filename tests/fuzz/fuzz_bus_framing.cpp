// libFuzzer target of the bus framing (core/bus framing.hpp): the frames a ROUTER, a DEALER or a
// SUB socket may receive. An input is a frame count (its first byte, modulo 5), then each frame
// but the last as a length byte and that many bytes, the last frame taking the rest.
// decode_routed_request must answer any frames with a request or an Error and never throw, and
// the reply it leads to must reach the client as a Reply under the same request id.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "meniscus/bus/framing.hpp"

namespace bus = meniscus::bus;
using meniscus::fuzz::require;

namespace {

bus::Frames frames_of(std::string_view bytes) {
  bus::Frames frames;
  if (bytes.empty()) return frames;
  const std::size_t count = static_cast<unsigned char>(bytes.front()) % 5;
  bytes.remove_prefix(1);
  for (std::size_t i = 0; i < count; ++i) {
    std::size_t size = bytes.size();
    if (i + 1 < count && !bytes.empty()) {
      size = std::min<std::size_t>(static_cast<unsigned char>(bytes.front()), bytes.size() - 1);
      bytes.remove_prefix(1);
    }
    frames.push_back(bus::to_frame(bytes.substr(0, size)));
    bytes.remove_prefix(size);
  }
  return frames;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = meniscus::fuzz::bytes_of(data, size);
  (void)bus::decode_reply(frames_of(bytes));
  (void)bus::decode_event(frames_of(bytes));

  bus::Frames frames = frames_of(bytes);
  const bool had_frames = !frames.empty();
  bus::RoutedRequest routed = bus::decode_routed_request(frames);
  require(routed.return_path.empty() != had_frames, "a routing id lost or invented");
  if (routed.request) {
    require(routed.request->body_case() != meniscus::v1::Request::BODY_NOT_SET,
            "a request without a body let through");
    require(routed.request_id == routed.request->request_id(), "the request id changed");
  } else {
    require(routed.error.code() != meniscus::v1::Error::CODE_UNSPECIFIED,
            "neither a request nor an Error");
  }
  if (!had_frames) return 0;

  const std::size_t routing_frames = routed.return_path.size();
  const auto reply = bus::error_reply(routed.request_id, meniscus::v1::Error::MALFORMED, "fuzz");
  bus::Frames sent = bus::encode_routed_reply(std::move(routed.return_path), reply);
  require(sent.size() == routing_frames + 1, "a reply of other frames than its route and body");
  // The client's DEALER receives what follows the routing id.
  sent.erase(sent.begin());
  const auto received = bus::decode_reply(sent);
  require(received.has_value(), "the client cannot read the reply");
  require(received->request_id() == routed.request_id, "the reply lost its request id");
  return 0;
}

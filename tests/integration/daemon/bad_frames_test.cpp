// Garbage at the api socket: random bytes, truncated requests, wrong frame counts, unknown
// bodies, raw TCP noise. Each gets an Error reply or is dropped; the daemon keeps serving.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <random>
#include <zmq_addon.hpp>

#include "daemon_harness.hpp"

namespace meniscus::testing {
namespace {

std::string valid_request_bytes() {
  v1::Request request;
  request.set_request_id("well-formed");
  *request.mutable_submit_job()->mutable_scene() = tiny_scene();
  return request.SerializeAsString();
}

// One bad message of kind `i % 5`.
bus::Frames bad_message(int i, std::mt19937& random) {
  static const std::string valid = valid_request_bytes();
  bus::Frames frames;
  auto random_bytes = [&](std::size_t size) {
    std::string bytes(size, '\0');
    for (auto& byte : bytes) byte = static_cast<char>(random());
    return bytes;
  };
  switch (i % 5) {
    case 0:  // random bytes
      frames.push_back(bus::to_frame(random_bytes(random() % 200)));
      break;
    case 1:  // a request cut short
      frames.push_back(bus::to_frame(valid.substr(0, random() % valid.size())));
      break;
    case 2:  // too many frames
      for (unsigned n = 2 + random() % 4; n > 0; --n) {
        frames.push_back(bus::to_frame(random_bytes(random() % 30)));
      }
      break;
    case 3: {  // a request without a body, or with one from the future (field 500)
      v1::Request request;
      request.set_request_id("unknown-" + std::to_string(i));
      std::string bytes = request.SerializeAsString();
      if (i % 2 == 0) bytes += std::string("\xa2\x1f\x02\x08\x01", 5);
      frames.push_back(bus::to_frame(bytes));
      break;
    }
    case 4: {  // a valid frame with a corrupted byte somewhere
      std::string bytes = valid;
      bytes[random() % bytes.size()] = static_cast<char>(random());
      frames.push_back(bus::to_frame(bytes));
      break;
    }
  }
  return frames;
}

void send_tcp_noise(int port, std::mt19937& random) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0) {
    std::string noise(4096, '\0');
    for (auto& byte : noise) byte = static_cast<char>(random());
    (void)!write(fd, noise.data(), noise.size());
  }
  close(fd);
}

TEST(BadFrames, AThousandBadMessagesAreAnsweredOrDroppedAndTheDaemonStillServes) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  const int api_port = std::stoi(daemon.api().substr(daemon.api().rfind(':') + 1));

  zmq::context_t context(1);
  zmq::socket_t socket(context, zmq::socket_type::dealer);
  socket.set(zmq::sockopt::linger, 0);
  socket.connect(daemon.api());
  std::mt19937 random(20240601);
  int errors = 0, other_replies = 0, silent = 0;
  for (int i = 0; i < 1000; ++i) {
    if (i % 100 == 0) send_tcp_noise(api_port, random);
    zmq::send_multipart(socket, bad_message(i, random));
    std::array<zmq::pollitem_t, 1> items{{{socket.handle(), 0, ZMQ_POLLIN, 0}}};
    zmq::poll(items.data(), 1, std::chrono::milliseconds(2000));
    if ((items[0].revents & ZMQ_POLLIN) == 0) {
      ++silent;
      continue;
    }
    bus::Frames frames;
    ASSERT_TRUE(zmq::recv_multipart(socket, std::back_inserter(frames)));
    const auto reply = bus::decode_reply(frames);
    ASSERT_TRUE(reply) << "message " << i << " got a reply that is not a Reply";
    if (reply->has_error()) {
      ++errors;
    } else {
      EXPECT_NE(i % 5, 3) << "a request without a known body was served";
      ++other_replies;  // corrupted bytes that still spell a valid request get its answer
    }
  }
  EXPECT_EQ(errors + other_replies + silent, 1000);
  // Random and cut bytes sometimes still spell a valid request; most do not.
  EXPECT_GE(errors, 600);
  EXPECT_EQ(silent, 0) << "every message with a routing id can be answered";
  ASSERT_TRUE(daemon.running()) << daemon.log();

  EXPECT_EQ(client.ping().workers(), 1u);
  v1::SubmitJob submit;
  *submit.mutable_scene() = tiny_scene();
  EXPECT_GT(client.submit_job(submit).job().id(), 0u);
  EXPECT_EQ(daemon.terminate(), 0);
}

TEST(BadFrames, AnOversizedMessageCostsOnlyItsSenderTheConnection) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  zmq::context_t context(1);
  zmq::socket_t socket(context, zmq::socket_type::dealer);
  socket.set(zmq::sockopt::linger, 0);
  socket.connect(daemon.api());
  bus::Frames frames;
  frames.push_back(bus::to_frame(std::string(bus::kMaxMessageBytes + 1, 'x')));
  zmq::send_multipart(socket, frames);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_TRUE(daemon.running());
  EXPECT_NO_THROW(client.ping());
  EXPECT_EQ(daemon.terminate(), 0);
}

}  // namespace
}  // namespace meniscus::testing

// --http HOST:PORT: parsed, and refused off loopback with the reason.
#include <gtest/gtest.h>

#include "http/http_address.hpp"
#include "meniscus/common/error.hpp"

namespace meniscus::daemon {
namespace {

TEST(HttpAddress, ReadsHostAndPort) {
  const HttpAddress v4 = parse_http_address("127.0.0.1:8080");
  EXPECT_EQ(v4.host, "127.0.0.1");
  EXPECT_EQ(v4.port, 8080);
  EXPECT_TRUE(v4.loopback);
  const HttpAddress v6 = parse_http_address("[::1]:9000");
  EXPECT_EQ(v6.host, "::1");
  EXPECT_TRUE(v6.loopback);
  EXPECT_TRUE(parse_http_address("localhost:80").loopback);
  EXPECT_TRUE(parse_http_address("127.3.2.1:80").loopback);
}

TEST(HttpAddress, RefusesWhatIsNotHostPort) {
  for (const char* bad :
       {"8080", ":8080", "127.0.0.1:", "127.0.0.1:0", "127.0.0.1:70000", "127.0.0.1:80x"}) {
    try {
      parse_http_address(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "http") << bad;
    }
  }
}

TEST(HttpAddress, OffLoopbackIsRefusedWithTheReason) {
  for (const char* address : {"0.0.0.0:8080", "192.168.1.5:8080", "[::]:8080", "example.org:80"}) {
    const HttpAddress parsed = parse_http_address(address);
    EXPECT_FALSE(parsed.loopback) << address;
    try {
      require_loopback(parsed);
      ADD_FAILURE() << address << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("no authentication yet"), std::string::npos);
      EXPECT_NE(std::string(e.what()).find("SSH tunnel"), std::string::npos);
    }
  }
  EXPECT_NO_THROW(require_loopback(parse_http_address("127.0.0.1:8080")));
}

}  // namespace
}  // namespace meniscus::daemon

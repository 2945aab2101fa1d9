#pragma once
// The daemon's default endpoints (design.md), shared by meniscusd and its clients.

namespace meniscus::bus {

inline constexpr const char* kDefaultApiEndpoint = "tcp://127.0.0.1:5570";
inline constexpr const char* kDefaultEventsEndpoint = "tcp://127.0.0.1:5571";

}  // namespace meniscus::bus

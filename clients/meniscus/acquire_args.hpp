#pragma once
// The options of `meniscus acquire` (registered in cmd_acquire.cpp), shared by its parts.
#include <cstddef>
#include <string>

#include "client_common.hpp"
#include "export_input.hpp"

namespace meniscus::cli {

struct AcquireArgs {
  std::string file;
  std::string cell_path;
  std::string sample_path;
  ExportInputOptions input;
  bool follow = false;
  double speed = 0;  // 0: as fast as the daemon acknowledges
  std::string operator_name;
  std::string outbox_path;
  std::size_t batch = 5000;
  std::size_t in_flight = 3;  // batches sent before their Ack
  double idle_timeout_s = 10;
  double retry_for_s = 120;
  ApiOptions api;
};

}  // namespace meniscus::cli

#pragma once
// Paces the samples of `meniscus acquire --speed X` by the file's time column: X times real time.
#include <chrono>
#include <optional>

namespace meniscus::cli {

class Pacer {
 public:
  using Clock = std::chrono::steady_clock;

  explicit Pacer(double speed) : speed_(speed) {}
  // How long to wait before `time_s` is due (zero without --speed).
  Clock::duration wait_for(double time_s);

 private:
  double speed_;
  Clock::time_point start_{};
  std::optional<double> last_time_s_;
  double elapsed_s_ = 0;
};

}  // namespace meniscus::cli

#include "pacer.hpp"

namespace meniscus::cli {

Pacer::Clock::duration Pacer::wait_for(double time_s) {
  if (speed_ <= 0) return Clock::duration::zero();
  if (!last_time_s_) {
    start_ = Clock::now();
  } else if (time_s > *last_time_s_) {
    elapsed_s_ += time_s - *last_time_s_;  // time restarting per block adds nothing
  }
  last_time_s_ = time_s;
  const auto due = start_ + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>(elapsed_s_ / speed_));
  const auto now = Clock::now();
  return due > now ? due - now : Clock::duration::zero();
}

}  // namespace meniscus::cli

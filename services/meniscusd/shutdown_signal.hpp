#pragma once
// SIGTERM and SIGINT, received synchronously: constructed first in main(), before any thread, it
// blocks them in every thread (threads inherit the mask); wait() then takes one with sigwait().
// No handler runs asynchronously, so no global state is needed.
#include <csignal>

namespace meniscus::daemon {

class ShutdownSignal {
 public:
  ShutdownSignal();
  ShutdownSignal(const ShutdownSignal&) = delete;
  ShutdownSignal& operator=(const ShutdownSignal&) = delete;

  // Blocks until SIGTERM or SIGINT arrives; returns its number.
  int wait();

 private:
  sigset_t signals_{};
};

}  // namespace meniscus::daemon

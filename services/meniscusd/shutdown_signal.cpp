#include "shutdown_signal.hpp"

#include <pthread.h>

#include <cerrno>
#include <system_error>

namespace meniscus::daemon {

ShutdownSignal::ShutdownSignal() {
  sigemptyset(&signals_);
  sigaddset(&signals_, SIGTERM);
  sigaddset(&signals_, SIGINT);
  if (const int error = pthread_sigmask(SIG_BLOCK, &signals_, nullptr); error != 0) {
    throw std::system_error(error, std::generic_category(), "pthread_sigmask");
  }
}

int ShutdownSignal::wait() {
  for (;;) {
    int signal = 0;
    const int error = sigwait(&signals_, &signal);
    if (error == 0) return signal;
    if (error != EINTR) throw std::system_error(error, std::generic_category(), "sigwait");
  }
}

}  // namespace meniscus::daemon

#pragma once
// Progress of a long run: a one-line bar redrawn in place on a terminal, plain lines otherwise.
#include <string>

#include "meniscus/runner/runner.hpp"

namespace meniscus::cli {

class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool terminal) : terminal_(terminal) {}
  void update(const runner::Progress& p);
  void finish();

 private:
  bool terminal_;
  bool drawn_ = false;
};

std::string format_duration(double seconds);

}  // namespace meniscus::cli

#include "progress_bar.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace meniscus::cli {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

void ProgressPrinter::update(const runner::Progress& p) {
  std::string line;
  if (p.phase == "preparation") {
    line = fmt::format("preparing: step {}  solid fraction {:.4f}", p.step, p.solid_fraction);
  } else {
    const double done = p.target_strain > 0 ? std::clamp(p.strain / p.target_strain, 0.0, 1.0) : 0;
    const int width = 30;
    const int filled = static_cast<int>(done * width);
    line = fmt::format("[{}{}] strain {:.3f}/{:.3g}  {:.3g} steps/s  ETA {}  mu_eff {:.4f}  phi {:.4f}",
                       std::string(filled, '#'), std::string(width - filled, '.'), p.strain,
                       p.target_strain, p.steps_per_s, format_duration(p.eta_s), p.mu_eff,
                       p.solid_fraction);
  }
  if (terminal_) {
    std::fprintf(stderr, "\r\033[K%s", line.c_str());
    drawn_ = true;
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

void ProgressPrinter::finish() {
  if (terminal_ && drawn_) std::fprintf(stderr, "\n");
}

}  // namespace meniscus::cli

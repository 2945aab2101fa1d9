#include "export_target.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "meniscus/acquisition/annular_channels.hpp"
#include "meniscus/acquisition/follower.hpp"
#include "meniscus/common/error.hpp"

namespace meniscus::fuzz {
namespace {

namespace acq = meniscus::acquisition;

const std::string kSource = "fuzz-input";

struct Outcome {
  std::vector<acq::FollowedPoint> points;
  std::optional<std::string> error;
};

// The chunking comes from the bytes themselves, so that an input always replays the same way.
std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const char c : bytes) {
    hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  }
  return hash;
}

Outcome parse_whole(std::string_view bytes, const acq::ParseOptions& options) {
  Outcome outcome;
  try {
    const acq::Export document = acq::parse_export(bytes, kSource, options);
    for (std::size_t b = 0; b < document.blocks.size(); ++b) {
      for (const auto& point : document.blocks[b].points) outcome.points.push_back({b, point});
    }
    // What `meniscus ingest` asks of every export next.
    (void)acq::required_annular_channels(document).summary(kSource);
  } catch (const InputError& e) {
    outcome.error = e.what();
  }
  return outcome;
}

// Chunks of 1 to 64 bytes, sizes drawn by a linear congruential generator seeded by `seed`.
Outcome follow_in_chunks(std::string_view bytes, const acq::ParseOptions& options,
                         std::uint64_t seed) {
  Outcome outcome;
  try {
    acq::ExportFollower follower(kSource, options);
    std::uint64_t state = seed;
    for (std::size_t at = 0; at < bytes.size();) {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      const std::size_t size = std::min<std::size_t>(1 + (state >> 58), bytes.size() - at);
      for (auto& point : follower.feed(bytes.substr(at, size))) {
        outcome.points.push_back(std::move(point));
      }
      at += size;
    }
    for (auto& point : follower.finish()) outcome.points.push_back(std::move(point));
  } catch (const InputError& e) {
    outcome.error = e.what();
  }
  return outcome;
}

bool same_value(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0;
}

bool same_point(const acq::FollowedPoint& a, const acq::FollowedPoint& b) {
  const acq::Point& p = a.point;
  const acq::Point& q = b.point;
  if (a.block != b.block || p.line != q.line || p.number != q.number || p.status != q.status ||
      p.marked_invalid != q.marked_invalid || p.quality != q.quality ||
      p.values.size() != q.values.size()) {
    return false;
  }
  for (std::size_t i = 0; i < p.values.size(); ++i) {
    if (!same_value(p.values[i], q.values[i])) return false;
  }
  return true;
}

std::string describe(const Outcome& outcome) {
  return outcome.error ? "error '" + *outcome.error + "'"
                       : std::to_string(outcome.points.size()) + " points";
}

}  // namespace

void fuzz_export(std::string_view bytes, acquisition::ParseOptions options) {
  const std::uint64_t hash = fnv1a(bytes);
  options.accept_truncated = (hash & 1) != 0;
  const Outcome whole = parse_whole(bytes, options);
  const Outcome followed = follow_in_chunks(bytes, options, hash);
  const std::string both =
      "whole file: " + describe(whole) + "; followed in chunks: " + describe(followed);
  require(whole.error.has_value() == followed.error.has_value(),
          "the follower and the whole-file parse disagree on failing: " + both);
  if (whole.error) return;
  require(whole.points.size() == followed.points.size(),
          "the follower gives other points than the whole-file parse: " + both);
  for (std::size_t i = 0; i < whole.points.size(); ++i) {
    require(same_point(whole.points[i], followed.points[i]),
            "point " + std::to_string(i) + " (line " + std::to_string(whole.points[i].point.line) +
                ") differs between the follower and the whole-file parse");
  }
}

}  // namespace meniscus::fuzz

// Randomly damaged exports: each either parses or throws ParseError (never anything else, never
// a crash), and following it in chunks agrees with parsing it whole, points and errors alike.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <optional>
#include <random>

#include "meniscus/acquisition/follower.hpp"
#include "meniscus/acquisition/parse.hpp"
#include "test_support.hpp"

namespace acquisition = meniscus::acquisition;
using namespace acquisition_test;

namespace {

std::string mutate(std::string text, std::mt19937& random) {
  static const std::string pieces[] = {"\t",       "\r\n", ",",         ".",
                                       "[",        "]",    "(invalid)", "7",
                                       "x",        "NaN",  "",          "Interval data:\tTime\r\n",
                                       "\xC2\xB5", "E+"};
  std::uniform_int_distribution<int> kind(0, 3);
  const int edits = 1 + static_cast<int>(random() % 6);
  for (int e = 0; e < edits && !text.empty(); ++e) {
    const std::size_t at = random() % text.size();
    switch (kind(random)) {
      case 0:
        text.replace(at, 1, pieces[random() % std::size(pieces)]);
        break;
      case 1:
        text.erase(at, random() % 200);
        break;
      case 2:
        text.insert(at, text.substr(random() % text.size(), random() % 300));
        break;
      default:
        text.insert(at, pieces[random() % std::size(pieces)]);
        break;
    }
  }
  return text;
}

struct Outcome {
  std::optional<std::string> error;
  std::vector<std::pair<std::size_t, acquisition::Point>> points;
};

Outcome parse_whole(const std::string& bytes) {
  Outcome outcome;
  try {
    const auto parsed = acquisition::parse_export(bytes, "m.csv");
    for (std::size_t b = 0; b < parsed.blocks.size(); ++b) {
      for (const auto& p : parsed.blocks[b].points) outcome.points.emplace_back(b, p);
    }
  } catch (const acquisition::ParseError& e) {
    outcome.error = e.what();
  }
  return outcome;
}

Outcome follow(const std::string& bytes, std::mt19937& random) {
  Outcome outcome;
  try {
    acquisition::ExportFollower follower("m.csv");
    const auto take = [&](std::vector<acquisition::FollowedPoint> points) {
      for (auto& p : points) outcome.points.emplace_back(p.block, std::move(p.point));
    };
    for (std::size_t at = 0; at < bytes.size();) {
      const std::size_t n = std::min<std::size_t>(1 + random() % 300, bytes.size() - at);
      take(follower.feed(std::string_view(bytes).substr(at, n)));
      at += n;
    }
    take(follower.finish());
  } catch (const acquisition::ParseError& e) {
    outcome.error = e.what();
  }
  return outcome;
}

bool same(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

TEST(Mutations, DamagedFilesParseOrFailCleanlyAndFollowingAgrees) {
  const std::string annular = utf16le_to_utf8(read_data("annular-ps500-eps0.03.csv"));
  const std::string rheoplus = read_data("antonpaar_rheoplus_mcr302_amplitude-sweep.txt");
  std::mt19937 random(1234);
  int parsed_ok = 0;
  for (int trial = 0; trial < 150; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const bool utf16 = trial % 3 != 2;
    const std::string text = mutate(trial % 3 == 2 ? rheoplus : annular, random);
    const std::string bytes = utf16 ? utf8_to_utf16le(text) : text;
    const Outcome whole = parse_whole(bytes);
    const Outcome followed = follow(bytes, random);
    if (!whole.error) ++parsed_ok;
    ASSERT_EQ(whole.error.has_value(), followed.error.has_value())
        << whole.error.value_or("") << " | " << followed.error.value_or("");
    if (whole.error) {
      EXPECT_EQ(*whole.error, *followed.error);
      continue;
    }
    ASSERT_EQ(whole.points.size(), followed.points.size());
    for (std::size_t i = 0; i < whole.points.size(); ++i) {
      const auto& [block_a, a] = whole.points[i];
      const auto& [block_b, b] = followed.points[i];
      ASSERT_EQ(block_a, block_b);
      ASSERT_EQ(a.line, b.line);
      ASSERT_EQ(a.values.size(), b.values.size());
      for (std::size_t v = 0; v < a.values.size(); ++v) ASSERT_TRUE(same(a.values[v], b.values[v]));
    }
  }
  EXPECT_GT(parsed_ok, 10);  // the damage is not always fatal
}

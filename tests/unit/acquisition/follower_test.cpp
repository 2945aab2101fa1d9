// Following a file that is still being written: any chunking gives exactly the points of parsing
// the whole file; a partial last line (or an odd UTF-16 byte) is held back until completed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "meniscus/acquisition/follower.hpp"
#include "meniscus/acquisition/parse.hpp"
#include "test_support.hpp"

namespace acquisition = meniscus::acquisition;
using acquisition::FollowedPoint;
using namespace acquisition_test;

namespace {

bool same_value(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_same_point(const acquisition::Point& a, const acquisition::Point& b) {
  EXPECT_EQ(a.line, b.line);
  EXPECT_EQ(a.number, b.number);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.marked_invalid, b.marked_invalid);
  EXPECT_EQ(a.quality, b.quality);
  ASSERT_EQ(a.values.size(), b.values.size());
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    EXPECT_TRUE(same_value(a.values[i], b.values[i])) << "line " << a.line << " value " << i;
  }
}

std::vector<FollowedPoint> follow_in_chunks(const std::string& bytes, const std::string& source,
                                            std::mt19937& random, std::size_t max_chunk,
                                            const acquisition::ParseOptions& options = {}) {
  acquisition::ExportFollower follower(source, options);
  std::uniform_int_distribution<std::size_t> size(1, max_chunk);
  std::vector<FollowedPoint> points;
  for (std::size_t at = 0; at < bytes.size();) {
    const std::size_t n = std::min(size(random), bytes.size() - at);
    for (auto& p : follower.feed(std::string_view(bytes).substr(at, n))) {
      points.push_back(std::move(p));
    }
    at += n;
  }
  for (auto& p : follower.finish()) points.push_back(std::move(p));
  EXPECT_EQ(follower.bytes_fed(), bytes.size());
  return points;
}

void expect_follow_equals_whole(const std::string& bytes, const std::string& source,
                                const acquisition::ParseOptions& options = {}) {
  const auto whole = acquisition::parse_export(bytes, source, options);
  std::vector<FollowedPoint> expected;
  for (std::size_t b = 0; b < whole.blocks.size(); ++b) {
    for (const auto& p : whole.blocks[b].points) expected.push_back({b, p});
  }
  std::mt19937 random(7);
  for (std::size_t max_chunk : {std::size_t{1}, std::size_t{2}, std::size_t{7}, std::size_t{64},
                                std::size_t{1000}, std::size_t{70000}}) {
    SCOPED_TRACE("chunks up to " + std::to_string(max_chunk) + " bytes");
    const auto followed = follow_in_chunks(bytes, source, random, max_chunk, options);
    ASSERT_EQ(followed.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
      ASSERT_EQ(followed[i].block, expected[i].block);
      expect_same_point(followed[i].point, expected[i].point);
    }
  }
}

}  // namespace

TEST(Follower, AnnularLogInRandomChunks) {
  expect_follow_equals_whole(read_data("annular-ps500-eps0.03.csv"), "annular.csv");
}

TEST(Follower, RealFilesInRandomChunks) {
  for (const char* name : {"antonpaar_rheocompass_en_viscosity-curve_utf16.csv",
                           "antonpaar_rheocompass_en_stress-relaxation_utf16.csv",
                           "antonpaar_rheoplus_mcr302_amplitude-sweep.txt"}) {
    SCOPED_TRACE(name);
    expect_follow_equals_whole(read_data(name), name);
  }
}

TEST(Follower, RSpaceWithBadRowsInRandomChunks) {
  std::string text =
      "\xEF\xBB\xBF"
      "Action Name;Time (action)(s);Torque(N m);Gap(mm)\r\n";
  for (int step = 1; step <= 3; ++step) {
    for (int i = 0; i < 40; ++i) {
      text += "Step " + std::to_string(step) + ";" + std::to_string(i) + ",5;0,00" +
              std::to_string(10 + i) + ";9,8" + (i == 13 ? "x" : "") + "\r\n";
    }
  }
  expect_follow_equals_whole(text, "rspace.csv");
}

TEST(Follower, PartialLastLineIsHeldUntilCompleted) {
  const std::string text = utf16le_to_utf8(read_data("annular-ps500-eps0.03.csv"));
  const std::vector<std::string> lines = lines_of(text);
  std::string head;
  for (std::size_t i = 0; i < 40; ++i) head += lines[i] + "\r\n";
  const std::string bytes = utf8_to_utf16le(head + lines[40] + "\r\n");
  const std::string head_bytes = utf8_to_utf16le(head);

  acquisition::ExportFollower follower("annular.csv");
  const auto first = follower.feed(head_bytes);
  ASSERT_EQ(first.size(), 30u);  // lines 11..40
  EXPECT_EQ(first.back().point.line, 40u);
  EXPECT_EQ(follower.current().blocks.size(), 1u);
  EXPECT_TRUE(follower.current().blocks[0].points.empty());  // handed out, not kept

  // Half of line 41, ending on an odd byte: nothing yet.
  const std::string rest = bytes.substr(head_bytes.size());
  const std::size_t half = (rest.size() / 2) | 1;
  EXPECT_EQ(half % 2, 1u);
  EXPECT_TRUE(follower.feed(rest.substr(0, half)).empty());
  // The rest of it: exactly that point.
  const auto second = follower.feed(rest.substr(half));
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].point.line, 41u);
  EXPECT_EQ(second[0].point.number, 31);
}

TEST(Follower, NoPointBeforeTheDecimalSeparatorIsKnown) {
  // Values such as "1,460" cannot tell the separator; the follower waits rather than guess.
  acquisition::ExportFollower follower("r.csv");
  const std::string header = "Action Name;Time (action)(s);Torque(N m)\n";
  EXPECT_TRUE(follower.feed(header + "a;1,460;2,125\n").empty());
  const auto points = follower.finish();  // end of input: the ';' hint decides, comma
  ASSERT_EQ(points.size(), 1u);
  EXPECT_DOUBLE_EQ(points[0].point.values[1], 1.46);
}

TEST(Follower, TruncationIsOnlyJudgedAtTheEnd) {
  const std::string bytes = read_data("annular-ps500-eps0.03.csv");
  acquisition::ExportFollower follower("growing.csv");
  EXPECT_NO_THROW(follower.feed(std::string_view(bytes).substr(0, bytes.size() / 2 + 1)));
  EXPECT_THROW(follower.finish(), acquisition::ParseError);
}

TEST(Follower, RowsWithoutSeparatorsAreNotHeldBack) {
  // Whole numbers read the same with either decimal separator: they flow at once.
  acquisition::ExportFollower follower("r.csv");
  const auto points = follower.feed("Action Name;Time (action)(s);Torque(N m)\na;1;2\na;2;3\n");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_DOUBLE_EQ(points[1].point.values[2], 3.0);
  // A row that depends on the separator waits, and so do the rows behind it.
  EXPECT_TRUE(follower.feed("a;3,460;2,125\na;4;5\n").empty());
  EXPECT_EQ(follower.finish().size(), 2u);
}

TEST(Follower, AFatalErrorSticks) {
  acquisition::ExportFollower follower("bin.dat");
  EXPECT_THROW(follower.feed(std::string("Project:\tx\r\n\0\0\0\r\n", 17)),
               acquisition::ParseError);
  EXPECT_THROW(follower.feed("Test:\ty\r\n"), acquisition::ParseError);
  EXPECT_THROW(follower.finish(), acquisition::ParseError);
}

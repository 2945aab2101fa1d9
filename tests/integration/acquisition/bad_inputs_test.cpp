// Bad inputs through `meniscus acquire` into a daemon: a refused file says where (file, line,
// column) and stores nothing, a file that goes bad while followed leaves an aborted run without
// samples, points with NaN or empty cells are named and skipped (no half point stored), and the
// daemon keeps answering throughout.
#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "acquire_support.hpp"
#include "meniscus/experiment/lab_files.hpp"
#include "test_support.hpp"

namespace meniscus::testing {
namespace {

using acquisition_test::join;
using acquisition_test::lines_of;
using acquisition_test::split;

// The original log's decoded lines (CRLF removed), changed and written back as UTF-16 with a BOM.
std::vector<std::string> log_lines() {
  return lines_of(acquisition_test::utf16le_to_utf8(experiment::read_file_bytes(example_log())));
}
std::string as_rheocompass_file(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += line + "\r\n";
  return acquisition_test::utf8_to_utf16le(text);
}
std::string set_cell(const std::string& line, std::size_t column, const std::string& value) {
  auto cells = split(line, '\t');
  cells.at(column - 1) = value;
  return join(cells, '\t');
}
std::string remove_cell(const std::string& line, std::size_t column) {
  auto cells = split(line, '\t');
  cells.erase(cells.begin() + static_cast<long>(column - 1));
  return join(cells, '\t');
}
std::string swap_cells(const std::string& line, std::size_t a, std::size_t b) {
  auto cells = split(line, '\t');
  std::swap(cells.at(a - 1), cells.at(b - 1));
  return join(cells, '\t');
}

// Interval 3's header is at line 421 (0-based 420), its data rows run to line 543. A new header
// row is inserted before line 481, the rows from there to the end of the interval changed alike.
std::string with_columns_changed_mid_block(
    const std::function<std::string(const std::string&)>& change) {
  const auto lines = log_lines();
  constexpr std::size_t at = 480;
  std::vector<std::string> out(lines.begin(), lines.begin() + at);
  for (std::size_t i = 420; i < 423; ++i) out.push_back(change(lines[i]));
  for (std::size_t i = at; i < lines.size(); ++i)
    out.push_back(i < 543 ? change(lines[i]) : lines[i]);
  return as_rheocompass_file(out);
}

void expect_contains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in:\n" << text;
}

void expect_daemon_answers(Daemon& daemon) {
  EXPECT_TRUE(daemon.running());
  bus::Client client(daemon.client_options());
  EXPECT_NO_THROW(client.ping());
}

TEST(AcquisitionBadInputs, RefusedFilesSayWhereAndStoreNothing) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  const std::string log = experiment::read_file_bytes(example_log());
  std::string garbage(4096, '\0');
  for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = static_cast<char>((i * 7919) % 256);
  std::vector<std::string> no_gap = log_lines();
  for (auto& line : no_gap) {
    if (split(line, '\t').size() == 9) line = remove_cell(line, 6);  // the Gap column
  }
  std::vector<std::string> unknown_unit = log_lines();
  unknown_unit[9] = set_cell(unknown_unit[9], 4, "[furlong]");  // torque's unit, line 10

  struct Bad {
    std::string name;
    std::string bytes;
    std::vector<std::string> said;  // what the message must hold, besides the file's name
  };
  const std::vector<Bad> bad = {
      {"truncated.csv", log.substr(0, log.size() / 2 + 1), {"truncated.csv:522:", "truncated"}},
      {"garbage.csv", garbage, {"garbage.csv:1:52:", "not a text export"}},
      {"no-gap.csv", as_rheocompass_file(no_gap), {"no-gap.csv:7 ", "missing gap"}},
      {"rspace-no-gap.csv",
       "Action Name;Time (action)(s);Torque(N m);Normal force(N);Angular displacement(rad)\n"
       "step 1;0.5;0.01;2.9;0.1\nstep 1;1.0;0.01;2.9;0.2\n",
       {"rspace-no-gap.csv:2 ", "missing gap", "cannot be derived"}},
      {"unknown-unit.csv",
       as_rheocompass_file(unknown_unit),
       {"unknown-unit.csv:10:4:", "unknown unit 'furlong'", "'Torque'"}},
      {"rspace-unknown-unit.csv",
       "Action Name;Time (action)(s);Torque(furlong m);Normal force(N);Gap(mm);"
       "Angular displacement(rad)\nstep 1;0.5;0.01;2.9;9.8;0.1\n",
       {"rspace-unknown-unit.csv:1:3:", "unknown unit 'furlong m'"}},
      // The columns change inside interval 3 and the new header has no Gap.
      {"columns-changed.csv",
       with_columns_changed_mid_block([](const std::string& line) { return remove_cell(line, 6); }),
       {"columns-changed.csv:481:1:", "the columns change here", "columns-changed.csv:481 ",
        "missing gap"}},
  };
  for (const auto& [name, bytes, said] : bad) {
    SCOPED_TRACE(name);
    write_file(dir.path() / name, bytes);
    const auto result = acquire(daemon, dir.path() / name);
    EXPECT_EQ(result.exit_code, 2) << result.out << result.err;
    EXPECT_TRUE(result.out.empty()) << result.out;
    for (const auto& part : said) expect_contains(result.err, part);
    EXPECT_FALSE(std::filesystem::exists(dir.path() / (name + ".outbox")));
    expect_daemon_answers(daemon);
  }
  for (const char* table :
       {"experiment_runs", "run_blocks", "raw_samples", "derived_samples", "steady_states"}) {
    EXPECT_EQ(count(daemon.db_path(), std::string("SELECT COUNT(*) FROM ") + table), 0) << table;
  }
}

TEST(AcquisitionBadInputs, NaNAndEmptyCellsAreNamedAndTheirPointsSkipped) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  std::vector<std::string> lines = log_lines();
  lines[14] = set_cell(lines[14], 4, "NaN");  // line 15: torque
  lines[15] = set_cell(lines[15], 6, "");     // line 16: gap
  write_file(dir.path() / "nan.csv", as_rheocompass_file(lines));
  const auto result = acquire(daemon, dir.path() / "nan.csv");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  expect_contains(result.err, "nan.csv:15:4: warning: missing value in 'Torque'");
  expect_contains(result.err, "nan.csv:16:6: warning: missing value in 'Gap'");
  expect_contains(result.err, "nan.csv:15: point skipped: no torque value");
  expect_contains(result.err, "nan.csv:16: point skipped: no gap value");
  expect_contains(result.err, "2 points skipped");

  const auto steady = run_steady(client, std::stoull(result.out));
  EXPECT_EQ(steady.run().state(), v1::RUN_STATE_FINISHED);
  EXPECT_EQ(steady.run().points(), 1001u);
  // No half point: every stored sample has every channel, and the two lines are not there.
  EXPECT_EQ(count(daemon.db_path(),
                  "SELECT COUNT(*) FROM raw_samples WHERE torque_nm IS NULL OR gap_m IS NULL OR "
                  "normal_force_n IS NULL OR rotation_rad_s IS NULL"),
            0);
  EXPECT_EQ(
      count(daemon.db_path(), "SELECT COUNT(*) FROM raw_samples WHERE source_line IN (15, 16)"), 0);
  EXPECT_EQ(count(daemon.db_path(), "SELECT COUNT(*) FROM derived_samples"), 1001);
  expect_blocks_match_truth(steady);
  expect_daemon_answers(daemon);
}

TEST(AcquisitionBadInputs, ColumnsReorderedMidBlockGoIntoANewBlockWithEveryPoint) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  // Interval 3 swaps its Normal Force and Gap columns at line 481: still every channel.
  write_file(dir.path() / "reordered.csv",
             with_columns_changed_mid_block(
                 [](const std::string& line) { return swap_cells(line, 5, 6); }));
  const auto result = acquire(daemon, dir.path() / "reordered.csv");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  expect_contains(result.err, "reordered.csv:481:1: error:");
  expect_contains(result.err, "the columns change here; the rows below go into a new block");

  const auto steady = run_steady(client, std::stoull(result.out));
  EXPECT_EQ(steady.run().points(), 1003u);
  EXPECT_EQ(count(daemon.db_path(), "SELECT COUNT(DISTINCT seq) FROM raw_samples"), 1003);
  // The split interval's two parts are each read with their own header: both are step 3.
  const auto truth = truth_steps();
  const std::vector<int> step_of_block = {0, 1, 2, 2, 3, 4, 5, 6};
  ASSERT_EQ(steady.blocks_size(), static_cast<int>(step_of_block.size()));
  expect_contains(steady.blocks(3).block_name(), "(columns changed at line 481)");
  for (int b = 0; b < steady.blocks_size(); ++b) {
    SCOPED_TRACE(b);
    ASSERT_TRUE(steady.blocks(b).has_steady()) << steady.blocks(b).note();
    expect_matches_truth(steady.blocks(b).steady(), truth[step_of_block[b]]);
  }
  expect_daemon_answers(daemon);
}

TEST(AcquisitionBadInputs, AFollowedFileThatGoesBadLeavesAnAbortedRunWithoutSamples) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  const auto lines = log_lines();
  // The first two intervals now; interval 3 (line 420 on) later, with an unknown torque unit.
  const std::vector<std::string> first(lines.begin(), lines.begin() + 419);
  const std::string path = (dir.path() / "growing.csv").string();
  write_file(path, as_rheocompass_file(first));
  CommandResult result;
  std::thread follow([&] { result = acquire(daemon, path, {"--follow", "--idle-timeout", "20"}); });
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  std::int64_t stored = 0;
  while (std::chrono::steady_clock::now() < deadline && stored < 20) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    try {
      stored = count(daemon.db_path(), "SELECT COUNT(*) FROM raw_samples");
    } catch (const std::exception&) {
      stored = 0;  // the schema may not be there yet
    }
  }
  std::string rest;
  for (std::size_t i = 419; i < 440; ++i) {
    rest += (i == 422 ? set_cell(lines[i], 4, "[furlong]") : lines[i]) + "\r\n";  // line 423
  }
  const std::string rest_utf16 = acquisition_test::utf8_to_utf16le(rest).substr(2);  // no BOM
  std::ofstream(path, std::ios::binary | std::ios::app) << rest_utf16;
  follow.join();
  ASSERT_GE(stored, 20) << "no samples arrived within 30 s";

  EXPECT_EQ(result.exit_code, 2) << result.out << result.err;
  expect_contains(result.err, "growing.csv:423:4:");
  expect_contains(result.err, "unknown unit 'furlong'");
  EXPECT_FALSE(std::filesystem::exists(path + ".outbox"));
  v1::Request list;
  list.mutable_list_runs();
  const v1::Reply runs = client.call(list);
  ASSERT_EQ(runs.list_runs().runs_size(), 1);
  EXPECT_EQ(runs.list_runs().runs(0).state(), v1::RUN_STATE_ABORTED);
  expect_contains(runs.list_runs().runs(0).message(), "furlong");
  for (const char* table : {"run_blocks", "raw_samples", "derived_samples", "steady_states"}) {
    EXPECT_EQ(count(daemon.db_path(), std::string("SELECT COUNT(*) FROM ") + table), 0) << table;
  }
  expect_daemon_answers(daemon);
}

}  // namespace
}  // namespace meniscus::testing

// The annular log rewritten in other layouts (rSpace with ';' and decimal comma, French
// RheoCompass, torque in µN·m) and acquired into a daemon: the stored steady states are the
// truth's, as for the original file.
#include <gtest/gtest.h>

#include <cmath>

#include "acquire_support.hpp"
#include "test_support.hpp"

namespace meniscus::testing {
namespace {

struct Layout {
  std::string file;
  std::string bytes;
  std::string format;
  // The same points with the same instrument flags as the original: the same steady states
  // to rounding (rSpace has no flag for a point marked invalid, so its windows hold a few more).
  bool same_points_as_original = true;
};

std::vector<Layout> layouts() {
  using namespace acquisition_test;
  const AnnularLog log = read_annular_log();
  return {
      {"rspace-semicolon-comma.csv", write_rspace(log, ';', ',', false), "rspace", false},
      {"annulaire-fr.csv", utf8_to_utf16le(write_rheocompass(log, french_rheocompass())),
       "rheocompass"},
      {"annular-torque-uNm.csv",
       utf8_to_utf16le(write_rheocompass(with_torque_in_micro_newton_metres(log), {})),
       "rheocompass"},
  };
}

void expect_near_relative(double actual, double expected, const char* what) {
  EXPECT_NEAR(actual, expected, 1e-9 * std::abs(expected)) << what;
}

std::uint64_t acquired_run(const Daemon& daemon, const std::filesystem::path& file) {
  const auto result = acquire(daemon, file);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  return result.exit_code == 0 ? std::stoull(result.out) : 0;
}

TEST(AcquisitionLayouts, OtherLayoutsThroughTheDaemonGiveTheTruthsSteadyStates) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  const auto truth = truth_steps();
  const auto original = run_steady(client, acquired_run(daemon, example_log()));
  ASSERT_EQ(original.blocks_size(), static_cast<int>(truth.size()));

  for (const Layout& layout : layouts()) {
    SCOPED_TRACE(layout.file);
    write_file(dir.path() / layout.file, layout.bytes);
    const std::uint64_t run_id = acquired_run(daemon, dir.path() / layout.file);
    ASSERT_NE(run_id, 0u);
    const auto steady = run_steady(client, run_id);
    EXPECT_EQ(steady.run().state(), v1::RUN_STATE_FINISHED);
    EXPECT_EQ(steady.run().format(), layout.format);
    EXPECT_EQ(steady.run().points(), 1003u);
    ASSERT_EQ(steady.blocks_size(), static_cast<int>(truth.size()));
    for (int b = 0; b < steady.blocks_size(); ++b) {
      SCOPED_TRACE(b);
      ASSERT_TRUE(steady.blocks(b).has_steady()) << steady.blocks(b).note();
      const v1::SteadyState& s = steady.blocks(b).steady();
      expect_matches_truth(s, truth[b]);
      if (!layout.same_points_as_original) continue;
      const v1::SteadyState& o = original.blocks(b).steady();
      EXPECT_EQ(s.samples(), o.samples());
      expect_near_relative(s.mu_eff(), o.mu_eff(), "mu_eff");
      expect_near_relative(s.solid_fraction(), o.solid_fraction(), "solid_fraction");
      expect_near_relative(s.inertial_number(), o.inertial_number(), "inertial_number");
      expect_near_relative(s.reduced_pressure(), o.reduced_pressure(), "reduced_pressure");
    }
  }
  EXPECT_EQ(count(daemon.db_path(), "SELECT COUNT(*) FROM raw_samples"), 4 * 1003);
}

}  // namespace
}  // namespace meniscus::testing

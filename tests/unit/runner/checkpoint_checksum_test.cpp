// A checkpoint ends with a BLAKE2b checksum: one damaged on disk or in the database (100 bytes
// overwritten, cut short) is refused as corrupt before any step, instead of loading and failing
// later as a numerical failure. Checkpoints of the previous format, which have no checksum, still
// resume, to the same result.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "meniscus/common/error.hpp"
#include "meniscus/runner/runner.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "support/input_error.hpp"

namespace meniscus {
namespace {

v1::Scene small_scene() {
  return scene::load_scene_file(RUNNER_TEST_SCENES_DIR "/small-dry.json");
}

// The checkpoint of the small scene stopped after 200 sheared steps.
const std::string& checkpoint() {
  static const std::string bytes = [] {
    std::optional<std::string> saved;
    runner::RunOptions stop;
    stop.stop_after_steps = 200;
    stop.on_checkpoint = [&](const std::string& b) { saved = b; };
    (void)runner::run_scene(small_scene(), stop);
    return saved.value_or("");
  }();
  return bytes;
}

runner::RunResult resume_from(const std::string& bytes) {
  runner::RunOptions resume;
  resume.resume_from = bytes;
  return runner::run_scene(small_scene(), resume);
}

std::string resume_error(const std::string& bytes) {
  const auto error = test_support::input_error_of([&] { (void)resume_from(bytes); });
  if (!error) return "no error";
  EXPECT_EQ(error->field(), "checkpoint");
  return error->what();
}

std::string overwritten(std::string bytes, std::size_t at, std::size_t count) {
  for (std::size_t i = at; i < at + count && i < bytes.size(); ++i) bytes[i] = '\xab';
  return bytes;
}

TEST(CheckpointChecksum, HundredBytesOverwrittenAreReportedAsCorrupt) {
  const std::string& good = checkpoint();
  ASSERT_GT(good.size(), 1000u);
  for (std::size_t at : {good.size() / 3, good.size() / 2, good.size() - 140}) {
    SCOPED_TRACE(at);
    EXPECT_EQ(resume_error(overwritten(good, at, 100)),
              "checkpoint: corrupt: its checksum does not match its contents");
  }
}

TEST(CheckpointChecksum, ADamagedChecksumOrACutCheckpointIsCorrupt) {
  const std::string& good = checkpoint();
  EXPECT_EQ(resume_error(overwritten(good, good.size() - 10, 10)),
            "checkpoint: corrupt: its checksum does not match its contents");
  EXPECT_EQ(resume_error(good.substr(0, good.size() - 1)),
            "checkpoint: corrupt: its checksum does not match its contents");
  EXPECT_EQ(resume_error(good.substr(0, 20)), "checkpoint: not a run checkpoint, or a corrupt one");
}

TEST(CheckpointChecksum, DamageAtTheStartIsNotARunCheckpoint) {
  EXPECT_EQ(resume_error(overwritten(checkpoint(), 0, 100)),
            "checkpoint: not a run checkpoint, or a corrupt one");
  EXPECT_EQ(resume_error(""), "checkpoint: not a run checkpoint, or a corrupt one");
  EXPECT_EQ(resume_error("PK\x03\x04 a zip file"),
            "checkpoint: not a run checkpoint, or a corrupt one");
}

// The same checkpoint as format v2 wrote it: magic v2, no morphology samples (v4's field, an
// empty vector's 8-byte count just before the engine's bytes) and no checksum at the end.
std::string as_version_2(const std::string& v4) {
  const std::string magic = "meniscus-run-checkpoint-v4";
  EXPECT_EQ(v4.substr(8, magic.size()), magic);
  // The engine's bytes: their length, then their own tag (its length first).
  const std::size_t engine_tag = v4.find("meniscus-engine-checkpoint-v1");
  EXPECT_NE(engine_tag, std::string::npos);
  const std::size_t morphology_count = engine_tag - 8 - 8 - 8;
  EXPECT_EQ(v4.substr(morphology_count, 8), std::string(8, '\0'));
  std::string v2 = v4.substr(0, morphology_count) +
                   v4.substr(morphology_count + 8, v4.size() - 8 - 32 - morphology_count - 8);
  v2[8 + magic.size() - 1] = '2';
  return v2;
}

TEST(CheckpointChecksum, ACheckpointWithoutChecksumStillResumesToTheSameResult) {
  const runner::RunResult from_v4 = resume_from(checkpoint());
  const runner::RunResult from_v2 = resume_from(as_version_2(checkpoint()));
  ASSERT_EQ(from_v4.summary.status(), "ok");
  ASSERT_EQ(from_v2.summary.status(), "ok");
  ASSERT_EQ(from_v2.series.size(), from_v4.series.size());
  for (std::size_t i = 0; i < from_v4.series.size(); ++i)
    EXPECT_EQ(from_v2.series[i].mu_eff, from_v4.series[i].mu_eff) << "row " << i;
  EXPECT_EQ(from_v2.summary.mu_eff(), from_v4.summary.mu_eff());
}

}  // namespace
}  // namespace meniscus

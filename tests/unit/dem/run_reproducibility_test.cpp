// Whole runs through run_scene: the thread count does not change a single bit of the result
// (forces are summed in a fixed order), and a run stopped at step k and resumed from its
// checkpoint ends exactly as one that was never stopped (issue 2).
#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>
#include <gtest/gtest.h>

#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "meniscus/common/error.hpp"
#include "meniscus/runner/runner.hpp"
#include "meniscus/scene/scene_io.hpp"

namespace meniscus {
namespace {

using runner::RunOptions;
using runner::RunResult;
using runner::SeriesRow;

// 150 grains, I = 0.05, strain 0.3, sampled every 0.01 (30 rows).
v1::Scene small_scene() {
  return scene::load_scene_file(DEM_TEST_SCENES_DIR "/small-dry.json");
}

// Bitwise equality of two rows (NaN-safe, and -0 != +0: determinism means the same bits).
bool same_bits(const SeriesRow& a, const SeriesRow& b) {
  const double fa[] = {a.strain,           a.time_s,
                       a.mu_eff,           a.solid_fraction,
                       a.coordination,     a.normal_stress_pa,
                       a.shear_stress_pa,  a.cell_height_m,
                       a.kinetic_energy_j, a.max_overlap_over_d};
  const double fb[] = {b.strain,           b.time_s,
                       b.mu_eff,           b.solid_fraction,
                       b.coordination,     b.normal_stress_pa,
                       b.shear_stress_pa,  b.cell_height_m,
                       b.kinetic_energy_j, b.max_overlap_over_d};
  return std::memcmp(fa, fb, sizeof fa) == 0;
}

void expect_same_series(const std::vector<SeriesRow>& a, const std::vector<SeriesRow>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(same_bits(a[i], b[i]))
        << "row " << i << ": strain " << a[i].strain << " vs " << b[i].strain << ", mu_eff "
        << a[i].mu_eff << " vs " << b[i].mu_eff << ", phi " << a[i].solid_fraction << " vs "
        << b[i].solid_fraction;
  }
}

// Every field of the summary except the ones that measure the machine (wall and CPU time,
// speed) and the thread count: compared through protobuf reflection, so a field added later is
// covered automatically.
void expect_same_physics(const v1::Summary& a, const v1::Summary& b, bool same_threads) {
  const auto* descriptor = v1::Summary::descriptor();
  const auto* reflection = v1::Summary::GetReflection();
  for (int f = 0; f < descriptor->field_count(); ++f) {
    const auto* field = descriptor->field(f);
    const std::string& name = field->name();
    if (name == "wall_s" || name == "cpu_s" || name == "particle_steps_per_s" ||
        name == "prep_wall_s" || (!same_threads && name == "threads"))
      continue;
    if (field->is_repeated()) {
      ASSERT_EQ(reflection->FieldSize(a, field), reflection->FieldSize(b, field)) << name;
      for (int k = 0; k < reflection->FieldSize(a, field); ++k)
        EXPECT_EQ(reflection->GetRepeatedString(a, field, k),
                  reflection->GetRepeatedString(b, field, k))
            << name;
      continue;
    }
    if (field->has_presence()) {
      ASSERT_EQ(reflection->HasField(a, field), reflection->HasField(b, field)) << name;
    }
    switch (field->cpp_type()) {
      case google::protobuf::FieldDescriptor::CPPTYPE_DOUBLE: {
        const double x = reflection->GetDouble(a, field), y = reflection->GetDouble(b, field);
        EXPECT_EQ(std::memcmp(&x, &y, sizeof x), 0) << name << ": " << x << " vs " << y;
        break;
      }
      case google::protobuf::FieldDescriptor::CPPTYPE_UINT32:
        EXPECT_EQ(reflection->GetUInt32(a, field), reflection->GetUInt32(b, field)) << name;
        break;
      case google::protobuf::FieldDescriptor::CPPTYPE_BOOL:
        EXPECT_EQ(reflection->GetBool(a, field), reflection->GetBool(b, field)) << name;
        break;
      case google::protobuf::FieldDescriptor::CPPTYPE_STRING:
        EXPECT_EQ(reflection->GetString(a, field), reflection->GetString(b, field)) << name;
        break;
      case google::protobuf::FieldDescriptor::CPPTYPE_MESSAGE:  // morphology: bytes alike
        EXPECT_EQ(reflection->GetMessage(a, field).SerializeAsString(),
                  reflection->GetMessage(b, field).SerializeAsString())
            << name;
        break;
      default:
        ADD_FAILURE() << "summary field " << name << " of a type this test does not compare";
    }
  }
}

RunResult run(const v1::Scene& scene, int threads) {
  RunOptions options;
  options.threads = threads;
  return runner::run_scene(scene, options);
}

// The uninterrupted single-thread run of the scene as written.
const RunResult& reference_run() {
  static const RunResult result = run(small_scene(), 1);
  return result;
}

TEST(RunReproducibility, OneAndTwoThreadsGiveBitwiseIdenticalSeries) {
  // Shortened (a 2-thread run on a loaded 2-core machine is slow): preparation capped at 1.5 t_i,
  // strain 0.05, still 5 samples and thousands of steps with contacts forming and breaking.
  // EngineDeterminism covers a fully jammed sheared state.
  v1::Scene scene = small_scene();
  scene.mutable_preparation()->set_max_time_over_inertial(1.5);
  scene.mutable_run()->set_strain(0.05);
  const RunResult one = run(scene, 1);
  const RunResult two = run(scene, 2);
  ASSERT_EQ(one.summary.status(), "ok");
  ASSERT_EQ(two.summary.status(), "ok");
  ASSERT_GE(one.series.size(), 5u);
  EXPECT_GT(one.summary.coordination(), 0.0);  // grains collide (a loose, compressing state)
  expect_same_series(one.series, two.series);
  expect_same_physics(one.summary, two.summary, /*same_threads=*/false);
}

// The energy audit books a run, it does not change it: its one-pair evaluator (and, on two
// threads, its gather) sums the contacts and the bridges in the batches' order. A wet scene, so
// that bridges apart form and break.
TEST(RunReproducibility, TheEnergyAuditLeavesAWetRunBitwiseUnchanged) {
  v1::Scene scene = scene::load_scene_file(DEM_TEST_SCENES_DIR "/small-wet.json");
  scene.mutable_preparation()->set_max_time_over_inertial(1.5);
  scene.mutable_run()->set_strain(0.05);
  const RunResult plain = run(scene, 1);
  RunOptions audited;
  audited.threads = 2;
  audited.energy_audit = true;
  const RunResult booked = runner::run_scene(scene, audited);
  ASSERT_EQ(plain.summary.status(), "ok");
  ASSERT_EQ(booked.summary.status(), "ok");
  ASSERT_GE(plain.series.size(), 5u);
  expect_same_series(plain.series, booked.series);
}

void expect_resumed_equals_whole(const v1::Scene& scene, const RunResult& whole) {
  ASSERT_EQ(whole.summary.status(), "ok");
  const std::uint64_t total = static_cast<std::uint64_t>(whole.summary.steps());
  // Stop away from a sample boundary (and from the adaptive chunking's round numbers).
  const std::uint64_t k = total * 4 / 9 + 7;

  std::optional<std::string> checkpoint;
  RunOptions stop;
  stop.threads = 1;
  stop.stop_after_steps = k;
  stop.on_checkpoint = [&](const std::string& bytes) { checkpoint = bytes; };
  const RunResult first = runner::run_scene(scene, stop);
  ASSERT_EQ(first.summary.status(), "suspended");
  ASSERT_TRUE(checkpoint.has_value());
  EXPECT_EQ(static_cast<std::uint64_t>(first.summary.steps()), k);
  ASSERT_LT(first.series.size(), whole.series.size());

  RunOptions resume;
  resume.threads = 1;
  resume.resume_from = *checkpoint;
  const RunResult second = runner::run_scene(scene, resume);
  ASSERT_EQ(second.summary.status(), "ok");
  expect_same_series(whole.series, second.series);
  expect_same_physics(whole.summary, second.summary, /*same_threads=*/true);
  // Spelled out, the fields the brief names.
  EXPECT_EQ(second.summary.mu_eff(), whole.summary.mu_eff());
  EXPECT_EQ(second.summary.solid_fraction(), whole.summary.solid_fraction());
  EXPECT_EQ(second.summary.mu_eff_err(), whole.summary.mu_eff_err());
  EXPECT_EQ(second.summary.coordination(), whole.summary.coordination());
  EXPECT_EQ(second.summary.steps(), whole.summary.steps());
  EXPECT_EQ(second.summary.strain(), whole.summary.strain());
}

// The scene starts denser than jamming (initial_solid_fraction 0.5: grains placed with overlaps).
TEST(RunReproducibility, StoppedAndResumedRunEqualsUninterruptedRun) {
  expect_resumed_equals_whole(small_scene(), reference_run());
}

// The same from the default loose start (0.3, no initial overlap).
TEST(RunReproducibility, StoppedAndResumedRunFromALooseStartEqualsUninterruptedRun) {
  v1::Scene scene = small_scene();
  scene.mutable_preparation()->clear_initial_solid_fraction();
  scene.mutable_preparation()->clear_max_time_over_inertial();
  expect_resumed_equals_whole(scene, run(scene, 1));
}

TEST(RunReproducibility, CheckpointOfAnotherSceneIsRefused) {
  std::optional<std::string> checkpoint;
  RunOptions stop;
  stop.stop_after_steps = 50;
  stop.on_checkpoint = [&](const std::string& bytes) { checkpoint = bytes; };
  (void)runner::run_scene(small_scene(), stop);
  ASSERT_TRUE(checkpoint.has_value());
  v1::Scene other = small_scene();
  other.mutable_run()->set_seed(4);
  RunOptions resume;
  resume.resume_from = *checkpoint;
  EXPECT_THROW((void)runner::run_scene(other, resume), InputError);
}

}  // namespace
}  // namespace meniscus

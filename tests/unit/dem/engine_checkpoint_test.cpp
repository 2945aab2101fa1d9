// Engine::save() / load(): "load() of those bytes into an engine made from the same params
// continues the same trajectory bit for bit" (engine.hpp), whatever packing the receiving engine
// was constructed from (a resumed run builds its engine from a fresh random packing first).
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <string>

#include "meniscus/common/error.hpp"
#include "meniscus/dem/engine.hpp"
#include "meniscus/dem/packing.hpp"
#include "meniscus/scene/derive.hpp"
#include "meniscus/scene/scene_io.hpp"

namespace meniscus::dem {
namespace {

scene::RunPlan small_plan(const char* file = "small-dry.json") {
  return scene::plan_run(scene::load_scene_file(std::string(DEM_TEST_SCENES_DIR "/") + file), 1);
}

template <typename T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expect_same_state(const Engine& a, const Engine& b) {
  EXPECT_EQ(a.clock().step, b.clock().step);
  EXPECT_EQ(std::memcmp(&a.clock().strain, &b.clock().strain, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&a.box(), &b.box(), sizeof(ShearBox)), 0);
  EXPECT_TRUE(same_bytes(a.particles().id, b.particles().id));
  EXPECT_TRUE(same_bytes(a.particles().position, b.particles().position));
  EXPECT_TRUE(same_bytes(a.particles().velocity, b.particles().velocity));
  EXPECT_TRUE(same_bytes(a.particles().angular_velocity, b.particles().angular_velocity));
  EXPECT_TRUE(a.save() == b.save()) << "the complete saved states differ";
}

// A sheared engine prepared from a loose (non-overlapping) start, saved after some shear.
struct Saved {
  std::unique_ptr<Engine> engine;
  std::string bytes;
};
Saved sheared_and_saved(const scene::RunPlan& plan) {
  Packing loose = random_packing(plan.engine.grains, 0.3, plan.seed);
  Saved s;
  s.engine = make_engine(plan.engine, std::move(loose.grains), loose.box);
  s.engine->advance(3000);  // preparation: compression towards sigma_n
  s.engine->set_phase(Phase::kShear);
  s.engine->set_shear_rate(plan.shear_rate_per_s);
  s.engine->advance(1000);
  s.bytes = s.engine->save();
  return s;
}

// Prepared on one thread from a start denser than jamming, then sheared a little.
std::unique_ptr<Engine> dense_and_sheared(const scene::RunPlan& plan) {
  Packing dense = random_packing(plan.engine.grains, 0.5, plan.seed);
  auto engine = make_engine(plan.engine, std::move(dense.grains), dense.box);
  engine->advance(15000);  // ~5.6 t_i of preparation: jammed at about sigma_n
  engine->set_phase(Phase::kShear);
  engine->set_shear_rate(plan.shear_rate_per_s);
  engine->advance(500);
  return engine;
}

// An engine of `plan` on `threads` threads that continues from the saved `bytes`. Built from the
// same seed, so with the same radii as the saved state; loose, so without initial overlap.
std::unique_ptr<Engine> restored_on(scene::RunPlan plan, int threads, const std::string& bytes) {
  plan.engine.integration.threads = threads;
  Packing loose = random_packing(plan.engine.grains, 0.3, plan.seed);
  auto engine = make_engine(plan.engine, std::move(loose.grains), loose.box);
  engine->load(bytes);
  return engine;
}

TEST(EngineCheckpoint, LoadContinuesTheSameTrajectoryBitForBit) {
  const scene::RunPlan plan = small_plan();
  Saved a = sheared_and_saved(plan);
  Packing other = random_packing(plan.engine.grains, 0.3, plan.seed + 1);
  auto b = make_engine(plan.engine, std::move(other.grains), other.box);
  b->load(a.bytes);
  {
    SCOPED_TRACE("right after load()");
    expect_same_state(*a.engine, *b);
  }
  a.engine->advance(2000);
  b->advance(2000);
  SCOPED_TRACE("2000 steps after load()");
  expect_same_state(*a.engine, *b);
}

// The receiving engine is built from a packing denser than jamming (preparation
// initial_solid_fraction > 0.35 places grains with overlaps, some deeper than a radius): the
// loaded state has no such overlap, so continuing must not fail.
TEST(EngineCheckpoint, LoadIntoAnEngineBuiltFromAnOverlappingPackingContinues) {
  const scene::RunPlan plan = small_plan();
  Saved a = sheared_and_saved(plan);
  Packing dense = random_packing(plan.engine.grains, 0.6, plan.seed);
  auto b = make_engine(plan.engine, std::move(dense.grains), dense.box);
  b->load(a.bytes);
  a.engine->advance(2000);
  ASSERT_NO_THROW(b->advance(2000));
  SCOPED_TRACE("2000 steps after load()");
  expect_same_state(*a.engine, *b);
}

// Determinism in a dense sheared state (issue 2: "deterministic for a fixed thread count"; the
// design sums forces in a fixed order, so 1 and 2 threads agree bit for bit): prepared on one
// thread from a start denser than jamming, then continued on 1 and on 2 threads.
TEST(EngineDeterminism, DenseShearedStateEvolvesIdenticallyOnOneAndTwoThreads) {
  const scene::RunPlan plan = small_plan();
  auto prepared = dense_and_sheared(plan);
  ASSERT_GT(prepared->measure().coordination, 3.0);  // a contact network, not a gas
  const std::string bytes = prepared->save();

  std::unique_ptr<Engine> runs[2];
  for (int t = 0; t < 2; ++t) runs[t] = restored_on(plan, t + 1, bytes);
  // The one-thread engine in one call, the two-thread one in pieces: a run of steps on a team
  // must carry nothing between calls that one thread does not.
  runs[0]->advance(3000);
  for (const std::uint64_t piece : {1, 999, 2000}) runs[1]->advance(piece);
  expect_same_state(*runs[0], *runs[1]);
  EXPECT_GT(runs[0]->clock().strain, 0.05);
}

// A step far above the stability bound must end in a NumericalError, not a crash, also when the
// error is raised on a team of threads (the step's serial end runs inside the parallel region),
// and at the same step with the same message on 1 and 2 threads.
TEST(EngineDeterminism, TooLargeAStepFailsTheSameWayOnOneAndTwoThreads) {
  const scene::RunPlan plan = small_plan();
  Saved saved = sheared_and_saved(plan);
  std::string messages[2];
  for (int t = 0; t < 2; ++t) {
    scene::RunPlan p = plan;
    p.engine.integration.timestep_s *= 50;
    auto engine = restored_on(p, t + 1, saved.bytes);
    try {
      engine->advance(20000);
      ADD_FAILURE() << t + 1 << " thread(s): 20000 steps of 50x the stable step did not fail";
    } catch (const NumericalError& e) {
      messages[t] = e.what();
    }
  }
  EXPECT_NE(messages[0].find("overlap exceeded"), std::string::npos) << messages[0];
  EXPECT_EQ(messages[0], messages[1]);
}

// Wet: the bridges (history flag "bonded", which persists while grains are apart) are part of
// the saved state. Prepared on one thread, saved, restored into a 1-thread and a 2-thread engine:
// both continue exactly as the original.
TEST(EngineCheckpoint, WetStateWithBridgesContinuesBitForBitOnOneAndTwoThreads) {
  const scene::RunPlan plan = small_plan("small-wet.json");
  ASSERT_TRUE(plan.engine.effects.has<Capillary>());
  auto original = dense_and_sheared(plan);
  const Measurement m = original->measure();
  ASSERT_GT(m.bridges_per_grain, m.coordination);  // some bridges are stretched, not in contact
  const std::string bytes = original->save();
  std::unique_ptr<Engine> restored[2];
  for (int t = 0; t < 2; ++t) {
    restored[t] = restored_on(plan, t + 1, bytes);
    restored[t]->advance(2000);
  }
  original->advance(2000);
  {
    SCOPED_TRACE("1 thread");
    expect_same_state(*original, *restored[0]);
  }
  SCOPED_TRACE("2 threads");
  expect_same_state(*original, *restored[1]);
}

}  // namespace
}  // namespace meniscus::dem

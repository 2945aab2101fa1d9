// Cost and error models in the database: a saved model reads back whole, the newest is the
// active one, a resent save stores nothing, jobs record the model that resolved them, and a file
// from before the table existed opens and keeps its jobs.
#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include "meniscus/storage/accuracy_model_store.hpp"
#include "meniscus/storage/job_store.hpp"
#include "meniscus/storage/schema.hpp"
#include "old_database.hpp"
#include "temp_database.hpp"

namespace meniscus::storage {
namespace {

using google::protobuf::util::MessageDifferencer;

v1::CostAndErrorModel model_with_cost(double cpu_s_per_particle_step) {
  v1::CostAndErrorModel m;
  m.set_source("a study of today");
  m.set_cpu_s_per_particle_step(cpu_s_per_particle_step);
  m.set_capillary_cost_factor(1.3);
  m.mutable_mu_eff()->set_statistics(0.61);
  m.mutable_mu_eff()->set_finite_size(3.7);
  m.mutable_solid_fraction()->set_stiffness(5);
  m.set_margin(0.8);
  m.set_max_strain_extension(3);
  return m;
}

NewAccuracyModel new_model(const std::string& name, double cost, std::string request_id = {}) {
  NewAccuracyModel row;
  row.request_id = std::move(request_id);
  row.client = "tester@host";
  row.name = name;
  row.origin = "/studies/" + name;
  row.fitted_on = {"examples/scenes/study-dry-i0.01.json", "examples/scenes/study-wet-i0.01.json"};
  row.model = model_with_cost(cost);
  return row;
}

std::int64_t count_rows(Database& db, const std::string& table) {
  Statement count = db.prepare("SELECT count(*) FROM " + table);
  count.step();
  return count.column_int(0);
}

TEST(AccuracyModelStore, ASavedModelReadsBackWhole) {
  testing::TempDatabase temp;
  Database db = open_and_migrate(temp.path());
  AccuracyModelStore store(db);
  EXPECT_FALSE(store.active().has_value());
  EXPECT_TRUE(store.list(10).empty());

  const SavedAccuracyModel saved = store.save(new_model("dry study", 1.5e-6));
  EXPECT_FALSE(saved.duplicate);
  EXPECT_GT(saved.stored.id(), 0u);
  EXPECT_TRUE(saved.stored.active());
  const auto found = store.find(saved.stored.id());
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->name(), "dry study");
  EXPECT_EQ(found->origin(), "/studies/dry study");
  EXPECT_EQ(found->client(), "tester@host");
  ASSERT_EQ(found->fitted_on_size(), 2);
  EXPECT_EQ(found->fitted_on(1), "examples/scenes/study-wet-i0.01.json");
  EXPECT_GT(found->created_unix_ms(), 0);
  EXPECT_TRUE(MessageDifferencer::Equals(found->model(), model_with_cost(1.5e-6)))
      << found->model().DebugString();
  EXPECT_TRUE(MessageDifferencer::Equals(*found, saved.stored));
  EXPECT_FALSE(store.find(saved.stored.id() + 1).has_value());
}

TEST(AccuracyModelStore, TheNewestIsActive) {
  testing::TempDatabase temp;
  Database db = open_and_migrate(temp.path());
  AccuracyModelStore store(db);
  const auto first = store.save(new_model("first", 1e-7)).stored;
  const auto second = store.save(new_model("second", 2e-7)).stored;
  EXPECT_GT(second.id(), first.id());
  const auto active = store.active();
  ASSERT_TRUE(active.has_value());
  EXPECT_EQ(active->id(), second.id());
  EXPECT_DOUBLE_EQ(active->model().cpu_s_per_particle_step(), 2e-7);
  EXPECT_FALSE(store.find(first.id())->active());

  const auto listed = store.list(10);
  ASSERT_EQ(listed.size(), 2u);
  EXPECT_EQ(listed[0].name(), "second");
  EXPECT_TRUE(listed[0].active());
  EXPECT_EQ(listed[1].name(), "first");
  EXPECT_FALSE(listed[1].active());
  EXPECT_EQ(store.list(1).size(), 1u);
}

TEST(AccuracyModelStore, AResentSaveStoresNothing) {
  testing::TempDatabase temp;
  Database db = open_and_migrate(temp.path());
  AccuracyModelStore store(db);
  const auto first = store.save(new_model("pushed", 1e-7, "request-1"));
  store.save(new_model("later", 3e-7, "request-2"));
  const auto again = store.save(new_model("pushed", 1e-7, "request-1"));
  EXPECT_TRUE(again.duplicate);
  EXPECT_EQ(again.stored.id(), first.stored.id());
  EXPECT_FALSE(again.stored.active());  // request-2 came after it
  EXPECT_EQ(count_rows(db, "accuracy_models"), 2);
  // Without a request id every save is a new row.
  store.save(new_model("anonymous", 1e-7));
  store.save(new_model("anonymous", 1e-7));
  EXPECT_EQ(count_rows(db, "accuracy_models"), 4);
}

TEST(AccuracyModelStore, JobsRecordTheModelThatResolvedThem) {
  testing::TempDatabase temp;
  Database db = open_and_migrate(temp.path());
  const auto model = AccuracyModelStore(db).save(new_model("dry study", 1e-7)).stored;
  JobStore jobs(db);
  NewJob job;
  job.request_id = "r1";
  job.client = "c";
  job.scene_json = "{}";
  job.accuracy_model_id = model.id();
  job.accuracy_model = "model 1 (dry study)";
  const auto resolved = jobs.find_job(jobs.insert_job(job).job_id);
  ASSERT_TRUE(resolved.has_value());
  EXPECT_EQ(resolved->accuracy_model_id(), model.id());
  EXPECT_EQ(resolved->accuracy_model(), "model 1 (dry study)");

  job.request_id = "r2";
  job.accuracy_model_id.reset();
  job.accuracy_model = "shipped default";
  const auto shipped = jobs.find_job(jobs.insert_job(job).job_id);
  EXPECT_EQ(shipped->accuracy_model_id(), 0u);
  EXPECT_EQ(shipped->accuracy_model(), "shipped default");

  // A job cannot name a model that is not stored (foreign key).
  job.request_id = "r3";
  job.accuracy_model_id = model.id() + 10;
  EXPECT_THROW(jobs.insert_job(job), StorageError);
  EXPECT_FALSE(jobs.job_for_request("r3").has_value());  // its transaction rolled back
}

TEST(AccuracyModelStore, AFileFromBeforeTheModelsOpensWithItsJobs) {
  testing::TempDatabase temp;
  // The schema before cost and error models were stored.
  testing::write_old_database(temp.path(), 3, "done");
  Database db = Database::open(temp.path());
  EXPECT_EQ(migrate(db), 3);
  EXPECT_EQ(schema_version(db), latest_schema_version());
  const auto old = JobStore(db).find_job(1);
  ASSERT_TRUE(old.has_value());
  EXPECT_EQ(old->name(), "old job");
  EXPECT_EQ(old->particles(), 250u);
  EXPECT_EQ(old->accuracy_model_id(), 0u);
  EXPECT_EQ(old->accuracy_model(), "");
  AccuracyModelStore store(db);
  EXPECT_FALSE(store.active().has_value());
  store.save(new_model("first after the upgrade", 1e-7));
  EXPECT_EQ(store.active()->name(), "first after the upgrade");
}

}  // namespace
}  // namespace meniscus::storage

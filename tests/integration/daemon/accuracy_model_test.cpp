// Cost and error models in the daemon: `meniscus model push` stores one, `model list` shows it,
// and accuracy-targeted submits (and `submit --quote --daemon-model`) are resolved with the
// newest; a job keeps the model it was submitted with even when a newer one arrives before it
// runs; bad model files are refused naming the file and the field; models survive a restart.
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include <fstream>

#include "daemon_harness.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/v1/accuracy.pb.h"
#include "meniscus/v1/result.pb.h"

namespace meniscus::testing {
namespace {

namespace fs = std::filesystem;

std::string write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

// Far from the shipped model: ten times the CPU cost, twice the mu_eff fluctuations (so another,
// still cheap, configuration is needed for the same target).
v1::CostAndErrorModel costly_model(double cost_factor) {
  v1::CostAndErrorModel m = accuracy::default_model();
  m.set_source("accuracy_model_test");
  m.set_cpu_s_per_particle_step(cost_factor * m.cpu_s_per_particle_step());
  m.mutable_mu_eff()->set_statistics(2 * m.mu_eff().statistics());
  return m;
}

v1::Quote quote_with(const std::string& scene, const std::string& model) {
  std::vector<std::string> args{"submit", scene, "--quote", "--json"};
  if (!model.empty()) args.insert(args.end(), {"--model", model});
  const CommandResult quoted = run_cli(args);
  EXPECT_EQ(quoted.exit_code, 0) << quoted.err;
  return parse<v1::Quote>(quoted.out);
}

v1::SubmitJob submit_of(const v1::Scene& scene) {
  v1::SubmitJob submit;
  *submit.mutable_scene() = scene;
  return submit;
}

TEST(AccuracyModels, TargetedJobsFollowThePushedModelTheyWereSubmittedWith) {
  StartedDaemon started;  // one worker (the harness)
  auto& [dir, daemon, client] = started;
  const std::string scene = write_scene(dir.path() / "targeted.json", loosely_targeted_scene());
  const std::string ten = write(dir.path() / "ten.json", accuracy::model_to_json(costly_model(10)));
  const std::string hundred =
      write(dir.path() / "hundred.json", accuracy::model_to_json(costly_model(100)));
  const v1::Quote shipped = quote_with(scene, "");
  const v1::Quote ten_quote = quote_with(scene, ten);
  const v1::Quote hundred_quote = quote_with(scene, hundred);
  // The pushed models choose differently and cost more than ten times as much.
  EXPECT_GT(ten_quote.predicted_cpu_s(), 10 * shipped.predicted_cpu_s());
  EXPECT_NE(ten_quote.particles() * ten_quote.strain(), shipped.particles() * shipped.strain());
  EXPECT_NEAR(hundred_quote.predicted_cpu_s(), 10 * ten_quote.predicted_cpu_s(),
              1e-9 * hundred_quote.predicted_cpu_s());

  const CommandResult none = run_cli({"model", "list", "--api", daemon.api()});
  ASSERT_EQ(none.exit_code, 0) << none.err;
  EXPECT_NE(none.out.find("shipped default"), std::string::npos) << none.out;

  // One worker, busy with a long job: the targeted jobs wait in the queue while models change.
  const std::uint64_t blocker = client.submit_job(submit_of(tiny_scene(50.0))).job().id();
  const v1::Job by_default = client.submit_job(submit_of(loosely_targeted_scene())).job();
  EXPECT_EQ(by_default.accuracy_model(), "shipped default");
  EXPECT_EQ(by_default.accuracy_model_id(), 0u);
  EXPECT_EQ(by_default.particles(), shipped.particles());

  const CommandResult pushed = run_cli(
      {"model", "push", ten, "--name", "ten times", "--fitted-on", scene, "--api", daemon.api()});
  ASSERT_EQ(pushed.exit_code, 0) << pushed.err << daemon.log();
  EXPECT_EQ(pushed.out, "1\n");
  EXPECT_NE(pushed.err.find("model 1 (ten times) stored"), std::string::npos) << pushed.err;
  const v1::Job by_ten = client.submit_job(submit_of(loosely_targeted_scene())).job();
  EXPECT_EQ(by_ten.accuracy_model_id(), 1u);
  EXPECT_EQ(by_ten.accuracy_model(), "model 1 (ten times)");
  EXPECT_EQ(by_ten.particles(), ten_quote.particles());
  EXPECT_DOUBLE_EQ(by_ten.target_strain(), ten_quote.strain());

  // The daemon-side quote uses the active model; the local one still needs no daemon.
  const CommandResult daemon_quote =
      run_cli({"submit", scene, "--quote", "--daemon-model", "--json", "--api", daemon.api()});
  ASSERT_EQ(daemon_quote.exit_code, 0) << daemon_quote.err;
  EXPECT_DOUBLE_EQ(parse<v1::Quote>(daemon_quote.out).predicted_cpu_s(),
                   ten_quote.predicted_cpu_s());
  const CommandResult daemon_text =
      run_cli({"submit", scene, "--quote", "--daemon-model", "--api", daemon.api()});
  EXPECT_NE(daemon_text.out.find("model: meniscusd's model 1 (ten times)"), std::string::npos)
      << daemon_text.out;

  // A newer model while by_ten waits: it becomes the active one, by_ten keeps model 1.
  ASSERT_EQ(
      run_cli({"model", "push", hundred, "--name", "hundred", "--api", daemon.api()}).exit_code, 0);
  ASSERT_EQ(client.get_job(by_ten.id()).state(), v1::JOB_STATE_QUEUED);
  const CommandResult listed = run_cli({"model", "list", "--json", "--api", daemon.api()});
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  const auto models = parse<v1::ListAccuracyModelsReply>(listed.out);
  ASSERT_EQ(models.models_size(), 2);
  EXPECT_EQ(models.models(0).name(), "hundred");
  EXPECT_TRUE(models.models(0).active());
  EXPECT_EQ(models.models(1).name(), "ten times");
  EXPECT_FALSE(models.models(1).active());
  EXPECT_EQ(models.models(1).fitted_on_size(), 1);
  EXPECT_EQ(models.models(1).origin(), fs::path(ten).lexically_normal().string());
  EXPECT_DOUBLE_EQ(models.models(1).model().cpu_s_per_particle_step(),
                   costly_model(10).cpu_s_per_particle_step());
  EXPECT_DOUBLE_EQ(models.shipped_default().cpu_s_per_particle_step(),
                   accuracy::default_model().cpu_s_per_particle_step());
  const CommandResult table = run_cli({"model", "list", "--api", daemon.api()});
  EXPECT_NE(table.out.find("ten times"), std::string::npos) << table.out;

  client.cancel_job(blocker);
  for (const std::uint64_t id : {by_default.id(), by_ten.id()}) {
    const v1::Job job = wait_for_job(client, id, is_final, std::chrono::seconds(120));
    ASSERT_EQ(job.state(), v1::JOB_STATE_DONE) << job.message() << daemon.log();
  }
  const v1::Summary default_summary = client.get_result(by_default.id()).summary();
  EXPECT_DOUBLE_EQ(default_summary.predicted_cpu_s(), shipped.predicted_cpu_s());
  EXPECT_EQ(default_summary.particles(), shipped.particles());
  const v1::Summary ten_summary = client.get_result(by_ten.id()).summary();
  EXPECT_DOUBLE_EQ(ten_summary.predicted_cpu_s(), ten_quote.predicted_cpu_s());
  EXPECT_DOUBLE_EQ(ten_summary.planned_strain(), ten_quote.strain());
  EXPECT_EQ(ten_summary.particles(), ten_quote.particles());
  const CommandResult result =
      run_cli({"result", std::to_string(by_ten.id()), "--api", daemon.api()});
  EXPECT_NE(result.out.find("accuracy target resolved with the model 1 (ten times)"),
            std::string::npos)
      << result.out;
  EXPECT_NE(daemon.log().find("model 2 (hundred) stored"), std::string::npos);
  EXPECT_EQ(daemon.terminate(), 0);
}

TEST(AccuracyModels, ABadModelFileIsRefusedNamingTheFileAndTheField) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  v1::CostAndErrorModel zero_margin = accuracy::default_model();
  zero_margin.set_margin(0);
  const std::string bad =
      write(dir.path() / "bad-margin.json", accuracy::model_to_json(zero_margin));
  const CommandResult refused = run_cli({"model", "push", bad, "--api", daemon.api()});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("meniscus model push: " + bad + ": margin must be in (0, 1]"),
            std::string::npos)
      << refused.err;

  const std::string unknown =
      write(dir.path() / "unknown-field.json", R"({"cpu_seconds_per_step": 1e-7})");
  const CommandResult misspelt = run_cli({"model", "push", unknown, "--api", daemon.api()});
  EXPECT_EQ(misspelt.exit_code, 2);
  EXPECT_NE(misspelt.err.find(unknown), std::string::npos) << misspelt.err;
  EXPECT_NE(misspelt.err.find("cpu_seconds_per_step"), std::string::npos) << misspelt.err;

  const CommandResult missing =
      run_cli({"model", "push", (dir.path() / "none.json").string(), "--api", daemon.api()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("none.json: cannot open"), std::string::npos) << missing.err;

  // The daemon checks too (another client could send anything): the field is named.
  v1::Request request;
  *request.mutable_put_accuracy_model()->mutable_model() = accuracy::default_model();
  request.mutable_put_accuracy_model()->mutable_model()->mutable_mu_eff()->set_statistics(-1);
  const v1::Reply reply = client.call(request);
  ASSERT_TRUE(reply.has_error());
  EXPECT_EQ(reply.error().code(), v1::Error::INVALID_ARGUMENT);
  EXPECT_EQ(reply.error().field(), "model.mu_eff.statistics");
  v1::Request empty;
  empty.mutable_put_accuracy_model();
  EXPECT_EQ(client.call(empty).error().field(), "model");

  const CommandResult listed = run_cli({"model", "list", "--json", "--api", daemon.api()});
  EXPECT_EQ(parse<v1::ListAccuracyModelsReply>(listed.out).models_size(), 0) << listed.out;
  EXPECT_EQ(daemon.terminate(), 0);
}

TEST(AccuracyModels, AStoredModelOutlivesARestart) {
  TempDir dir;
  const std::string model =
      write(dir.path() / "ten.json", accuracy::model_to_json(costly_model(10)));
  {
    Daemon daemon(dir.path());
    daemon.start();
    ASSERT_EQ(run_cli({"model", "push", model, "--api", daemon.api()}).exit_code, 0);
    EXPECT_EQ(daemon.terminate(), 0);
  }
  Daemon daemon(dir.path());
  daemon.start();
  bus::Client client(daemon.client_options());
  v1::Request request;
  *request.mutable_quote_scene()->mutable_scene() = loosely_targeted_scene();
  const v1::Reply reply = client.call(request);
  ASSERT_TRUE(reply.has_quote_scene()) << reply.DebugString();
  EXPECT_EQ(reply.quote_scene().accuracy_model_id(), 1u);
  EXPECT_EQ(reply.quote_scene().accuracy_model(), "model 1 (" + model + ")");  // named by its path
  EXPECT_DOUBLE_EQ(reply.quote_scene().quote().predicted_cpu_s(),
                   quote_with(write_scene(dir.path() / "s.json", loosely_targeted_scene()), model)
                       .predicted_cpu_s());
  EXPECT_EQ(daemon.terminate(), 0);
}

}  // namespace
}  // namespace meniscus::testing

#include "daemon_harness.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "meniscus/scene/scene_io.hpp"
#include "meniscus/storage/calibration_store.hpp"

namespace meniscus::testing {
namespace {

const std::string kDaemonBinary =
    std::string(MENISCUS_BINARY_DIR) + "/services/meniscusd/meniscusd";
const std::string kCliBinary = std::string(MENISCUS_BINARY_DIR) + "/clients/meniscus/meniscus";

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Starts `args` with stdout and stderr appended to these files. Everything the child needs is
// prepared before fork(): the test process has threads, so the child may only exec.
pid_t spawn(const std::vector<std::string>& args, const std::filesystem::path& out,
            const std::filesystem::path& err) {
  std::vector<char*> argv;
  for (const auto& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  const std::string out_path = out.string();
  const std::string err_path = err.string();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int out_fd = open(out_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    const int err_fd =
        err_path == out_path ? out_fd : open(err_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    dup2(out_fd, STDOUT_FILENO);
    dup2(err_fd, STDERR_FILENO);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

}  // namespace

TempDir::TempDir() {
  std::random_device random;
  path_ = std::filesystem::temp_directory_path() /
          ("meniscusd-test-" + std::to_string(random()) + std::to_string(random()));
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

int free_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  if (bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    close(fd);
    throw std::runtime_error("no free port");
  }
  socklen_t length = sizeof address;
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  close(fd);
  return ntohs(address.sin_port);
}

Daemon::Daemon(const std::filesystem::path& dir, std::vector<std::string> extra_args)
    : dir_(dir), extra_args_(std::move(extra_args)), api_port_(free_port()) {
  do {
    events_port_ = free_port();
  } while (events_port_ == api_port_);
}

Daemon::~Daemon() {
  if (pid_ > 0) kill_hard();
}

void Daemon::start() {
  std::vector<std::string> args = {
      kDaemonBinary, "--db", db_path().string(), "--api", api(), "--events", events(),
      "--workers",   "1",    "--log-level",      "debug"};
  // No calibration benchmark unless a test asks for it (--calibrate on: the last one wins): it
  // would cost every test seconds of CPU and move the quotes that tests compare.
  args.insert(args.end(), {"--calibrate", "off"});
  args.insert(args.end(), extra_args_.begin(), extra_args_.end());
  pid_ = spawn(args, log_path(), log_path());
  bus::ClientOptions options = client_options();
  options.timeout = std::chrono::milliseconds(200);
  options.attempts = 1;
  bus::Client client(options);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < deadline) {
    if (!running()) throw std::runtime_error("meniscusd exited at start:\n" + log());
    try {
      client.ping();
      return;
    } catch (const bus::BusError&) {
    }
  }
  throw std::runtime_error("meniscusd did not answer within 20 s:\n" + log());
}

int Daemon::terminate(std::chrono::seconds patience) {
  if (pid_ <= 0) return -1;
  kill(pid_, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + patience;
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill_hard();
  return -1;
}

void Daemon::kill_hard() {
  if (pid_ <= 0) return;
  kill(pid_, SIGKILL);
  waitpid(pid_, nullptr, 0);
  pid_ = -1;
}

bool Daemon::running() {
  if (pid_ <= 0) return false;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) {
    pid_ = -1;
    return false;
  }
  return true;
}

std::string Daemon::log() const {
  return read_file(log_path());
}

bus::ClientOptions Daemon::client_options(const std::string& client_name) const {
  bus::ClientOptions options;
  options.endpoint = api();
  options.timeout = std::chrono::milliseconds(5000);
  options.client_name = client_name;
  options.curve = keys_;
  return options;
}

StartedDaemon::StartedDaemon(std::vector<std::string> extra_args)
    : daemon(dir.path(), std::move(extra_args)), client(daemon.client_options()) {
  daemon.start();
}

std::string tiny_scene_path() {
  return std::string(MENISCUS_TEST_DATA_DIR) + "/tiny-dry.json";
}

v1::Scene tiny_scene(std::optional<double> strain) {
  v1::Scene scene = scene::load_scene_file(tiny_scene_path());
  if (strain) scene.mutable_run()->set_strain(*strain);
  return scene;
}

v1::Scene example_scene(const std::string& file_name) {
  return scene::load_scene_file(std::string(MENISCUS_EXAMPLES_DIR) + "/scenes/" + file_name);
}

v1::Scene loosely_targeted_scene() {
  v1::Scene scene = example_scene("dry-accuracy.json");
  scene.mutable_accuracy()->set_mu_eff_abs(0.03);
  return scene;
}

std::string write_scene(const std::filesystem::path& path, const v1::Scene& scene) {
  std::ofstream(path) << scene::scene_to_json(scene);
  return path.string();
}

runner::RunResult run_locally(const v1::Scene& scene) {
  runner::RunOptions options;
  options.threads = 1;
  return runner::run_scene(scene, options);
}

v1::Summary without_timings(v1::Summary summary) {
  summary.clear_wall_s();
  summary.clear_cpu_s();
  summary.clear_particle_steps_per_s();
  summary.clear_prep_wall_s();
  return summary;
}

bool is_final(const v1::Job& job) {
  return job.state() == v1::JOB_STATE_DONE || job.state() == v1::JOB_STATE_FAILED ||
         job.state() == v1::JOB_STATE_CANCELLED;
}

v1::Job wait_for_job(bus::Client& client, std::uint64_t job_id,
                     const std::function<bool(const v1::Job&)>& done,
                     std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  v1::Job job = client.get_job(job_id);
  while (!done(job) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    job = client.get_job(job_id);
  }
  return job;
}

std::vector<std::string> frequent_checkpoint_flags() {
  return {"--checkpoint-interval", "0.2", "--progress-store-interval", "0.1"};
}

std::uint64_t kill_after_a_checkpoint(const std::filesystem::path& dir, const v1::Scene& scene,
                                      const std::vector<std::string>& flags) {
  Daemon daemon(dir, flags);
  daemon.start();
  bus::Client client(daemon.client_options());
  v1::SubmitJob submit;
  *submit.mutable_scene() = scene;
  const std::uint64_t job_id = client.submit_job(submit).job().id();
  const v1::Job job = wait_for_job(
      client, job_id, [](const v1::Job& j) { return j.checkpoint_strain() > 0.2 || is_final(j); });
  daemon.kill_hard();
  if (is_final(job) || job.checkpoint_strain() >= scene.run().strain()) {
    ADD_FAILURE() << "the job ended before it could be killed";
    return 0;
  }
  return job_id;
}

std::optional<v1::CostCalibration> wait_for_calibration(
    const std::filesystem::path& db_path, const std::string& machine,
    const std::function<bool(const v1::CostCalibration&)>& ready, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  storage::Database db = storage::Database::open(db_path.string());
  for (;;) {
    auto stored = storage::CalibrationStore(db).find(machine);
    if (stored && ready(*stored)) return stored;
    if (std::chrono::steady_clock::now() > deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

namespace {

CommandResult run_to_exit(const std::string& binary, const std::vector<std::string>& args) {
  TempDir dir;
  std::vector<std::string> command = {binary};
  command.insert(command.end(), args.begin(), args.end());
  CommandResult result;
  const pid_t pid = spawn(command, dir.path() / "out", dir.path() / "err");
  int status = 0;
  waitpid(pid, &status, 0);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_file(dir.path() / "out");
  result.err = read_file(dir.path() / "err");
  return result;
}

}  // namespace

CommandResult run_cli(const std::vector<std::string>& args) {
  return run_to_exit(kCliBinary, args);
}

CommandResult run_daemon_to_exit(const std::vector<std::string>& args) {
  return run_to_exit(kDaemonBinary, args);
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace meniscus::testing

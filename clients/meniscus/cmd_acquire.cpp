// `meniscus acquire FILE --cell CELL.json --sample SAMPLE.json [--format F] [--follow]
// [--speed X] [--operator NAME] [--batch N] [--in-flight N]`: streams a rheometer export into
// meniscusd as an experiment run and prints the run id. Every sample carries a per-run sequence
// number; the daemon commits, then acknowledges; unacknowledged samples wait in the outbox and are
// resent after a timeout or a reconnect (and by a restarted client), so the run ends up with every
// point exactly once. Batches are pipelined: up to --in-flight are sent before their Ack.
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <thread>

#include "client_common.hpp"
#include "export_input.hpp"
#include "meniscus/acquisition/annular_channels.hpp"
#include "meniscus/acquisition/follower.hpp"
#include "meniscus/bus/pipeline.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/experiment/annular_points.hpp"
#include "meniscus/experiment/lab_files.hpp"
#include "meniscus/experiment/sha256.hpp"
#include "outbox.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct AcquireArgs {
  std::string file;
  std::string cell_path;
  std::string sample_path;
  ExportInputOptions input;
  bool follow = false;
  double speed = 0;  // 0: as fast as the daemon acknowledges
  std::string operator_name;
  std::string outbox_path;
  std::size_t batch = 5000;
  std::size_t in_flight = 3;  // batches sent before their Ack
  double idle_timeout_s = 10;
  double retry_for_s = 120;
  ApiOptions api;
};

// Turns parsed points into RunSamples with sequence numbers, block by block.
class SampleMaker {
 public:
  explicit SampleMaker(std::string source) : source_(std::move(source)) {}

  // Returns the sample, or nullopt (reported on stderr) for a point without a complete reading.
  std::optional<v1::RunSample> make(const acquisition::Block& block, std::size_t block_index,
                                    const acquisition::Point& point) {
    auto builder = builders_.find(block_index);
    if (builder == builders_.end()) {
      builder =
          builders_
              .emplace(block_index, experiment::AnnularPointBuilder(block, block_index, source_))
              .first;
      blocks_[static_cast<std::uint32_t>(block_index)] = describe(block, block_index);
    }
    std::string why;
    const auto reading = builder->second.next(point, why);
    if (!reading) {
      std::cerr << "meniscus acquire: " << source_ << ":" << point.line
                << ": point skipped: " << why << "\n";
      ++skipped_;
      return std::nullopt;
    }
    v1::RunSample sample;
    sample.set_seq(++seq_);
    sample.set_block(static_cast<std::uint32_t>(block_index));
    sample.set_source_line(static_cast<std::uint32_t>(reading->line));
    sample.set_time_s(reading->time_s);
    sample.set_torque_nm(reading->torque_nm);
    sample.set_normal_force_n(reading->normal_force_n);
    sample.set_gap_m(reading->gap_m);
    sample.set_rotation_rad_s(reading->rotation_rad_s);
    sample.set_deflection_angle_rad(reading->deflection_angle_rad);
    if (reading->temperature_k) sample.set_temperature_k(*reading->temperature_k);
    sample.set_status(reading->status);
    sample.set_marked_invalid(reading->marked_invalid);
    for (const double v : reading->original) sample.add_original(v);
    return sample;
  }

  const v1::RunBlock& block(std::uint32_t index) const { return blocks_.at(index); }
  bool knows_block(std::uint32_t index) const { return blocks_.contains(index); }
  std::uint64_t last_seq() const { return seq_; }
  std::size_t skipped() const { return skipped_; }

 private:
  static v1::RunBlock describe(const acquisition::Block& block, std::size_t index) {
    v1::RunBlock out;
    out.set_index(static_cast<std::uint32_t>(index));
    out.set_name(block.name);
    out.set_test(block.test);
    out.set_source_line(static_cast<std::uint32_t>(block.line));
    for (const auto& column : block.columns) {
      auto* c = out.add_columns();
      c->set_label(column.label);
      c->set_unit(column.unit);
      c->set_channel(std::string(acquisition::to_string(column.channel)));
      c->set_si_unit(column.si_unit);
    }
    return out;
  }

  std::string source_;
  std::map<std::size_t, experiment::AnnularPointBuilder> builders_;
  std::map<std::uint32_t, v1::RunBlock> blocks_;
  std::uint64_t seq_ = 0;
  std::size_t skipped_ = 0;
};

using Blocks = std::map<std::uint32_t, v1::RunBlock>;

// Sends the outbox's unacknowledged samples in batches, up to --in-flight of them before their
// Ack, so that the daemon commits one batch while the client prepares the next. Each Ack is
// recorded in the outbox. After a timeout, an UNAVAILABLE or a gap in what the daemon holds
// (a batch lost with a daemon that died), it drops what is in flight and resends every
// unacknowledged sample: the storage ignores duplicates, so each sample is stored once.
class Sender {
 public:
  Sender(const AcquireArgs& args, Outbox& outbox)
      : args_(args), outbox_(outbox), pipeline_(pipeline_options(args.api)) {}

  // One request at a time (OpenRun, FinishRun), retried through timeouts and restarts.
  v1::Reply call(const v1::Request& request) {
    const auto give_up = Clock::now() + retry_for();
    for (;;) {
      try {
        bus::Client client = make_client(args_.api);
        v1::Reply reply = client.call(request);
        if (reply.has_error()) {
          // The daemon is shutting down: wait for it like for a restart.
          if (reply.error().code() != v1::Error::UNAVAILABLE)
            throw bus::RequestError(reply.error());
        } else {
          return reply;
        }
      } catch (const bus::BusError& e) {
        if (Clock::now() > give_up) throw;
        spdlog::warn("acquire: {}; retrying", e.what());
      }
      if (Clock::now() > give_up) {
        throw bus::BusError("the daemon did not take the samples within --retry-for");
      }
      std::this_thread::sleep_for(kRetryPause);
    }
  }

  // Sends what the window has room for and takes the replies already there; waits for replies
  // only while a whole batch is left unsent (so the client stays at most a batch ahead).
  void push(const Blocks& blocks) {
    take_ready_replies();
    send_ready(blocks);
    while (unsent() >= args_.batch) {
      await_reply(Clock::time_point::max());
      send_ready(blocks);
    }
  }

  // Sends and takes replies until `until` (a paced replay waiting for its next point).
  void pump(const Blocks& blocks, Clock::time_point until) {
    for (;;) {
      send_ready(blocks);
      if (Clock::now() >= until) return;
      if (batches_.empty()) {
        std::this_thread::sleep_until(until);
        return;
      }
      await_reply(until);
    }
  }

  // Returns once the daemon holds every sample of the outbox.
  void drain(const Blocks& blocks) {
    while (!outbox_.unacknowledged().empty()) {
      send_ready(blocks);
      await_reply(Clock::time_point::max());
    }
  }

 private:
  static constexpr std::chrono::milliseconds kRetryPause{300};

  static bus::ClientOptions pipeline_options(const ApiOptions& api) {
    bus::ClientOptions options;
    options.endpoint = api.api;
    return options;
  }
  Clock::duration retry_for() const {
    return std::chrono::milliseconds(static_cast<long>(args_.retry_for_s * 1000));
  }
  Clock::duration timeout() const {
    return std::chrono::milliseconds(static_cast<long>(args_.api.timeout_s * 1000));
  }
  // Samples written to the outbox and not sent since the last (re)start; seqs are contiguous.
  std::uint64_t unsent() const { return outbox_.highest_written_seq() - sent_up_to(); }
  std::uint64_t sent_up_to() const { return std::max(sent_up_to_, outbox_.acked_seq()); }

  void send_ready(const Blocks& blocks) {
    const auto& pending = outbox_.unacknowledged();
    while (batches_.size() < std::max<std::size_t>(1, args_.in_flight)) {
      auto next = pending.upper_bound(sent_up_to());
      if (next == pending.end()) return;
      v1::Request request;
      v1::AppendSamples* append = request.mutable_append_samples();
      append->set_run_id(outbox_.run_id());
      std::set<std::uint32_t> block_indices;
      for (;
           next != pending.end() && static_cast<std::size_t>(append->samples_size()) < args_.batch;
           ++next) {
        *append->add_samples() = next->second;
        block_indices.insert(next->second.block());
      }
      for (const std::uint32_t index : block_indices) {
        if (auto found = blocks.find(index); found != blocks.end()) {
          *append->add_blocks() = found->second;
        }
      }
      const std::uint64_t last_seq = append->samples(append->samples_size() - 1).seq();
      const auto now = Clock::now();
      if (batches_.empty()) {
        last_reply_ = now;  // the stall clock starts with the first request in flight
        if (!recovering_) waiting_since_ = now;
      }
      batches_[pipeline_.send(std::move(request))] = last_seq;
      sent_up_to_ = last_seq;
    }
  }

  void take_ready_replies() {
    while (!batches_.empty()) {
      auto reply = pipeline_.receive(std::chrono::milliseconds(0));
      if (!reply) return;
      take(*reply);
    }
  }

  // Waits for one reply until `until`; restarts when nothing came back for --timeout.
  void await_reply(Clock::time_point until) {
    if (batches_.empty()) return;
    const auto stalled_at = last_reply_ + timeout();
    const auto now = Clock::now();
    const auto wait = std::chrono::ceil<std::chrono::milliseconds>(
        std::max(Clock::duration::zero(), std::min(until, stalled_at) - now));
    if (auto reply = pipeline_.receive(wait)) {
      take(*reply);
    } else if (Clock::now() >= stalled_at) {
      restart(fmt::format("no Ack from {} within {} s", args_.api.api, args_.api.timeout_s));
    }
  }

  void take(const v1::Reply& reply) {
    last_reply_ = Clock::now();
    const auto batch = batches_.extract(reply.request_id());
    if (batch.empty()) return;  // Pipeline only hands out replies in flight; kept for safety
    if (reply.has_error()) {
      if (reply.error().code() != v1::Error::UNAVAILABLE) throw bus::RequestError(reply.error());
      restart("the daemon is shutting down");
      return;
    }
    if (!reply.has_ack()) throw bus::BusError("the daemon answered AppendSamples without an Ack");
    const std::uint64_t acked = reply.ack().acked_seq();
    if (acked < outbox_.acked_seq()) {
      throw bus::BusError(fmt::format(
          "the daemon acknowledges only 1..{} after it acknowledged 1..{}: samples were lost",
          acked, outbox_.acked_seq()));
    }
    if (acked > outbox_.acked_seq()) {
      outbox_.record_ack(acked);
      waiting_since_ = last_reply_;
      recovering_ = false;
    }
    if (acked < batch.mapped()) {
      // Batches go and are committed in order, so an earlier one was lost on the way.
      restart(fmt::format("the daemon holds samples 1..{} only", acked));
    }
  }

  void restart(const std::string& why) {
    if (Clock::now() - waiting_since_ > retry_for()) {
      throw bus::BusError("the daemon did not take the samples within --retry-for (" + why + ")");
    }
    spdlog::warn("acquire: {}; retrying from sample {}", why, outbox_.acked_seq() + 1);
    pipeline_.reset();
    batches_.clear();
    sent_up_to_ = outbox_.acked_seq();
    recovering_ = true;
    std::this_thread::sleep_for(kRetryPause);
  }

  const AcquireArgs& args_;
  Outbox& outbox_;
  bus::Pipeline pipeline_;
  std::map<std::string, std::uint64_t> batches_;  // in flight: request_id -> its last seq
  std::uint64_t sent_up_to_ = 0;
  Clock::time_point last_reply_{};
  Clock::time_point waiting_since_ = Clock::now();  // for the sample after the acked ones
  bool recovering_ = false;
};

std::string operator_or_user(const std::string& given) {
  if (!given.empty()) return given;
  if (const char* user = std::getenv("USER"); user != nullptr && *user != '\0') return user;
  return bus::default_client_name();
}

// Paces samples by the file's time column: X times real time.
class Pacer {
 public:
  explicit Pacer(double speed) : speed_(speed) {}
  // How long to wait before `time_s` is due (zero without --speed).
  Clock::duration wait_for(double time_s) {
    if (speed_ <= 0) return Clock::duration::zero();
    if (!last_time_s_) {
      start_ = Clock::now();
    } else if (time_s > *last_time_s_) {
      elapsed_s_ += time_s - *last_time_s_;  // time restarting per block adds nothing
    }
    last_time_s_ = time_s;
    const auto due = start_ + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(elapsed_s_ / speed_));
    const auto now = Clock::now();
    return due > now ? due - now : Clock::duration::zero();
  }

 private:
  double speed_;
  Clock::time_point start_{};
  std::optional<double> last_time_s_;
  double elapsed_s_ = 0;
};

int run_acquire(const AcquireArgs& args) {
  const v1::Cell cell = experiment::load_cell_file(args.cell_path);
  const v1::Sample sample = experiment::load_sample_file(args.sample_path);
  const acquisition::ParseOptions parse = to_parse_options(args.input);

  // Without --follow the whole file is read and checked first: a bad file stores nothing.
  std::string bytes;
  std::string file_sha256;
  std::optional<acquisition::Export> document;
  if (!args.follow) {
    bytes = experiment::read_file_bytes(args.file);
    // The digest is taken while the file is parsed: both only read the bytes.
    auto digest =
        std::async(std::launch::async, [&bytes] { return experiment::sha256_hex(bytes); });
    document = acquisition::parse_export(bytes, args.file, parse);
    file_sha256 = digest.get();
    for (const auto& issue : document->issues) {
      std::cerr << "meniscus acquire: " << issue.to_string(args.file) << "\n";
    }
    acquisition::require_annular_channels(*document);
    if (document->point_count() == 0) throw InputError(args.file, "the file holds no data points");
  } else if (!std::filesystem::exists(args.file)) {
    throw InputError(args.file, "no such file");
  }

  Outbox outbox(args.outbox_path.empty() ? Outbox::default_path(args.file)
                                         : std::filesystem::path(args.outbox_path));
  Sender sender(args, outbox);
  if (outbox.resumed()) {
    spdlog::warn("acquire: resuming run {} from the outbox ({} unacknowledged samples)",
                 outbox.run_id(), outbox.unacknowledged().size());
  }
  if (outbox.open_request_id().empty()) outbox.record_open(bus::new_request_id(), args.file);
  if (outbox.run_id() == 0) {
    v1::Request request;
    request.set_request_id(outbox.open_request_id());
    v1::OpenRun* open = request.mutable_open_run();
    *open->mutable_cell() = cell;
    *open->mutable_sample() = sample;
    open->set_file(std::filesystem::path(args.file).filename().string());
    if (document) {
      open->set_file_sha256(file_sha256);
      open->set_format(std::string(acquisition::to_string(document->format)));
      open->set_encoding(std::string(acquisition::to_string(document->encoding)));
    } else {
      open->set_format(args.input.format);
    }
    open->set_operator_name(operator_or_user(args.operator_name));
    open->set_cell_json(experiment::to_json(cell, false));
    open->set_sample_json(experiment::to_json(sample, false));
    const v1::Reply reply = sender.call(request);
    outbox.record_run(reply.open_run().run().id());
  }

  SampleMaker maker(args.file);
  Pacer pacer(args.speed);
  Blocks blocks = outbox.blocks();
  v1::AppendSamples staged;
  // The staged samples go to the outbox (on disk before they are on the wire), then out.
  auto stage_out = [&] {
    if (staged.samples_size() == 0) return;
    for (const auto& [index, block] : blocks) {
      (void)index;
      *staged.add_blocks() = block;
    }
    outbox.record_batch(std::move(staged));
    staged.Clear();  // moved from: empty, but valid
    sender.push(blocks);
  };
  auto flush = [&] {
    stage_out();
    sender.drain(blocks);
  };
  // A sample already in the outbox (a restarted client) is not written twice.
  auto take = [&](const acquisition::Block& block, std::size_t block_index,
                  const acquisition::Point& point) {
    auto made = maker.make(block, block_index, point);
    if (!made) return;
    blocks.try_emplace(made->block(), maker.block(made->block()));  // copied once per block
    if (made->seq() <= outbox.highest_written_seq()) return;
    if (const auto wait = pacer.wait_for(made->time_s()); wait > Clock::duration::zero()) {
      stage_out();
      sender.pump(blocks, Clock::now() + wait);  // Acks are taken while the replay waits
    }
    *staged.add_samples() = *std::move(made);
    if (static_cast<std::size_t>(staged.samples_size()) >= args.batch || args.speed > 0) {
      stage_out();
    }
  };

  experiment::Sha256 hash;
  if (document) {
    for (std::size_t b = 0; b < document->blocks.size(); ++b) {
      for (const auto& point : document->blocks[b].points) take(document->blocks[b], b, point);
    }
    flush();
  } else {
    acquisition::ExportFollower follower(args.file, parse);
    std::ifstream in(args.file, std::ios::binary);
    auto last_growth = Clock::now();
    std::string chunk(1 << 16, '\0');
    auto hand_out = [&](const std::vector<acquisition::FollowedPoint>& points) {
      for (const auto& followed : points) {
        take(follower.current().blocks[followed.block], followed.block, followed.point);
      }
    };
    try {
      for (;;) {
        in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
        const auto got = static_cast<std::size_t>(in.gcount());
        in.clear();  // at the end for now; the writer may append more
        if (got > 0) {
          last_growth = Clock::now();
          const std::string_view piece(chunk.data(), got);
          hash.update(piece);
          hand_out(follower.feed(piece));
          continue;
        }
        stage_out();
        if (Clock::now() - last_growth > std::chrono::duration<double>(args.idle_timeout_s)) break;
        sender.pump(blocks, Clock::now() + std::chrono::milliseconds(100));
      }
      hand_out(follower.finish());
      flush();
    } catch (const InputError& e) {
      // The file went bad while it was followed: the run is aborted, its samples dropped.
      v1::Request request;
      request.set_request_id(bus::new_request_id());
      request.mutable_finish_run()->set_run_id(outbox.run_id());
      request.mutable_finish_run()->set_abort(true);
      request.mutable_finish_run()->set_message(e.what());
      sender.call(request);
      outbox.remove();
      throw;
    }
  }

  v1::Request finish;
  finish.set_request_id(bus::new_request_id());
  finish.mutable_finish_run()->set_run_id(outbox.run_id());
  finish.mutable_finish_run()->set_total_samples(maker.last_seq());
  if (!document) finish.mutable_finish_run()->set_file_sha256(hash.hex_digest());
  const v1::Reply reply = sender.call(finish);
  outbox.remove();
  if (maker.skipped() > 0) {
    std::cerr << "meniscus acquire: " << maker.skipped() << " points skipped\n";
  }
  std::cout << reply.finish_run().run().id() << "\n";
  return 0;
}

}  // namespace

void register_acquire(CLI::App& app, Context& context) {
  auto args = std::make_shared<AcquireArgs>();
  CLI::App* cmd =
      app.add_subcommand("acquire", "stream a rheometer export into meniscusd as a run");
  cmd->add_option("FILE", args->file, "the rheometer export")->required();
  cmd->add_option("--cell", args->cell_path, "shear cell file (JSON)")->required();
  cmd->add_option("--sample", args->sample_path, "sample file (JSON)")->required();
  add_export_input_options(*cmd, args->input);
  cmd->add_flag("--follow", args->follow,
                "keep reading a file that is still being written; ends after --idle-timeout");
  cmd->add_option("--idle-timeout", args->idle_timeout_s,
                  "with --follow: seconds without growth that end the file")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 86400.0));
  cmd->add_option("--speed", args->speed, "replay at X times real time (the file's time column)")
      ->check(CLI::Range(1e-3, 1e6));
  cmd->add_option("--operator", args->operator_name, "who ran the experiment (default: $USER)");
  cmd->add_option("--outbox", args->outbox_path,
                  "outbox file of unacknowledged samples (default under ~/.local/state/meniscus)");
  cmd->add_option("--batch", args->batch, "samples per request")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--in-flight", args->in_flight,
                  "requests sent before their Ack arrives (1: wait for each)")
      ->capture_default_str()
      ->check(CLI::Range(1, 16));
  cmd->add_option("--retry-for", args->retry_for_s,
                  "seconds to keep retrying while the daemon is unreachable")
      ->capture_default_str();
  add_api_options(*cmd, args->api);
  cmd->callback([args, &context] {
    context.exit_code = run_client_command("acquire", [&] { return run_acquire(*args); });
  });
}

}  // namespace meniscus::cli

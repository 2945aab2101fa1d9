// `meniscus acquire FILE --cell CELL.json --sample SAMPLE.json [--format F] [--follow]
// [--speed X] [--operator NAME] [--batch N] [--in-flight N]`: streams a rheometer export into
// meniscusd as an experiment run and prints the run id. Every sample carries a per-run sequence
// number; the daemon commits, then acknowledges; unacknowledged samples wait in the outbox and are
// resent after a timeout or a reconnect (and by a restarted client), so the run ends up with every
// point exactly once. Batches are pipelined: up to --in-flight are sent before their Ack.
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <memory>

#include "acquire_args.hpp"
#include "meniscus/acquisition/annular_channels.hpp"
#include "meniscus/acquisition/follower.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/experiment/lab_files.hpp"
#include "meniscus/experiment/sha256.hpp"
#include "outbox.hpp"
#include "pacer.hpp"
#include "sample_maker.hpp"
#include "sample_sender.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

std::string operator_or_user(const std::string& given) {
  if (!given.empty()) return given;
  if (const char* user = std::getenv("USER"); user != nullptr && *user != '\0') return user;
  return bus::default_client_name();
}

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
  SampleSender sender(args, outbox);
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
  set_daemon_callback(*cmd, context, args->api, "acquire", [args] { return run_acquire(*args); });
}

}  // namespace meniscus::cli

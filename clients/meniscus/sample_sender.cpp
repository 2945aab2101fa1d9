#include "sample_sender.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <set>
#include <thread>

namespace meniscus::cli {
namespace {

constexpr std::chrono::milliseconds kRetryPause{300};

bus::ClientOptions pipeline_options(const ApiOptions& api) {
  bus::ClientOptions options = client_options(api);
  options.timeout = bus::ClientOptions{}.timeout;  // the pipeline has timeouts of its own
  return options;
}

}  // namespace

SampleSender::SampleSender(const AcquireArgs& args, Outbox& outbox)
    : args_(args), outbox_(outbox), pipeline_(pipeline_options(args.api)) {}

v1::Reply SampleSender::call(const v1::Request& request) {
  const auto give_up = Clock::now() + retry_for();
  for (;;) {
    try {
      bus::Client client = make_client(args_.api);
      v1::Reply reply = client.call(request);
      if (reply.has_error()) {
        // The daemon is shutting down: wait for it like for a restart.
        if (reply.error().code() != v1::Error::UNAVAILABLE) throw bus::RequestError(reply.error());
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

void SampleSender::push(const Blocks& blocks) {
  take_ready_replies();
  send_ready(blocks);
  while (unsent() >= args_.batch) {
    await_reply(Clock::time_point::max());
    send_ready(blocks);
  }
}

void SampleSender::pump(const Blocks& blocks, Clock::time_point until) {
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

void SampleSender::drain(const Blocks& blocks) {
  while (!outbox_.unacknowledged().empty()) {
    send_ready(blocks);
    await_reply(Clock::time_point::max());
  }
}

Clock::duration SampleSender::retry_for() const {
  return std::chrono::milliseconds(static_cast<long>(args_.retry_for_s * 1000));
}

Clock::duration SampleSender::timeout() const {
  return std::chrono::milliseconds(static_cast<long>(args_.api.timeout_s * 1000));
}

void SampleSender::send_ready(const Blocks& blocks) {
  const auto& pending = outbox_.unacknowledged();
  while (batches_.size() < std::max<std::size_t>(1, args_.in_flight)) {
    auto next = pending.upper_bound(sent_up_to());
    if (next == pending.end()) return;
    v1::Request request;
    v1::AppendSamples* append = request.mutable_append_samples();
    append->set_run_id(outbox_.run_id());
    std::set<std::uint32_t> block_indices;
    for (; next != pending.end() && static_cast<std::size_t>(append->samples_size()) < args_.batch;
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

void SampleSender::take_ready_replies() {
  while (!batches_.empty()) {
    auto reply = pipeline_.receive(std::chrono::milliseconds(0));
    if (!reply) return;
    take(*reply);
  }
}

void SampleSender::await_reply(Clock::time_point until) {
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

void SampleSender::take(const v1::Reply& reply) {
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
        "the daemon acknowledges only 1..{} after it acknowledged 1..{}: samples were lost", acked,
        outbox_.acked_seq()));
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

void SampleSender::restart(const std::string& why) {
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

}  // namespace meniscus::cli

#include "meniscus/acquisition/follower.hpp"

#include <optional>

#include "meniscus/acquisition/parse_error.hpp"
#include "pipeline.hpp"

namespace meniscus::acquisition {

class ExportFollower::Impl {
 public:
  Impl(std::string source, ParseOptions options)
      : pipeline(std::move(source), std::move(options), /*retain_points=*/false) {}

  // A fatal error leaves the pipeline half-way through a line: later calls repeat the error
  // rather than read on from an unknown state.
  template <typename Step>
  std::vector<FollowedPoint> run(Step&& step) {
    if (failure) throw *failure;
    try {
      step();
    } catch (const ParseError& e) {
      failure = e;
      throw;
    }
    return pipeline.assembler().take_new_points();
  }

  Pipeline pipeline;
  std::optional<ParseError> failure;
  bool finished = false;
};

ExportFollower::ExportFollower(std::string source, ParseOptions options)
    : impl_(std::make_unique<Impl>(std::move(source), std::move(options))) {}
ExportFollower::~ExportFollower() = default;
ExportFollower::ExportFollower(ExportFollower&&) noexcept = default;
ExportFollower& ExportFollower::operator=(ExportFollower&&) noexcept = default;

std::vector<FollowedPoint> ExportFollower::feed(std::string_view bytes) {
  if (impl_->finished) {
    throw ParseError(impl_->pipeline.assembler().source(), 0, 0,
                     "bytes fed after the follower was finished");
  }
  bytes_fed_ += bytes.size();
  return impl_->run([&] { impl_->pipeline.feed(bytes); });
}

std::vector<FollowedPoint> ExportFollower::finish() {
  impl_->finished = true;
  return impl_->run([&] { impl_->pipeline.finish(); });
}

const Export& ExportFollower::current() const {
  return impl_->pipeline.document();
}

}  // namespace meniscus::acquisition

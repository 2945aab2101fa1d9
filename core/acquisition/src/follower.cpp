#include "meniscus/acquisition/follower.hpp"

#include "pipeline.hpp"

namespace meniscus::acquisition {

class ExportFollower::Impl {
 public:
  Impl(std::string source, ParseOptions options)
      : pipeline(std::move(source), std::move(options), /*retain_points=*/false) {}
  Pipeline pipeline;
};

ExportFollower::ExportFollower(std::string source, ParseOptions options)
    : impl_(std::make_unique<Impl>(std::move(source), std::move(options))) {}
ExportFollower::~ExportFollower() = default;
ExportFollower::ExportFollower(ExportFollower&&) noexcept = default;
ExportFollower& ExportFollower::operator=(ExportFollower&&) noexcept = default;

std::vector<FollowedPoint> ExportFollower::feed(std::string_view bytes) {
  bytes_fed_ += bytes.size();
  impl_->pipeline.feed(bytes);
  return impl_->pipeline.assembler().take_new_points();
}

std::vector<FollowedPoint> ExportFollower::finish() {
  impl_->pipeline.finish();
  return impl_->pipeline.assembler().take_new_points();
}

const Export& ExportFollower::current() const {
  return impl_->pipeline.document();
}

}  // namespace meniscus::acquisition

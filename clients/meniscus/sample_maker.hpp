#pragma once
// Turns the parsed points of a rheometer export into RunSamples with per-run sequence numbers,
// block by block, for `meniscus acquire`.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "meniscus/acquisition/model.hpp"
#include "meniscus/experiment/annular_points.hpp"
#include "meniscus/v1/bus.pb.h"

namespace meniscus::cli {

class SampleMaker {
 public:
  explicit SampleMaker(std::string source) : source_(std::move(source)) {}

  // Returns the sample, or nullopt (reported on stderr) for a point without a complete reading.
  std::optional<v1::RunSample> make(const acquisition::Block& block, std::size_t block_index,
                                    const acquisition::Point& point);

  const v1::RunBlock& block(std::uint32_t index) const { return blocks_.at(index); }
  bool knows_block(std::uint32_t index) const { return blocks_.contains(index); }
  std::uint64_t last_seq() const { return seq_; }
  std::size_t skipped() const { return skipped_; }

 private:
  static v1::RunBlock describe(const acquisition::Block& block, std::size_t index);

  std::string source_;
  std::map<std::size_t, experiment::AnnularPointBuilder> builders_;
  std::map<std::uint32_t, v1::RunBlock> blocks_;
  std::uint64_t seq_ = 0;
  std::size_t skipped_ = 0;
};

}  // namespace meniscus::cli

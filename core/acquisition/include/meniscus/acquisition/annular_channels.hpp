#pragma once
// Which channels the annular shear cell needs (physics.md section 6), per block: present,
// derivable from other columns, or missing.
#include <cstddef>
#include <string>
#include <vector>

#include "meniscus/acquisition/channel.hpp"
#include "meniscus/acquisition/model.hpp"

namespace meniscus::acquisition {

enum class Availability { present, derivable, missing };
std::string_view to_string(Availability availability);

struct ChannelAvailability {
  Channel channel = Channel::time;
  Availability availability = Availability::missing;
  // Where it comes from: "column 'Torque' [mN·m]", "from the deflection angle's time
  // derivative", or why it cannot be had.
  std::string how;
  bool required = true;  // false for temperature and status
};

struct BlockChannels {
  std::size_t block = 0;  // index in Export::blocks
  std::string block_name;
  std::size_t line = 0;
  std::vector<ChannelAvailability> channels;

  bool usable() const;  // nothing required is missing
  std::vector<Channel> missing() const;
  std::vector<Channel> derivable() const;
  const ChannelAvailability* find(Channel channel) const;
};

struct AnnularChannelReport {
  std::vector<BlockChannels> blocks;
  bool usable() const;  // every block is usable
  // One line per block that misses or derives something, naming the source and line.
  std::string summary(const std::string& source) const;
};

// Required: time, torque, normal force, gap, and rotation speed or deflection angle (each can be
// derived from the other with time). Optional: temperature, status.
AnnularChannelReport required_annular_channels(const Export& document);

// Throws meniscus::InputError naming every block and channel that is missing.
void require_annular_channels(const Export& document);

}  // namespace meniscus::acquisition

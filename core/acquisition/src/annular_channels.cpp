#include "meniscus/acquisition/annular_channels.hpp"

#include <algorithm>
#include <cstdio>

#include "enum_table.hpp"
#include "meniscus/acquisition/parse_error.hpp"
#include "meniscus/common/error.hpp"

namespace meniscus::acquisition {
namespace {

std::string column_text(const Block& block, std::size_t index) {
  const Column& column = block.columns[index];
  std::string out = "column '" + column.label + "'";
  if (!column.unit.empty()) out += " [" + column.unit + "]";
  return out;
}

ChannelAvailability present(const Block& block, Channel channel, std::size_t index,
                            bool required = true) {
  return {channel, Availability::present, column_text(block, index), required};
}

ChannelAvailability missing(Channel channel, std::string why, bool required = true) {
  return {channel, Availability::missing, std::move(why), required};
}

ChannelAvailability derivable(Channel channel, std::string how) {
  return {channel, Availability::derivable, std::move(how), true};
}

BlockChannels check_block(const Block& block, std::size_t index) {
  BlockChannels report;
  report.block = index;
  report.block_name = block.name;
  report.line = block.line;
  auto& out = report.channels;

  const auto time = block.find(Channel::time);
  const auto step_time = block.find(Channel::step_time);
  const bool has_time = time || step_time;
  if (time) {
    out.push_back(present(block, Channel::time, *time));
  } else if (step_time) {
    out.push_back(present(block, Channel::time, *step_time));
    out.back().how += " (the step's own clock)";
  } else {
    out.push_back(missing(Channel::time, "no time column; it cannot be derived"));
  }

  if (const auto torque = block.find(Channel::torque)) {
    out.push_back(present(block, Channel::torque, *torque));
  } else {
    out.push_back(missing(Channel::torque,
                          block.has(Channel::shear_stress)
                              ? "no torque column; the shear stress column cannot stand in for "
                                "it without the instrument's stress constant"
                              : "no torque column; it cannot be derived"));
  }

  if (const auto force = block.find(Channel::normal_force)) {
    out.push_back(present(block, Channel::normal_force, *force));
  } else {
    out.push_back(missing(Channel::normal_force, "no normal force column; it cannot be derived"));
  }

  if (const auto gap = block.find(Channel::gap)) {
    out.push_back(present(block, Channel::gap, *gap));
  } else if (block.header_gap_m) {
    char text[96];
    std::snprintf(text, sizeof text, "a constant gap of %.6g mm stated in the header",
                  *block.header_gap_m * 1e3);
    out.push_back(derivable(Channel::gap, text));
  } else {
    out.push_back(missing(Channel::gap,
                          "no gap column and no gap in the header; it cannot be "
                          "derived"));
  }

  const auto speed = block.find(Channel::rotation_speed);
  const auto velocity = block.find(Channel::angular_velocity);
  const auto angle = block.find(Channel::deflection_angle);
  if (speed || velocity) {
    out.push_back(present(block, Channel::rotation_speed, speed ? *speed : *velocity));
  } else if (angle && has_time) {
    out.push_back(
        derivable(Channel::rotation_speed, "from the deflection angle's time derivative"));
  } else {
    out.push_back(missing(Channel::rotation_speed,
                          angle ? "no rotation speed column, and no time column to derive it "
                                  "from the deflection angle"
                                : "no rotation speed column and no deflection angle to derive "
                                  "it from"));
  }

  if (angle) {
    out.push_back(present(block, Channel::deflection_angle, *angle));
  } else if ((speed || velocity) && has_time) {
    out.push_back(
        derivable(Channel::deflection_angle, "by integrating the rotation speed over time"));
  } else {
    out.push_back(missing(Channel::deflection_angle,
                          "no deflection angle column and nothing to integrate it from"));
  }

  for (Channel optional : {Channel::temperature, Channel::status}) {
    if (const auto column = block.find(optional)) {
      out.push_back(present(block, optional, *column, false));
    } else {
      out.push_back(missing(optional, "not in the file (optional)", false));
    }
  }
  return report;
}

}  // namespace

std::string_view to_string(Availability availability) {
  constexpr std::pair<Availability, std::string_view> names[] = {
      {Availability::present, "present"},
      {Availability::derivable, "derivable"},
      {Availability::missing, "missing"}};
  return lookup(names, availability).value_or("missing");
}

bool BlockChannels::usable() const {
  return missing().empty();
}

std::vector<Channel> BlockChannels::missing() const {
  std::vector<Channel> out;
  for (const auto& c : channels) {
    if (c.required && c.availability == Availability::missing) out.push_back(c.channel);
  }
  return out;
}

std::vector<Channel> BlockChannels::derivable() const {
  std::vector<Channel> out;
  for (const auto& c : channels) {
    if (c.availability == Availability::derivable) out.push_back(c.channel);
  }
  return out;
}

const ChannelAvailability* BlockChannels::find(Channel channel) const {
  for (const auto& c : channels) {
    if (c.channel == channel) return &c;
  }
  return nullptr;
}

bool AnnularChannelReport::usable() const {
  return !blocks.empty() &&
         std::all_of(blocks.begin(), blocks.end(), [](const auto& b) { return b.usable(); });
}

std::string AnnularChannelReport::summary(const std::string& source) const {
  std::string out;
  for (const BlockChannels& block : blocks) {
    std::string missing_text;
    std::string derived_text;
    for (const auto& c : block.channels) {
      if (!c.required) continue;
      std::string& target = c.availability == Availability::missing ? missing_text : derived_text;
      if (c.availability == Availability::present) continue;
      target += (target.empty() ? "" : "; ") + std::string(describe(c.channel)) + ": " + c.how;
    }
    if (missing_text.empty() && derived_text.empty()) continue;
    out += location(source, block.line, 0) + ": block '" + block.block_name + "'";
    if (!missing_text.empty()) out += " misses " + missing_text;
    if (!derived_text.empty()) {
      out += std::string(missing_text.empty() ? "" : ";") + " derives " + derived_text;
    }
    out += "\n";
  }
  return out;
}

AnnularChannelReport required_annular_channels(const Export& document) {
  AnnularChannelReport report;
  for (std::size_t i = 0; i < document.blocks.size(); ++i) {
    report.blocks.push_back(check_block(document.blocks[i], i));
  }
  return report;
}

void require_annular_channels(const Export& document) {
  const AnnularChannelReport report = required_annular_channels(document);
  if (report.usable()) return;
  if (report.blocks.empty()) {
    throw meniscus::InputError(document.source, "no data blocks, so no annular-cell channels");
  }
  std::string message =
      "the annular cell needs time, torque, normal force, gap and rotation "
      "speed or deflection angle:\n";
  for (const BlockChannels& block : report.blocks) {
    if (block.usable()) continue;
    message +=
        "  " + location(document.source, block.line, 0) + " block '" + block.block_name + "':";
    for (Channel channel : block.missing()) {
      message +=
          " missing " + std::string(describe(channel)) + " (" + block.find(channel)->how + ");";
    }
    message += "\n";
  }
  message.pop_back();
  throw meniscus::InputError(document.source, message);
}

}  // namespace meniscus::acquisition

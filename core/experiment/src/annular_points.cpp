#include "meniscus/experiment/annular_points.hpp"

#include <cmath>

#include "meniscus/acquisition/annular_channels.hpp"
#include "meniscus/common/error.hpp"

namespace meniscus::experiment {

using acquisition::Channel;

rheology::RheometerReading to_reading(const AnnularPoint& point) {
  return {.torque_nm = point.torque_nm,
          .normal_force_n = point.normal_force_n,
          .gap_m = point.gap_m,
          .angular_velocity_rad_s = point.rotation_rad_s,
          .angle_rad = point.deflection_angle_rad};
}

AnnularPointBuilder::AnnularPointBuilder(const acquisition::Block& block, std::size_t block_index,
                                         const std::string& source)
    : columns_(block.columns), block_index_(block_index), header_gap_m_(block.header_gap_m) {
  time_ = block.find(Channel::time);
  if (!time_) time_ = block.find(Channel::step_time);
  torque_ = block.find(Channel::torque);
  force_ = block.find(Channel::normal_force);
  gap_ = block.find(Channel::gap);
  speed_ = block.find(Channel::rotation_speed);
  if (!speed_) speed_ = block.find(Channel::angular_velocity);
  angle_ = block.find(Channel::deflection_angle);
  temperature_ = block.find(Channel::temperature);

  std::string missing;
  auto need = [&](bool have, Channel channel) {
    if (have) return;
    if (!missing.empty()) missing += ", ";
    missing += acquisition::describe(channel);
  };
  need(time_.has_value(), Channel::time);
  need(torque_.has_value(), Channel::torque);
  need(force_.has_value(), Channel::normal_force);
  need(gap_.has_value() || header_gap_m_.has_value(), Channel::gap);
  need(speed_.has_value() || angle_.has_value(), Channel::rotation_speed);
  if (!missing.empty()) {
    throw InputError(source + ":" + std::to_string(block.line),
                     "block '" + block.name + "' lacks " + missing +
                         " (needed for the annular cell, and not derivable from its columns)");
  }
}

double AnnularPointBuilder::value(const acquisition::Point& point,
                                  std::optional<std::size_t> column) const {
  if (!column || *column >= point.values.size()) return std::nan("");
  return point.values[*column];
}

std::optional<AnnularPoint> AnnularPointBuilder::next(const acquisition::Point& point,
                                                      std::string& why) {
  AnnularPoint out;
  out.block = block_index_;
  out.line = point.line;
  out.status = point.status;
  out.marked_invalid = point.marked_invalid;
  out.time_s = value(point, time_);
  out.torque_nm = value(point, torque_);
  out.normal_force_n = value(point, force_);
  out.gap_m = gap_ ? value(point, gap_) : header_gap_m_.value_or(std::nan(""));
  const double speed = value(point, speed_);
  const double angle = value(point, angle_);
  const std::pair<double, const char*> required[] = {{out.time_s, "time"},
                                                     {out.torque_nm, "torque"},
                                                     {out.normal_force_n, "normal_force"},
                                                     {out.gap_m, "gap"}};
  for (const auto& [v, name] : required) {
    if (!std::isfinite(v)) {
      why = std::string("no ") + name + " value";
      return std::nullopt;
    }
  }
  if (speed_ && !std::isfinite(speed)) {
    why = "no rotation speed value";
    return std::nullopt;
  }
  if (angle_ && !std::isfinite(angle)) {
    why = "no deflection angle value";
    return std::nullopt;
  }

  // A missing channel is derived from the previous point of the block (a backward difference or
  // a trapezoid), so that a followed file needs nothing ahead of the current line.
  const double dt = previous_time_s_ ? out.time_s - *previous_time_s_ : 0.0;
  if (speed_) {
    out.rotation_rad_s = speed;
  } else {
    out.rotation_rad_s =
        (previous_angle_rad_ && dt > 0) ? (angle - *previous_angle_rad_) / dt : 0.0;
  }
  if (angle_) {
    out.deflection_angle_rad = angle;
  } else {
    if (previous_speed_rad_s_ && dt > 0) {
      integrated_angle_rad_ += 0.5 * (speed + *previous_speed_rad_s_) * dt;
    }
    out.deflection_angle_rad = integrated_angle_rad_;
  }
  const double temperature = value(point, temperature_);
  if (std::isfinite(temperature)) out.temperature_k = temperature;

  out.original.reserve(columns_.size());
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    const double si = c < point.values.size() ? point.values[c] : std::nan("");
    const auto& column = columns_[c];
    out.original.push_back(
        column.si_unit.empty() || column.scale == 0 ? si : (si - column.offset) / column.scale);
  }
  previous_time_s_ = out.time_s;
  previous_angle_rad_ = angle;
  previous_speed_rad_s_ = speed;
  return out;
}

}  // namespace meniscus::experiment

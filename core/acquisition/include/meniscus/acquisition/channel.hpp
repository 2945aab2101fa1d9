#pragma once
// The physical quantities a rheometer column can hold, recognised from its label in any of the
// languages the instruments export (EN, FR, DE, PT), never from its position.
#include <optional>
#include <string_view>

namespace meniscus::acquisition {

enum class Channel {
  other,  // a column we keep but do not interpret (moduli, damping factor, ...)
  point_number,
  time,       // time since the start of the test or sequence
  step_time,  // time since the start of the interval or action (restarts per block)
  torque,
  normal_force,
  gap,
  rotation_speed,     // the rotor's speed (RheoCompass "Rotational Speed", often in 1/min)
  angular_velocity,   // the same physical rate when the instrument calls it so (TRIOS, rSpace)
  angular_frequency,  // oscillation frequency, not a rotation
  deflection_angle,   // the plate's angular displacement
  temperature,
  status,       // instrument status codes (Dy_auto, WMa, M-): text, kept as a quality flag
  action_name,  // rSpace: the step a row belongs to (text)
  shear_rate,
  shear_stress,
  normal_stress,
  viscosity,
  strain,
};

// Stable snake_case name ("normal_force"), used in messages, JSON and mapping files.
std::string_view to_string(Channel channel);

// The inverse of to_string; nullopt for an unknown name.
std::optional<Channel> channel_from_name(std::string_view name);

// Recognises a column label ("Couple", "Force Normale", "Drehmoment", "Time (action)") in any
// supported language; Channel::other when the label is not one we interpret.
Channel channel_from_label(std::string_view label);

// Human-readable name with its usual labels, for "missing channel" messages:
// "gap (Gap / Entrefer / Spalt)".
std::string_view describe(Channel channel);

// Channels holding text rather than numbers.
bool is_text_channel(Channel channel);

}  // namespace meniscus::acquisition

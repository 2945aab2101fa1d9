#include <array>
#include <string>

#include "meniscus/acquisition/channel.hpp"
#include "text/cells.hpp"

namespace meniscus::acquisition {
namespace {

struct ChannelName {
  Channel channel;
  std::string_view name;
  std::string_view description;
};

constexpr std::array channel_names{
    ChannelName{Channel::other, "other", "other"},
    ChannelName{Channel::point_number, "point_number", "point number (Point No. / Meas. Pts.)"},
    ChannelName{Channel::time, "time", "time (Time / Temps / Zeit / Tempo)"},
    ChannelName{Channel::step_time, "step_time", "step time (Time (action) / Step time)"},
    ChannelName{Channel::torque, "torque", "torque (Torque / Couple / Drehmoment)"},
    ChannelName{Channel::normal_force, "normal_force",
                "normal force (Normal Force / Force Normale / Normalkraft / Força Normal)"},
    ChannelName{Channel::gap, "gap", "gap (Gap / Entrefer / Spalt)"},
    ChannelName{Channel::rotation_speed, "rotation_speed",
                "rotation speed (Rotational Speed / Vitesse de rotation / Drehzahl)"},
    ChannelName{Channel::angular_velocity, "angular_velocity",
                "angular velocity (Angular velocity / Velocity)"},
    ChannelName{Channel::angular_frequency, "angular_frequency",
                "angular frequency (Angular Frequency / Frequency)"},
    ChannelName{Channel::deflection_angle, "deflection_angle",
                "deflection angle (Deflection Angle / Angle de déflexion / Auslenkwinkel / "
                "Angular displacement)"},
    ChannelName{Channel::temperature, "temperature",
                "temperature (Temperature / Température / Temperatur)"},
    ChannelName{Channel::status, "status", "status (Status / Etat)"},
    ChannelName{Channel::action_name, "action_name", "action name (Action Name)"},
    ChannelName{Channel::shear_rate, "shear_rate",
                "shear rate (Shear Rate / Vitesse de cisaillement)"},
    ChannelName{Channel::shear_stress, "shear_stress",
                "shear stress (Shear Stress / Contrainte de cisaillement)"},
    ChannelName{Channel::normal_stress, "normal_stress", "normal stress (Normal Stress)"},
    ChannelName{Channel::viscosity, "viscosity", "viscosity (Viscosity / Viscosité / Viskosität)"},
    ChannelName{Channel::strain, "strain", "strain (Shear Strain / Strain / Déformation)"},
};

struct Label {
  std::string_view folded;  // as text::fold writes it: lower case, no accents
  Channel channel;
};

// Column labels in EN, FR, DE and PT (RheoCompass, Rheoplus), rSpace and TRIOS.
constexpr std::array labels{
    Label{"point no.", Channel::point_number},
    Label{"point no", Channel::point_number},
    Label{"point number", Channel::point_number},
    Label{"meas. pts.", Channel::point_number},
    Label{"meas. pts", Channel::point_number},
    Label{"no de point", Channel::point_number},
    Label{"no du point", Channel::point_number},
    Label{"numero de point", Channel::point_number},
    Label{"punkt nr.", Channel::point_number},
    Label{"punktnr.", Channel::point_number},
    Label{"messpunkt", Channel::point_number},
    Label{"messpkte.", Channel::point_number},
    Label{"no do ponto", Channel::point_number},
    Label{"n.o do ponto", Channel::point_number},
    Label{"ponto no", Channel::point_number},
    Label{"ponto no.", Channel::point_number},
    Label{"time", Channel::time},
    Label{"temps", Channel::time},
    Label{"zeit", Channel::time},
    Label{"tempo", Channel::time},
    Label{"total time", Channel::time},
    Label{"time (sequence)", Channel::time},
    Label{"step time", Channel::step_time},
    Label{"time (action)", Channel::step_time},
    Label{"interval time", Channel::step_time},
    Label{"temps d'intervalle", Channel::step_time},
    Label{"intervallzeit", Channel::step_time},
    Label{"tempo do intervalo", Channel::step_time},
    Label{"torque", Channel::torque},
    Label{"couple", Channel::torque},
    Label{"drehmoment", Channel::torque},
    Label{"momento", Channel::torque},
    Label{"normal force", Channel::normal_force},
    Label{"force normale", Channel::normal_force},
    Label{"normalkraft", Channel::normal_force},
    Label{"forca normal", Channel::normal_force},
    Label{"axial force", Channel::normal_force},
    Label{"gap", Channel::gap},
    Label{"entrefer", Channel::gap},
    Label{"spalt", Channel::gap},
    Label{"spaltweite", Channel::gap},
    Label{"messspalt", Channel::gap},
    Label{"folga", Channel::gap},
    Label{"entreferro", Channel::gap},
    Label{"rotational speed", Channel::rotation_speed},
    Label{"rotation speed", Channel::rotation_speed},
    Label{"speed", Channel::rotation_speed},
    Label{"vitesse de rotation", Channel::rotation_speed},
    Label{"vitesse", Channel::rotation_speed},
    Label{"drehzahl", Channel::rotation_speed},
    Label{"rotationsgeschwindigkeit", Channel::rotation_speed},
    Label{"velocidade de rotacao", Channel::rotation_speed},
    Label{"velocidade rotacional", Channel::rotation_speed},
    Label{"angular velocity", Channel::angular_velocity},
    Label{"angular speed", Channel::angular_velocity},
    Label{"velocity", Channel::angular_velocity},
    Label{"vitesse angulaire", Channel::angular_velocity},
    Label{"winkelgeschwindigkeit", Channel::angular_velocity},
    Label{"velocidade angular", Channel::angular_velocity},
    Label{"angular frequency", Channel::angular_frequency},
    Label{"frequency", Channel::angular_frequency},
    Label{"frequence angulaire", Channel::angular_frequency},
    Label{"frequence", Channel::angular_frequency},
    Label{"kreisfrequenz", Channel::angular_frequency},
    Label{"frequenz", Channel::angular_frequency},
    Label{"frequencia angular", Channel::angular_frequency},
    Label{"frequencia", Channel::angular_frequency},
    Label{"deflection angle", Channel::deflection_angle},
    Label{"angle de deflexion", Channel::deflection_angle},
    Label{"auslenkwinkel", Channel::deflection_angle},
    Label{"auslenkung", Channel::deflection_angle},
    Label{"angulo de deflexao", Channel::deflection_angle},
    Label{"angular displacement", Channel::deflection_angle},
    Label{"displacement", Channel::deflection_angle},
    Label{"deplacement angulaire", Channel::deflection_angle},
    Label{"temperature", Channel::temperature},
    Label{"temperatur", Channel::temperature},
    Label{"temperatura", Channel::temperature},
    Label{"status", Channel::status},
    Label{"etat", Channel::status},
    Label{"estado", Channel::status},
    Label{"state", Channel::status},
    Label{"action name", Channel::action_name},
    Label{"shear rate", Channel::shear_rate},
    Label{"vitesse de cisaillement", Channel::shear_rate},
    Label{"taux de cisaillement", Channel::shear_rate},
    Label{"scherrate", Channel::shear_rate},
    Label{"schergeschwindigkeit", Channel::shear_rate},
    Label{"taxa de cisalhamento", Channel::shear_rate},
    Label{"taxa de corte", Channel::shear_rate},
    Label{"shear stress", Channel::shear_stress},
    Label{"stress", Channel::shear_stress},
    Label{"contrainte de cisaillement", Channel::shear_stress},
    Label{"schubspannung", Channel::shear_stress},
    Label{"tensao de cisalhamento", Channel::shear_stress},
    Label{"tensao de corte", Channel::shear_stress},
    Label{"normal stress", Channel::normal_stress},
    Label{"contrainte normale", Channel::normal_stress},
    Label{"normalspannung", Channel::normal_stress},
    Label{"tensao normal", Channel::normal_stress},
    Label{"viscosity", Channel::viscosity},
    Label{"viscosite", Channel::viscosity},
    Label{"viskositat", Channel::viscosity},
    Label{"viscosidade", Channel::viscosity},
    Label{"shear strain", Channel::strain},
    Label{"strain", Channel::strain},
    Label{"deformation", Channel::strain},
    Label{"deformation de cisaillement", Channel::strain},
    Label{"scherdeformation", Channel::strain},
    Label{"deformacao", Channel::strain},
    Label{"deformacao de cisalhamento", Channel::strain},
};

}  // namespace

std::string_view to_string(Channel channel) {
  for (const auto& entry : channel_names) {
    if (entry.channel == channel) return entry.name;
  }
  return "other";
}

std::optional<Channel> channel_from_name(std::string_view name) {
  const std::string folded = text::fold(name);
  for (const auto& entry : channel_names) {
    if (entry.name == folded) return entry.channel;
  }
  return std::nullopt;
}

std::string_view describe(Channel channel) {
  for (const auto& entry : channel_names) {
    if (entry.channel == channel) return entry.description;
  }
  return "other";
}

Channel channel_from_label(std::string_view label) {
  const std::string folded = text::fold(label);
  for (const auto& entry : labels) {
    if (entry.folded == folded) return entry.channel;
  }
  return Channel::other;
}

bool is_text_channel(Channel channel) {
  return channel == Channel::status || channel == Channel::action_name;
}

}  // namespace meniscus::acquisition
